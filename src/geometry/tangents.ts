/**
 * Per-vertex tangents for normal mapping, for meshes that bring none (glTF's TANGENT is
 * optional): Lengyel's method. Each triangle's dP/du and dP/dv, solved from its edges and uv
 * differences, are summed at its vertices (weighted by area, as the unnormalised solution is);
 * each vertex's sum is made perpendicular to its normal (Gram-Schmidt) and normalised.
 *
 * The fourth component is glTF's handedness w, defined by bitangent = cross(normal, tangent) * w.
 * glTF's v runs down the image while its normal maps are "+Y up", so the bitangent must point
 * along decreasing v: w = +1 where cross(normal, dP/du) already points against dP/dv (an
 * unmirrored mapping), -1 where the uvs are mirrored. This is what the glTF Sample Viewer's
 * derivative tangents give (bitangent = cross(n, t)) for unmirrored uvs.
 *
 * A vertex whose triangles have no uv area (or no tangent direction at all) gets any unit
 * vector perpendicular to its normal, w = 1: the map is then read in an arbitrary but valid
 * frame rather than producing NaN.
 */
export function computeTangents(
  positions: ArrayLike<number>,
  normals: ArrayLike<number>,
  uvs: ArrayLike<number>,
  indices: ArrayLike<number>,
): Float32Array {
  const vertexCount = Math.floor(positions.length / 3);
  const tangentSum = new Float64Array(vertexCount * 3);
  const bitangentSum = new Float64Array(vertexCount * 3);
  for (let t = 0; t + 2 < indices.length; t += 3) {
    const a = indices[t];
    const b = indices[t + 1];
    const c = indices[t + 2];
    const e1x = positions[b * 3] - positions[a * 3];
    const e1y = positions[b * 3 + 1] - positions[a * 3 + 1];
    const e1z = positions[b * 3 + 2] - positions[a * 3 + 2];
    const e2x = positions[c * 3] - positions[a * 3];
    const e2y = positions[c * 3 + 1] - positions[a * 3 + 1];
    const e2z = positions[c * 3 + 2] - positions[a * 3 + 2];
    const du1 = uvs[b * 2] - uvs[a * 2];
    const dv1 = uvs[b * 2 + 1] - uvs[a * 2 + 1];
    const du2 = uvs[c * 2] - uvs[a * 2];
    const dv2 = uvs[c * 2 + 1] - uvs[a * 2 + 1];
    const det = du1 * dv2 - du2 * dv1;
    if (det === 0 || !Number.isFinite(det)) continue;
    // Unnormalised (times det): larger triangles weigh more; the sign keeps the direction.
    const sign = det > 0 ? 1 : -1;
    const tx = (e1x * dv2 - e2x * dv1) * sign;
    const ty = (e1y * dv2 - e2y * dv1) * sign;
    const tz = (e1z * dv2 - e2z * dv1) * sign;
    const bx = (e2x * du1 - e1x * du2) * sign;
    const by = (e2y * du1 - e1y * du2) * sign;
    const bz = (e2z * du1 - e1z * du2) * sign;
    addAt(tangentSum, a, tx, ty, tz);
    addAt(tangentSum, b, tx, ty, tz);
    addAt(tangentSum, c, tx, ty, tz);
    addAt(bitangentSum, a, bx, by, bz);
    addAt(bitangentSum, b, bx, by, bz);
    addAt(bitangentSum, c, bx, by, bz);
  }
  const out = new Float32Array(vertexCount * 4);
  for (let v = 0; v < vertexCount; v++) {
    const nx = normals[v * 3];
    const ny = normals[v * 3 + 1];
    const nz = normals[v * 3 + 2];
    let tx = tangentSum[v * 3];
    let ty = tangentSum[v * 3 + 1];
    let tz = tangentSum[v * 3 + 2];
    const along = nx * tx + ny * ty + nz * tz;
    tx -= nx * along;
    ty -= ny * along;
    tz -= nz * along;
    let length = Math.hypot(tx, ty, tz);
    if (!(length > 1e-20)) {
      // Any perpendicular: cross the normal with the axis it is least aligned with.
      const useX = Math.abs(nx) < 0.9;
      tx = useX ? 0 : -nz;
      ty = useX ? nz : 0;
      tz = useX ? -ny : nx;
      length = Math.hypot(tx, ty, tz) || 1;
      out.set([tx / length, ty / length, tz / length, 1], v * 4);
      continue;
    }
    tx /= length;
    ty /= length;
    tz /= length;
    // cross(n, t) against the summed dP/dv: the bitangent must point along decreasing v.
    const cx = ny * tz - nz * ty;
    const cy = nz * tx - nx * tz;
    const cz = nx * ty - ny * tx;
    const w = cx * bitangentSum[v * 3] + cy * bitangentSum[v * 3 + 1] + cz * bitangentSum[v * 3 + 2] > 0 ? -1 : 1;
    out[v * 4] = tx;
    out[v * 4 + 1] = ty;
    out[v * 4 + 2] = tz;
    out[v * 4 + 3] = w;
  }
  return out;
}

function addAt(sums: Float64Array, vertex: number, x: number, y: number, z: number): void {
  sums[vertex * 3] += x;
  sums[vertex * 3 + 1] += y;
  sums[vertex * 3 + 2] += z;
}
