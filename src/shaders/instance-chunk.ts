// The per-copy matrix of an instanced draw (src/gl/gpu-instances.ts), for the vertex shaders'
// INSTANCED variants: `modelPoint(p)` places a vertex by the copy's matrix, then the draw's;
// `modelNormal(n)` and `modelLinear()` (lit shader only, INSTANCE_NORMAL_CHUNK) turn normals
// and surface directions the same way; `loadCopy()`, first in main(), reads a gathered copy's
// matrix (COPIES). Without INSTANCED they are the uniforms' products, so
// the plain variants compute exactly what they did.

export const INSTANCE_CHUNK = /* glsl */ `
#if defined(INSTANCED) && defined(COPIES)
// Gathered draws (render/copy-groups.ts): each copy names its slot in the copy table
// (render/copy-table.ts, gl/copy-texture.ts), whose four texels are its world matrix's columns
// (the draw's matrix is the identity, not applied), affine, its fourth row holding the copy's
// material instead of (0, 0, 0, 1): the point is placed by the upper three rows.
layout(location = 12) in uint copySlot;
uniform highp sampler2D uCopies;
mat4 instanceMatrix;
// Called first in main(): the slot's matrix, fetched once for every use below.
void loadCopy() {
  int slot = int(copySlot);
  ivec2 at = ivec2((slot & 511) * 4, slot >> 9);
  instanceMatrix = mat4(
    texelFetch(uCopies, at, 0),
    texelFetch(uCopies, at + ivec2(1, 0), 0),
    texelFetch(uCopies, at + ivec2(2, 0), 0),
    texelFetch(uCopies, at + ivec2(3, 0), 0));
}
vec4 modelPoint(vec3 p) { return vec4(mat3(instanceMatrix) * p + instanceMatrix[3].xyz, 1.0); }
#elif defined(INSTANCED)
layout(location = 12) in mat4 instanceMatrix;
void loadCopy() {}
// Two matrix-vector products a vertex, rather than a matrix product and one.
vec4 modelPoint(vec3 p) { return uModel * (instanceMatrix * vec4(p, 1.0)); }
#else
void loadCopy() {}
vec4 modelPoint(vec3 p) { return uModel * vec4(p, 1.0); }
#endif
`;

export const INSTANCE_NORMAL_CHUNK = /* glsl */ `
#ifdef INSTANCED
// The draw's normal matrix times the copy's. The copy's inverse transpose without an inverse:
// its cofactor matrix is that times its determinant, and normals are normalised later, so only
// the determinant's sign is put back (a mirrored copy's normals point out, as the inverse would
// have them).
vec3 modelNormal(vec3 n) {
  mat3 m = mat3(instanceMatrix);
  mat3 cofactor = mat3(cross(m[1], m[2]), cross(m[2], m[0]), cross(m[0], m[1]));
  vec3 turned = cofactor * n;
#ifdef COPIES
  // Never mirrored (frame-context.ts gathers no mirroring matrix), the draw's normal matrix the identity.
  return turned;
#else
  return uNormalMatrix * (dot(m[0], cofactor[0]) < 0.0 ? -turned : turned);
#endif
}
#ifdef COPIES
mat3 modelLinear() { return mat3(instanceMatrix); }
#else
mat3 modelLinear() { return mat3(uModel) * mat3(instanceMatrix); }
#endif
#else
vec3 modelNormal(vec3 n) { return uNormalMatrix * n; }
mat3 modelLinear() { return mat3(uModel); }
#endif
`;
