// The tone-mapping curves' names and constants, below both the math (math/tone-mapping.ts, the
// curves in TypeScript, for the tests) and the shaders (shaders/tone-mapping-chunk.ts, the same
// curves in GLSL, written from these numbers), so that the two cannot drift apart.

/** tone-mapping's values (model-viewer's names). */
export type ToneMapping = 'neutral' | 'aces' | 'agx' | 'linear';
export const TONE_MAPPINGS: readonly ToneMapping[] = ['neutral', 'aces', 'agx', 'linear'];

/** Each curve's number in the shaders' `uToneMapping`. */
export const TONE_MAPPING_INDEX: Readonly<Record<ToneMapping, number>> = Object.freeze({ neutral: 0, aces: 1, agx: 2, linear: 3 });

// ACES (Hill): sRGB to the RRT's space (AP1 with the RRT's saturation), and back, row-major.
export const ACES_INPUT = [0.59719, 0.35458, 0.04823, 0.076, 0.90834, 0.01566, 0.0284, 0.13383, 0.83777];
export const ACES_OUTPUT = [1.60475, -0.53108, -0.07367, -0.10208, 1.10813, -0.00605, -0.00327, -0.07276, 1.07602];
// AgX (Wrensch's fit of Sobotka's base): the inset into AgX's log space and the outset back, row-major.
export const AGX_INSET = [0.842479062253094, 0.0784335999999992, 0.0792237451477643, 0.0423282422610123, 0.878468636469772, 0.0791661274605434, 0.0423756549057051, 0.0784336, 0.879142973793104];
export const AGX_OUTSET = [1.19687900512017, -0.0980208811401368, -0.0990297440797205, -0.0528968517574562, 1.15190312990417, -0.0989611768448433, -0.0529716355144438, -0.0980434501171241, 1.15107367264116];
export const AGX_MIN_EV = -12.47393;
export const AGX_MAX_EV = 4.026069;
