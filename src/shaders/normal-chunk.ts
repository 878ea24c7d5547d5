// The lit fragment shader's normals: the interpolated one, the tangent-space normal map's bend of
// it, and an object-space map's normal (OBJECT_NORMALS: a simplified level's, baked from its full
// mesh, scene/baked-normals.ts). Uses hasMap, mapUv and the varyings, declared before it.

export const NORMAL_CHUNK = /* glsl */ `
// The interpolated normal, turned to the viewer on back faces.
vec3 surfaceNormal() {
  vec3 n = normalize(vNormal);
  // Two-sided: a back face seen through an opening is lit from its visible side.
  return gl_FrontFacing ? n : -n;
}

// n bent by the tangent-space normal m, in the tangent frame (made orthonormal again after
// interpolation).
vec3 bentNormal(vec3 n, vec3 m) {
  vec3 t = gl_FrontFacing ? vTangent : -vTangent;
  vec3 b = gl_FrontFacing ? vBitangent : -vBitangent;
  t -= n * dot(n, t);
  if (dot(t, t) < 1e-12) return n;
  t = normalize(t);
  b = cross(n, t) * (dot(cross(n, t), b) < 0.0 ? -1.0 : 1.0);
  return normalize(mat3(t, b, n) * m);
}

// The shading normal: the surface's, bent by the normal map; with an object-space map (a
// simplified level's, baked from its full mesh), the map's normal instead of the surface's.
vec3 shadingNormal() {
#ifdef OBJECT_NORMALS
  vec3 m = texture(uNormalMap, mapUv(2)).xyz * 2.0 - 1.0;
  vec3 n = normalize(mat3(uReflection) * (uNormalMatrix * m));
  return gl_FrontFacing ? n : -n;
#else
  vec3 n = surfaceNormal();
  if (!hasMap(2)) return n;
  vec3 m = texture(uNormalMap, mapUv(2)).xyz * 2.0 - 1.0;
  m.xy *= uNormalScale;
  return bentNormal(n, m);
#endif
}
`;
