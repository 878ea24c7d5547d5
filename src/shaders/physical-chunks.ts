// The glTF material extensions' GLSL, each under its variant's define, so that the lit shader of
// a material without them compiles to what it was before they existed.
import { CLEARCOAT_CHUNK } from './clearcoat-chunk.js';
import { SHEEN_CHUNK } from './sheen-chunk.js';
import { SPECULAR_CHUNK } from './specular-chunk.js';
import { TRANSMISSION_CHUNK } from './transmission-chunk.js';

/**
 * The four chunks, each compiled only where its define is set. A variant with all four would
 * sample 18 textures, over WebGL 2's guaranteed 16: that one leaves out the two specular maps
 * (NO_SPECULAR_MAPS; their factors stay).
 */
export const PHYSICAL_CHUNKS = /* glsl */ `
#if defined(CLEARCOAT) && defined(SHEEN) && defined(SPECULAR) && defined(TRANSMISSION)
#define NO_SPECULAR_MAPS
#endif
#ifdef SPECULAR
${SPECULAR_CHUNK}
#endif
#ifdef CLEARCOAT
${CLEARCOAT_CHUNK}
#endif
#ifdef SHEEN
${SHEEN_CHUNK}
#endif
#ifdef TRANSMISSION
${TRANSMISSION_CHUNK}
#endif
`;
