import type { vec4 } from 'gl-matrix';
import { Mesh, type DrawContext, type SceneObject } from '../../src/core';

// A custom scene object: a faceted gem that circles the teapot. The renderer calls draw() for
// the shadow pass, the main view and every reflected view, with that pass's matrices, so the gem
// is reflected, clipped and shadowed without knowing about mirrors.

/** The 8 faces of an octahedron, counter-clockwise seen from outside. */
const FACES = [
  [0, 2, 4], [4, 2, 1], [1, 2, 5], [5, 2, 0],
  [0, 4, 3], [4, 1, 3], [1, 5, 3], [5, 0, 3],
];
const CORNERS = [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]];

export class OrbitingGem implements SceneObject {
  visible = true;
  castsShadow = true;
  private readonly mesh: Mesh;
  private time = Number.NaN;

  constructor(private readonly radius = 2.2, private readonly height = 1.3) {
    // Three vertices per face (none shared), so the computed normals are flat: facets.
    const positions = FACES.flatMap((face) => face.flatMap((corner) => CORNERS[corner]));
    const indices = Array.from({ length: positions.length / 3 }, (_, i) => i);
    this.mesh = new Mesh({ positions, indices }, { color: '#50c8a0', scale: [0.4, 0.65, 0.4], metalness: 0.2, roughness: 0.15 });
  }

  /** Called with the element's clock before each frame; true means "draw again". */
  update(time: number): boolean {
    if (time === this.time) return false;
    this.time = time;
    const p = this.mesh.position;
    p[0] = this.radius * Math.cos(0.7 * time);
    p[1] = this.height + 0.25 * Math.sin(2 * time);
    p[2] = this.radius * Math.sin(0.7 * time);
    this.mesh.rotation[1] = 2 * time;
    return true;
  }

  getBoundingSphere(out: vec4): boolean {
    return this.mesh.getBoundingSphere(out);
  }

  /**
   * Lit, shadowed, reflected and clipped by the built-in shader: drawMesh uploads the triangles
   * on first use, and the renderer frees them when the gem leaves the scene.
   */
  draw(context: DrawContext): void {
    context.drawMesh(this.mesh.geometry, this.mesh.modelMatrix(), this.mesh.material);
  }
}
