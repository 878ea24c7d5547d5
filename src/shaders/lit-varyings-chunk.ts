// What the lit vertex shader hands its fragment shader. The BARE variants (LitProgram: no
// texture, no vertex colours, no extension path) pass only position, normal and shadow
// coordinate: the fragment shader gets constants for the rest, and its hasMap() is false, so
// the map branches compile out (a software rasterizer runs untaken branches for every pixel,
// and interpolates every varying). The LEAN ones (lit-variant-program.ts: maps on the first uv set,
// no normal map, no vertex colours) add that uv set alone. The COPIES ones (gathered draws) add
// each copy's colour, metalness and roughness, flat: the same over the copy.

export const LIT_VARYINGS_OUT = /* glsl */ `
out vec3 vRendered;
out vec3 vNormal;
out vec4 vShadow;
#ifdef COPIES
flat out vec4 vCopyMaterial;
#endif
#ifndef BARE
out vec2 vUv;
#endif
#if !defined(BARE) && !defined(LEAN)
out vec2 vUv1;
out vec4 vColor;
out vec3 vTangent;
out vec3 vBitangent;
#endif
`;

export const LIT_VARYINGS_IN = /* glsl */ `
in vec3 vRendered;
in vec3 vNormal;
in vec4 vShadow;
#ifdef COPIES
// A gathered copy's own colour (rgb) and packed metalness and roughness (copy-material.ts).
flat in vec4 vCopyMaterial;
#endif
#ifdef BARE
const vec2 vUv = vec2(0.0);
const vec2 vUv1 = vec2(0.0);
const vec4 vColor = vec4(1.0);
const vec3 vTangent = vec3(0.0);
const vec3 vBitangent = vec3(0.0);
#elif defined(LEAN)
in vec2 vUv;
const vec2 vUv1 = vec2(0.0);
const vec4 vColor = vec4(1.0);
const vec3 vTangent = vec3(0.0);
const vec3 vBitangent = vec3(0.0);
#else
in vec2 vUv;
in vec2 vUv1;
in vec4 vColor;
in vec3 vTangent;
in vec3 vBitangent;
#endif
`;
