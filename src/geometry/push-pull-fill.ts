// Fills the texels a baked map left empty (between uv charts, around the layout) from the filled
// ones nearest them, by push-pull: averages of the filled texels at halving sizes, each empty
// texel then taking its parent's. A filtered or mipmapped read near a chart's edge, or of a
// small image, then blends the chart with a continuation of itself instead of with nothing.

/**
 * Fills `values` (xyz per texel of a `size` x `size` image, `size` a power of two) where
 * `filled` is 0, in place; texels where it is not 0 are left as they are.
 */
export function fillHoles(values: Float32Array, filled: ArrayLike<number>, size: number): void {
  // levels[k]: the image at size >> k, xyz and a weight (0: nothing filled under it).
  const levels: { values: Float32Array; weights: Float32Array; size: number }[] = [];
  const weights = new Float32Array(size * size);
  for (let i = 0; i < weights.length; i++) weights[i] = filled[i] !== 0 ? 1 : 0;
  levels.push({ values, weights, size });
  // Push: each coarser texel is the weighted mean of its four children.
  for (let s = size >> 1; s >= 1; s >>= 1) {
    const fine = levels[levels.length - 1];
    const coarse = { values: new Float32Array(s * s * 3), weights: new Float32Array(s * s), size: s };
    for (let y = 0; y < s; y++) {
      for (let x = 0; x < s; x++) {
        let w = 0;
        let vx = 0;
        let vy = 0;
        let vz = 0;
        for (let k = 0; k < 4; k++) {
          const child = (2 * y + (k >> 1)) * fine.size + 2 * x + (k & 1);
          const cw = fine.weights[child];
          if (cw === 0) continue;
          w += cw;
          vx += fine.values[3 * child] * cw;
          vy += fine.values[3 * child + 1] * cw;
          vz += fine.values[3 * child + 2] * cw;
        }
        const texel = y * s + x;
        coarse.weights[texel] = Math.min(w, 1);
        if (w > 0) {
          coarse.values[3 * texel] = vx / w;
          coarse.values[3 * texel + 1] = vy / w;
          coarse.values[3 * texel + 2] = vz / w;
        }
      }
    }
    levels.push(coarse);
  }
  // Pull: from the coarsest, every empty texel takes its parent's value (filled by then).
  for (let k = levels.length - 2; k >= 0; k--) {
    const fine = levels[k];
    const coarse = levels[k + 1];
    for (let y = 0; y < fine.size; y++) {
      for (let x = 0; x < fine.size; x++) {
        const texel = y * fine.size + x;
        if (fine.weights[texel] > 0) continue;
        const parent = (y >> 1) * coarse.size + (x >> 1);
        fine.values[3 * texel] = coarse.values[3 * parent];
        fine.values[3 * texel + 1] = coarse.values[3 * parent + 1];
        fine.values[3 * texel + 2] = coarse.values[3 * parent + 2];
        fine.weights[texel] = 1;
      }
    }
  }
}
