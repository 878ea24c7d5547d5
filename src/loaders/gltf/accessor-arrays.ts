/** The typed arrays a glTF accessor's components arrive in (gltf-transform de-interleaves them). */
export type ComponentArray =
  | Float32Array | Uint32Array | Uint16Array | Uint8Array | Int16Array | Int8Array;

/**
 * The divisor of a normalized integer component (glTF 2.0, 3.11 "Animations"/"Meshes": the
 * value is `max(c / (2^(b-1) - 1), -1)` for signed, `c / (2^b - 1)` for unsigned `b`-bit
 * integers); 1 for floats.
 */
export function normalizedDivisor(array: ComponentArray): number {
  if (array instanceof Int8Array) return 127;
  if (array instanceof Uint8Array) return 255;
  if (array instanceof Int16Array) return 32767;
  if (array instanceof Uint16Array) return 65535;
  return 1;
}

/**
 * An accessor's components as floats: normalized integers mapped to 0..1 (unsigned) or -1..1
 * (signed, -128 clamped to -1 as the spec says), other integers (KHR_mesh_quantization's
 * unnormalized positions) as they are. A Float32Array is copied, so the result is ours to change.
 */
export function toFloat32(array: ComponentArray, normalized: boolean): Float32Array {
  const out = new Float32Array(array.length);
  const divisor = normalized ? normalizedDivisor(array) : 1;
  if (divisor === 1) {
    out.set(array);
    return out;
  }
  const signed = array instanceof Int8Array || array instanceof Int16Array;
  for (let i = 0; i < array.length; i++) {
    const v = array[i] / divisor;
    out[i] = signed && v < -1 ? -1 : v;
  }
  return out;
}

/**
 * Per-vertex colours as linear RGBA (four per vertex): RGB gets alpha 1; normalized bytes and
 * shorts are mapped to 0..1. glTF's COLOR_0 is linear already.
 */
export function toLinearRGBA(array: ComponentArray, normalized: boolean, itemSize: 3 | 4): Float32Array {
  const values = toFloat32(array, normalized);
  if (itemSize === 4) return values;
  const count = values.length / 3;
  const out = new Float32Array(count * 4);
  for (let i = 0; i < count; i++) {
    out[i * 4] = values[i * 3];
    out[i * 4 + 1] = values[i * 3 + 1];
    out[i * 4 + 2] = values[i * 3 + 2];
    out[i * 4 + 3] = 1;
  }
  return out;
}
