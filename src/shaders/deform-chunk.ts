// The one vertex path of skinned and morphed meshes, included by every program that draws a
// scene object's triangles (the lit program's variants and the depth program's, for the views,
// every reflection level and the shadow map) under `#define DEFORM`: morph targets first, then
// skinning, in the mesh's own space, before the model matrix (glTF's order).

export const DEFORM_CHUNK = /* glsl */ `
#ifdef DEFORM
layout(location = 6) in uvec4 joints0;
layout(location = 7) in vec4 weights0;
layout(location = 8) in uvec4 joints1;
layout(location = 9) in vec4 weights1;
// Joint j's matrix is row j, its columns texels 0 to 3 (gpu-deformation.ts).
uniform highp sampler2D uJointMatrices;
// Target t's weight is texel t.
uniform highp sampler2D uMorphWeights;
// Texel (t * uMorphVertices + vertex) * uMorphAttributes + k, k: 0 position, 1 normal, 2 tangent.
uniform highp sampler2D uMorphDeltas;
uniform int uSkinSets;        // 0 none, 1 JOINTS_0, 2 JOINTS_0 and JOINTS_1
uniform int uMorphTargets;    // 0 none
uniform int uMorphVertices;
uniform int uMorphAttributes; // 1 to 3
uniform int uMorphWidth;      // texels a row

mat4 jointMatrix(uint joint) {
  int row = int(joint);
  return mat4(
    texelFetch(uJointMatrices, ivec2(0, row), 0),
    texelFetch(uJointMatrices, ivec2(1, row), 0),
    texelFetch(uJointMatrices, ivec2(2, row), 0),
    texelFetch(uJointMatrices, ivec2(3, row), 0));
}

vec3 morphDelta(int texel) {
  return texelFetch(uMorphDeltas, ivec2(texel % uMorphWidth, texel / uMorphWidth), 0).xyz;
}

// gl_VertexID is the vertex's index in its arrays: drawElements passes the index value.
void deform(inout vec3 position, inout vec3 normal, inout vec3 tangent) {
  for (int t = 0; t < uMorphTargets; t++) {
    float weight = texelFetch(uMorphWeights, ivec2(t, 0), 0).r;
    if (weight == 0.0) continue;
    int texel = (t * uMorphVertices + gl_VertexID) * uMorphAttributes;
    position += weight * morphDelta(texel);
    if (uMorphAttributes > 1) normal += weight * morphDelta(texel + 1);
    if (uMorphAttributes > 2) tangent += weight * morphDelta(texel + 2);
  }
  if (uSkinSets == 0) return;
  mat4 skin = weights0.x * jointMatrix(joints0.x) + weights0.y * jointMatrix(joints0.y)
    + weights0.z * jointMatrix(joints0.z) + weights0.w * jointMatrix(joints0.w);
  if (uSkinSets > 1) {
    skin += weights1.x * jointMatrix(joints1.x) + weights1.y * jointMatrix(joints1.y)
      + weights1.z * jointMatrix(joints1.z) + weights1.w * jointMatrix(joints1.w);
  }
  position = (skin * vec4(position, 1.0)).xyz;
  // Joints rotate and scale about evenly: their linear part carries normals well enough (as in
  // three.js and the Khronos viewer), and the lit shader normalises.
  normal = mat3(skin) * normal;
  tangent = mat3(skin) * tangent;
}
#endif
`;
