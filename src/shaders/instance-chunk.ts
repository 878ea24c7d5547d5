// The per-copy matrix of an instanced draw (src/gl/gpu-instances.ts), for the vertex shaders'
// INSTANCED variants: `modelPoint(p)` places a vertex by the copy's matrix, then the draw's;
// `modelNormal(n)` and `modelLinear()` (lit shader only, INSTANCE_NORMAL_CHUNK) turn normals
// and surface directions the same way. Without INSTANCED they are the uniforms' products, so
// the plain variants compute exactly what they did.

export const INSTANCE_CHUNK = /* glsl */ `
#ifdef INSTANCED
layout(location = 12) in mat4 instanceMatrix;
// Two matrix-vector products a vertex, rather than a matrix product and one.
vec4 modelPoint(vec3 p) { return uModel * (instanceMatrix * vec4(p, 1.0)); }
#else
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
  return uNormalMatrix * (dot(m[0], cofactor[0]) < 0.0 ? -turned : turned);
}
mat3 modelLinear() { return mat3(uModel) * mat3(instanceMatrix); }
#else
vec3 modelNormal(vec3 n) { return uNormalMatrix * n; }
mat3 modelLinear() { return mat3(uModel); }
#endif
`;
