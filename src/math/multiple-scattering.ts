// Multiple-scattering energy compensation for the GGX specular lobe, as three.js applies it (so
// that a model looks the same here and in model-viewer). Single-scattering GGX loses the light
// that bounces between microfacets more than once: a white metal at roughness 1 reflects about
// half of what falls on it. The lit shader (src/shaders/lit-shader.ts) adds it back with these
// formulas; the CPU copies are for the unit tests (the white furnace test).

/** The mean of Schlick's Fresnel over the hemisphere, cosine-weighted: f0 + (1 − f0) / 21. */
export function averageFresnel(f0: number): number {
  return f0 + (1 - f0) / 21;
}

/**
 * The environment's specular light with multiple scattering (Fdez-Agüera, "A Multiple-Scattering
 * Microfacet Model for Real-Time Image-based Lighting", JCGT 8(1), 2019), for one channel, from
 * the split sum's scale `a` and bias `b` (src/math/brdf.ts, `integrateEnvironmentBRDF`):
 *
 *     single = f0·a + b                      (the split sum: times the prefiltered radiance)
 *     Ess = a + b,  Ems = 1 − Ess
 *     Fms = single · Favg / (1 − Ems · Favg)  (the light that leaves after more bounces)
 *     multiple = Fms · Ems                   (times the irradiance: it leaves diffusely)
 *
 * A white metal (f0 = 1) then reflects single + multiple = 1 of a uniform environment at every
 * roughness. Writes [single, multiple] into `out`.
 */
export function environmentSpecular(out: Float64Array | number[], f0: number, a: number, b: number): Float64Array | number[] {
  const single = f0 * a + b;
  const ems = 1 - (a + b);
  const favg = averageFresnel(f0);
  out[0] = single;
  out[1] = ((single * favg) / (1 - ems * favg)) * ems;
  return out;
}

/**
 * The factor the sun's GGX specular term is multiplied by (Turquin, "Practical multiple scattering
 * compensation for microfacet models", 2019, equation 16; three.js's and Filament's form):
 * 1 + f0 (1 / Ess − 1), with Ess = a + b the single-scattering albedo of a white metal at this
 * n·v and roughness. A white metal's lobe then integrates to 1; a dark one's hardly changes.
 */
export function specularEnergyCompensation(f0: number, a: number, b: number): number {
  return 1 + f0 * (1 / (a + b) - 1);
}
