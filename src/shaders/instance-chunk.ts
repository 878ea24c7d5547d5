// The per-copy matrix of an instanced draw (src/gl/gpu-instances.ts), for the vertex shaders'
// INSTANCED variants: `instanceModel()` is the draw's model matrix times the copy's, and
// `instanceNormalMatrix` its normal matrix. Without INSTANCED they are the uniforms, so the plain
// variants compute exactly what they did.

export const INSTANCE_CHUNK = /* glsl */ `
#ifdef INSTANCED
layout(location = 12) in mat4 instanceMatrix;
mat4 instanceModel() { return uModel * instanceMatrix; }
// The inverse transpose without an inverse: the cofactor matrix is it times the determinant, and
// normals are normalised later, so only the determinant's sign is put back (a mirrored copy's
// normals point out, as the inverse would have them).
mat3 normalMatrixOf(mat4 model) {
  mat3 m = mat3(model);
  mat3 cofactor = mat3(cross(m[1], m[2]), cross(m[2], m[0]), cross(m[0], m[1]));
  return dot(m[0], cofactor[0]) < 0.0 ? -cofactor : cofactor;
}
#else
mat4 instanceModel() { return uModel; }
#endif
`;
