import { Box, loadOBJ, MeshObject, Sphere, StaticBatch, type SceneObject } from '../src/core';
import type { PlanarMirrorElement } from '../src/index';
import { archPoints } from '../site/examples/arch-points';
import type { StatusLine } from './status-line';

/** What a demo needs from the page: set attributes (controls follow), and tell it the scene changed. */
export interface DemoHost {
  setAttributes(attributes: Readonly<Record<string, string | null>>): void;
  changed(): void;
}

type Attributes = Readonly<Record<string, string | null>>;

/**
 * A wall at x = -4 facing +x, one at z = -4 facing +z, both standing on the floor (centred 2
 * up): with the floor, a corner of three mirrors.
 */
const ROOM_WALLS: readonly Attributes[] = [
  { plane: '1 0 0 4', size: '8 4', center: '-4 2 0', up: '0 1 0', alpha: '0.25' },
  { plane: '0 0 1 4', size: '8 4', center: '0 2 -4', up: '0 1 0', alpha: '0.25' },
];

/** Two walls facing each other across x = ±3, standing on the floor: reflections of reflections, recursion deep. */
const CORRIDOR_WALLS: readonly Attributes[] = [
  { plane: '1 0 0 3', size: '24 4', center: '-3 2 0', up: '0 1 0', alpha: '0.15' },
  { plane: '-1 0 0 3', size: '24 4', center: '3 2 0', up: '0 1 0', alpha: '0.15' },
];

/**
 * A bathroom: no floor mirror (the teapot on an opaque floor), a round mirror on the wall
 * x = -4 and an arched window mirror on the wall z = -4, standing on the floor.
 */
const SHAPED_WALLS: readonly Attributes[] = [
  { plane: '1 0 0 4', size: '2.4 2.4', center: '-4 1.8 0.6', up: '0 1 0', shape: 'ellipse', alpha: '0.1' },
  { plane: '0 0 1 4', center: '0.4 1.8 -4', up: '0 1 0', shape: 'polygon', points: archPoints(2.4, 3.4), alpha: '0.1' },
];

/**
 * The "Demos" buttons. A mirror demo replaces the previous one's `<mirror-surface>` children, an
 * object demo its own objects; Reset removes everything. None throws: failures (a missing
 * file, an unfinished feature) go to the status line.
 */
export class Demos {
  /** Script-added objects, tagged by the demo that added them. */
  private readonly added: { object: SceneObject; note: string; tag: string }[] = [];
  /** The "Levels of detail" switch: what every object and the model are given. */
  private levelOfDetail = true;

  constructor(
    private readonly element: PlanarMirrorElement,
    private readonly host: DemoHost,
    private readonly status: StatusLine,
    private readonly initialAttributes: Attributes,
  ) {}

  /** Statements for the snippet's script: what was added from script and so is not in the markup. */
  get notes(): readonly string[] {
    return this.added.map((entry) => entry.note).filter((note) => note !== '');
  }

  roomOfMirrors(): void {
    this.run('Room of mirrors', () => {
      this.removeWalls();
      this.host.setAttributes({ preset: 'teapot', masking: null, recursion: '2', 'camera-orbit': '45 20 11', 'camera-target': null, plane: null, size: null });
      this.addWalls(ROOM_WALLS);
    });
  }

  infiniteCorridor(): void {
    this.run('Infinite corridor', () => {
      this.removeWalls();
      this.host.setAttributes({ preset: 'teapot', masking: null, recursion: '4', 'camera-orbit': '31 5 10.5', 'camera-target': '-3 1 0', plane: null, size: '6 24' });
      this.addWalls(CORRIDOR_WALLS);
    });
  }

  shapedMirrors(): void {
    this.run('Round and arched mirrors', () => {
      this.removeWalls();
      this.host.setAttributes({ preset: 'teapot', masking: null, recursion: '2', 'camera-orbit': '45 8 10', 'camera-target': '-1.5 1.5 -1.5', plane: 'none', size: null });
      this.addWalls(SHAPED_WALLS);
    });
  }

  customObjects(): void {
    this.run('Custom object', () => {
      this.removeObjects('custom');
      // Tilted through the floor: with clipping="none" its buried end shows up in the reflection.
      const box = new Box({ position: [2, 0.2, -1.2], rotation: [0, 0.5, 0.6], width: 0.5, height: 2, depth: 0.5, color: '#4080c0' });
      this.addObject('custom', box, 'element.scene.add(new Box({ position: [2, 0.2, -1.2], rotation: [0, 0.5, 0.6], width: 0.5, height: 2, depth: 0.5, color: "#4080c0" }));');
      this.addObject('custom', new Sphere({ position: [-2, 0.7, 1.5], radius: 0.6, color: '#60b070' }), 'element.scene.add(new Sphere({ position: [-2, 0.7, 1.5], radius: 0.6, color: "#60b070" }));');
    });
  }

  /** 400 still boxes in 8 colours around the teapot, merged into one StaticBatch: a few draws a pass instead of 400. */
  batchedBoxes(): void {
    this.run('Static batch', () => {
      this.removeObjects('batch');
      const colours = ['#c04040', '#40a060', '#4060c0', '#c0a030', '#a040a0', '#30a0a0', '#d07030', '#808080'];
      const boxes = [];
      for (let i = 0; i < 400; i++) {
        const x = (i % 20) - 9.5, z = Math.floor(i / 20) - 9.5;
        if (Math.abs(x) < 2.5 && Math.abs(z) < 2.5) continue; // leave the teapot room
        boxes.push(new Box({ position: [x * 0.4, 0.1, z * 0.4], rotation: [0, i, 0], width: 0.2, height: 0.2 + (i % 5) * 0.06, depth: 0.2, color: colours[i % 8] }));
      }
      const batch = new StaticBatch(boxes);
      this.addObject('batch', batch, `// ${boxes.length} Boxes on a grid, ${colours.length} colours: element.scene.add(new StaticBatch(boxes)); (${batch.pieceCount} pieces)`);
    });
  }

  /**
   * 160 smooth spheres (1,840 triangles each) in rows behind the model, on a floor mirror made
   * 12 x 12 to hold them: the far ones draw simplified levels, within half a pixel of the full
   * surface (the stats' triangle count shows it; the "Levels of detail" switch draws them whole).
   * Equal spheres share one geometry, so each pass gathers them into a few instanced draws, each
   * copy in its own colour (the stats' gathered draws).
   */
  sphereField(): void {
    this.run('Sphere field (levels of detail)', () => {
      this.removeObjects('field');
      this.host.setAttributes({ size: '12 12' });
      // One snippet line for the 160: the loop that makes them.
      const note = 'for (let i = 0; i < 160; i++) element.scene.add(new Sphere({ position: [(i % 16) * 0.55 - 4.1, 0.25, -1.4 - Math.floor(i / 16) * 0.5], radius: 0.22, segments: 40 }));';
      for (let i = 0; i < 160; i++) {
        const x = (i % 16) * 0.55 - 4.1, z = -1.4 - Math.floor(i / 16) * 0.5;
        const sphere = new Sphere({ position: [x, 0.25, z], radius: 0.22, segments: 40, color: `hsl(${(i * 37) % 360} 65% 55%)`, roughness: 0.35 });
        this.addObject('field', sphere, i === 0 ? note : '');
      }
    });
  }

  async objModel(): Promise<void> {
    // Relative to the page, so that the built site works from any folder of a server.
    const url = 'models/pyramid.obj';
    this.status.info(`Loading ${url}…`);
    try {
      const pyramid = await loadOBJ(url, { position: [-2.2, 0, -2], scale: [0.8, 0.8, 0.8], color: '#c05a50' });
      this.removeObjects('obj');
      // The snippet's URL is absolute: pasted into another page, the model still loads.
      const absolute = new URL(url, document.baseURI).href;
      this.addObject('obj', pyramid, `element.scene.add(await loadOBJ(${JSON.stringify(absolute)}, { position: [-2.2, 0, -2], scale: [0.8, 0.8, 0.8], color: "#c05a50" }));`);
      this.status.info(`Demo: OBJ model (${url}, ${pyramid.geometry.indices.length / 3} triangles) added.`);
    } catch (error) {
      this.status.error(`OBJ model failed: ${error instanceof Error ? error.message : String(error)}`);
    }
  }

  reset(): void {
    this.run('Reset', () => {
      this.removeWalls();
      this.removeObjects();
      const attributes: Record<string, string | null> = {};
      for (const attribute of Array.from(this.element.attributes)) {
        if (attribute.name !== 'tabindex' && attribute.name !== 'style') attributes[attribute.name] = null;
      }
      this.host.setAttributes({ ...attributes, ...this.initialAttributes });
    });
  }

  private run(name: string, action: () => void): void {
    try {
      action();
      this.status.info(`Demo: ${name}.`);
    } catch (error) {
      this.status.error(`${name} failed: ${error instanceof Error ? error.message : String(error)}`);
    }
    this.host.changed();
  }

  private removeWalls(): void {
    for (const child of Array.from(this.element.querySelectorAll(':scope > mirror-surface'))) child.remove();
  }

  private addWalls(walls: readonly Attributes[]): void {
    for (const wall of walls) {
      const surface = document.createElement('mirror-surface');
      this.status.listen(surface);
      for (const [name, value] of Object.entries(wall)) if (value !== null) surface.setAttribute(name, value);
      this.element.append(surface);
    }
  }

  /**
   * The "Levels of detail" switch: each MeshObject's and the `src` model's `levelOfDetail` (on:
   * where small, they draw simplified meshes within half a pixel of the full surface; the stats'
   * triangle count shows the difference). Also called after each model load, for the new model.
   */
  setLevelOfDetail(on: boolean): void {
    this.levelOfDetail = on;
    for (const object of this.element.scene.objects) if (object instanceof MeshObject) object.levelOfDetail = on;
    if (this.element.model) this.element.model.levelOfDetail = on;
    this.element.requestRender();
  }

  private addObject(tag: string, object: SceneObject, note: string): void {
    if (object instanceof MeshObject) object.levelOfDetail = this.levelOfDetail;
    this.element.scene.add(object);
    this.added.push({ object, note, tag });
    this.host.changed();
  }

  /** Removes the objects a demo added (all of them without a tag). */
  private removeObjects(tag?: string): void {
    for (let i = this.added.length - 1; i >= 0; i--) {
      if (tag !== undefined && this.added[i].tag !== tag) continue;
      this.element.scene.remove(this.added[i].object);
      this.added.splice(i, 1);
    }
  }
}
