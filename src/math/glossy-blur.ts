// The blur model of glossy (rough) mirrors, as the composite shader evaluates it
// (src/shaders/gloss-shaders.ts): a cone of reflected rays whose footprint grows with the
// reflected point's distance from the mirror, and the Gaussian pyramid the blur is read from.
// The CPU copies exist for the unit tests and for the pass, which sizes the pyramid per mirror.

/**
 * The Phong lobe's value at the cone's edge, relative to its peak: Uludag's cone angle for
 * Hi-Z cone-traced reflections (GPU Pro 5, 2014), θ = acos(0.244^(1 / (n + 1))).
 */
const LOBE_EDGE = 0.244;

/**
 * The tangent of the half-angle of the cone of reflected rays for a perceptual `roughness`
 * 0..1: GGX α = roughness², its Blinn-Phong exponent n = 2 / α² − 2 (Walter et al. 2007), and
 * θ = acos(0.244^(1 / (n + 1))) (Uludag 2014). 0 for roughness 0 (a perfect mirror); about
 * 0.31 (17°) at 0.5 and 3.97 (76°) at 1.
 */
export function glossConeTangent(roughness: number): number {
  if (!(roughness > 0)) return 0;
  const alpha = Math.min(roughness, 1) ** 2;
  const exponent = 2 / (alpha * alpha) - 2;
  const cos = LOBE_EDGE ** (1 / (exponent + 1));
  if (cos >= 1) return 0;
  return Math.sqrt(1 - cos * cos) / cos;
}

/**
 * The blur radius in pixels of a reflected point (contact hardening). A ray leaves the eye,
 * meets the mirror and travels on a distance s to the point; the cone of rough reflections has
 * widened to s·tan θ there, which the eye sees from the whole path L = |p − e| as an angle
 * s·tan θ / L. By similar triangles s / L = h / (h + e), h the point's distance behind the
 * (virtual) mirror plane and e the eye's in front of it; on screen an angle a at angle φ off
 * the view axis spans a·f / cos φ pixels. So r = tan θ · f · h / (h + e) / cos φ: 0 where an
 * object touches the mirror, tan θ · f / cos φ far away (the sky).
 *
 * @param tanCone {@link glossConeTangent}
 * @param pointHeight h ≥ 0; Infinity for nothing reflected (the background)
 * @param eyeHeight e > 0
 * @param cosOffAxis cos φ, the view ray's angle to the camera's forward axis
 * @param pixelsPerUnit f, pixels spanned by one unit at distance 1 (projection[5] · height / 2)
 */
export function glossBlurRadius(tanCone: number, pointHeight: number, eyeHeight: number, cosOffAxis: number, pixelsPerUnit: number): number {
  const h = Math.max(pointHeight, 0);
  const share = h === Infinity ? 1 : h / (h + eyeHeight);
  return (tanCone * pixelsPerUnit * share) / Math.max(cosOffAxis, 1e-3);
}

/** The Gaussian's standard deviation as a share of the cone's radius (the edge at 2σ). */
export const GLOSS_SIGMA_PER_RADIUS = 0.5;

/**
 * The most pyramid levels made: level k is the mirror's pixels blurred with σ = 2^k pixels at
 * 1 / 2^k of the resolution, so 64 pixels at most. Wider blurs are capped there.
 */
export const GLOSS_MAX_LEVELS = 6;

/**
 * The pyramid level, fractional, whose blur is σ pixels: level k holds σ = 2^k (k ≥ 1) and
 * level 0 the sharp image, so log2 σ above 2 and σ / 2 below it (linear between sharp and
 * level 1), capped at `levels`.
 */
export function glossLevel(sigma: number, levels: number): number {
  const level = sigma <= 2 ? Math.max(sigma, 0) / 2 : Math.log2(sigma);
  return Math.min(level, levels);
}

/** How many pyramid levels a mirror needs whose widest blur is `maxSigma` pixels (1..GLOSS_MAX_LEVELS). */
export function glossLevelCount(maxSigma: number): number {
  return Math.min(Math.max(Math.ceil(glossLevel(maxSigma, GLOSS_MAX_LEVELS)), 1), GLOSS_MAX_LEVELS);
}

/**
 * The extra blur each pyramid step adds, in texels of the level it reads: level k must hold
 * σ_k = 2^k full-size pixels, so from level k − 1 (σ = 2^(k−1), already there) a Gaussian of
 * √(4^k − 4^(k−1)) = √3 · 2^(k−1) pixels, √3 of that level's texels; from the sharp level 0,
 * 2 texels.
 */
export function glossStepSigma(level: number): number {
  return level <= 1 ? 2 : Math.sqrt(3);
}

/** The taps each side of a pyramid step's kernel, in pairs: 2·3 texels each side, 3σ for σ = 2. */
export const GLOSS_KERNEL_PAIRS = 3;

/**
 * A separable Gaussian of `sigma` texels on the texels −2p..2p (p = `pairs`), truncated and
 * normalised, folded into 1 + p bilinear taps (Rákos, "Efficient Gaussian blur with linear
 * sampling", 2010): tap 0 at offset 0 with the centre weight; tap i ≥ 1 at the weighted mean of
 * texels 2i − 1 and 2i, with their summed weight, used on both sides. The weights of both sides
 * sum to 1, and the variance is that of the truncated kernel.
 *
 * @param offsets out: 1 + p offsets in texels
 * @param weights out: 1 + p weights
 * @returns weights
 */
export function gaussianPairs(offsets: Float32Array, weights: Float32Array, sigma: number, pairs: number): Float32Array {
  const texel = (i: number) => Math.exp((-i * i) / (2 * sigma * sigma));
  let total = texel(0);
  for (let i = 1; i <= 2 * pairs; i++) total += 2 * texel(i);
  offsets[0] = 0;
  weights[0] = texel(0) / total;
  for (let i = 1; i <= pairs; i++) {
    const a = texel(2 * i - 1);
    const b = texel(2 * i);
    offsets[i] = ((2 * i - 1) * a + 2 * i * b) / (a + b);
    weights[i] = (a + b) / total;
  }
  return weights;
}
