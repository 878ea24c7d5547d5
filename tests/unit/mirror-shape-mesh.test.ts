import { describe, expect, it } from 'vitest';
import { checkPlanarMesh, MESH_PLANARITY_TOLERANCE } from '../../src/geometry/planar-mesh';
import { Mirror } from '../../src/render/mirror';
import { resolveMirrorOptions } from '../../src/render/mirror-options';

// A script mirror of any flat mesh: its plane found from its triangles, refused when a vertex
// is off that plane by more than the tolerance, or a triangle winds the other way.

/** A hexagon of radius 2 about (0, 1, -3) on the wall z = -3, counter-clockwise seen from +z. */
function hexagon(): { positions: number[]; indices: number[] } {
  const positions = [0, 1, -3];
  for (let i = 0; i < 6; i++) positions.push(2 * Math.cos((Math.PI * i) / 3), 1 + 2 * Math.sin((Math.PI * i) / 3), -3);
  const indices: number[] = [];
  for (let i = 0; i < 6; i++) indices.push(0, 1 + i, 1 + ((i + 1) % 6));
  return { positions, indices };
}

describe('checkPlanarMesh', () => {
  it('finds the plane, facing the side the triangles wind counter-clockwise from', () => {
    const { plane, data } = checkPlanarMesh(hexagon());
    expect(Array.from(plane)).toEqual([0, 0, 1, 3]);
    expect(Array.from(data.normals.slice(0, 6))).toEqual([0, 0, 1, 0, 0, 1]);
    const flipped = hexagon();
    for (let t = 0; t < flipped.indices.length; t += 3) [flipped.indices[t + 1], flipped.indices[t + 2]] = [flipped.indices[t + 2], flipped.indices[t + 1]];
    expect(Array.from(checkPlanarMesh(flipped).plane).map((v) => v + 0)).toEqual([0, 0, -1, -3]);
  });
  it('a tilted plane: every vertex within float32 rounding of it', () => {
    // The hexagon turned 30° about x: the plane's normal (0, -sin 30°, cos 30°).
    const mesh = hexagon();
    const [c, s] = [Math.cos(Math.PI / 6), Math.sin(Math.PI / 6)];
    for (let i = 0; i < mesh.positions.length; i += 3) {
      const [y, z] = [mesh.positions[i + 1], mesh.positions[i + 2]];
      mesh.positions[i + 1] = c * y - s * z;
      mesh.positions[i + 2] = s * y + c * z;
    }
    const { plane } = checkPlanarMesh(mesh);
    expect(plane[0]).toBeCloseTo(0, 6);
    expect(plane[1]).toBeCloseTo(-s, 6);
    expect(plane[2]).toBeCloseTo(c, 6);
  });
  it('a vertex off the plane by more than the tolerance is refused, naming it, its distance and the tolerance', () => {
    // The hexagon spans 4 x 3.46 (extent 5.29): the tolerance is 1e-4 of that, 5.29e-4.
    expect(MESH_PLANARITY_TOLERANCE).toBe(1e-4);
    const bent = hexagon();
    bent.positions[3 * 2 + 2] += 0.01;
    expect(() => checkPlanarMesh(bent)).toThrow(/mesh: vertex \d \(.*\) is [\d.e-]+ off the plane of the mesh; a mirror mesh must be flat, every vertex within 0.000529 of one plane \(0.0001 of its extent, 5.29\)/);
    const nearlyFlat = hexagon();
    nearlyFlat.positions[3 * 2 + 2] += 2e-4;
    expect(() => checkPlanarMesh(nearlyFlat)).not.toThrow();
  });
  it('refuses a triangle wound the other way, no area, no indices, bad arrays and meshes past the size limit', () => {
    const mixed = hexagon();
    [mixed.indices[1], mixed.indices[2]] = [mixed.indices[2], mixed.indices[1]];
    expect(() => checkPlanarMesh(mixed)).toThrow(/mesh: triangle 0 winds the other way from the rest/);
    expect(() => checkPlanarMesh({ positions: [0, 0, 0, 1, 1, 1, 2, 2, 2], indices: [0, 1, 2] })).toThrow(/mesh: the mesh has no area/);
    expect(() => checkPlanarMesh({ positions: [0, 0, 0], indices: [] })).toThrow(/^planar-mirror: mesh: indices must be/);
    expect(() => checkPlanarMesh({ positions: [0, 0, 0, 1, 0, 0, 0, 1, 0], indices: [0, 1, 7] })).toThrow(/^planar-mirror: mesh: /);
    expect(() => checkPlanarMesh({ positions: [0, 0, 0, 2e4, 0, 0, 0, 1, 0], indices: [0, 1, 2] })).toThrow(/mesh: the mesh is 20000 across, larger than 10000/);
  });
});

describe('Mirror with a mesh', () => {
  it('takes the mesh as its surface and plane; its corners bound the mesh in the mirror frame', () => {
    const m = new Mirror({ mesh: hexagon() });
    expect(m.shape).toBe('mesh');
    expect(Array.from(m.plane)).toEqual([0, 0, 1, 3]);
    expect(m.surfaceData.indices.length).toBe(18);
    // The wall z = -3 gets right = +x, up = +y about (0, 0, -3): x -2..2, y 1 - √3..1 + √3.
    const h = Math.sqrt(3);
    const expected = [-2, 1 - h, -3, 2, 1 - h, -3, 2, 1 + h, -3, -2, 1 + h, -3];
    m.corners.forEach((v, i) => expect(v).toBeCloseTo(expected[i], 5));
    // R maps z to -6 - z.
    expect(m.reflection[10]).toBeCloseTo(-1, 6);
    expect(m.reflection[14]).toBeCloseTo(-6, 6);
  });
  it('plane or shape beside a mesh, or while it is one, are refused; mesh: null returns to the shape on its plane', () => {
    expect(() => resolveMirrorOptions({ mesh: hexagon(), plane: [0, 1, 0, 0] }, 'addMirror')).toThrow(/addMirror: mesh and plane were both given/);
    expect(() => resolveMirrorOptions({ mesh: hexagon(), shape: 'ellipse' }, 'addMirror')).toThrow(/mesh and shape were both given/);
    expect(() => resolveMirrorOptions({ mesh: 'hexagon' }, 'addMirror')).toThrow(/addMirror: mesh must be \{ positions, indices \}/);
    const m = new Mirror({ mesh: hexagon(), shape: undefined });
    expect(() => m.set({ plane: [0, 1, 0, 0] })).toThrow(/Mirror.set: plane: this mirror is a mesh/);
    expect(() => m.set({ shape: 'ellipse' })).toThrow(/Mirror.set: shape: this mirror is a mesh/);
    m.set({ mesh: null, shape: 'ellipse', size: [2, 2] });
    expect(m.shape).toBe('ellipse');
    expect(Array.from(m.plane)).toEqual([0, 0, 1, 3]);
  });
});
