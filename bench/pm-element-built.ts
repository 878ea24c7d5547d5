// planar-mirror side of the generated scenes (bench/built-scenes.ts, issue #26) as a page builds
// them: a `<planar-mirror preset="none">` whose scene the page fills with
// `element.scene.add(new MeshObject(geometry, options))` or one `new InstancedMesh(geometry,
// matrices, options)` ('planar-mirror/core'), its own mirror the floor mirror, the walls
// `<mirror-surface>` children, the clock paused; each frame
// `cameraOrbit`, `drawFrames(1, 0)` (timed on its own: the frame's JS time) and the one-pixel
// read-back of what it shows.
import { InstancedMesh, MeshObject, StaticBatch, type MeshData } from '../src/core.js';
import { rendererOf } from '../src/element/debug-info.js';
import type { PlanarMirrorElement } from '../src/index.js';
import { PEBBLE_MATERIAL, SHOWROOM_CAMERA, SHOWROOM_HALF, SHOWROOM_WALL_HEIGHT, pebbles, showroom } from './built-scenes.js';
import { benchLook, benchOrbit, mountElement, pixelReader, type ElementMarkup } from './element-mount.js';
import type { Runner } from './pm.js';
import { cameraAzimuth, type Variant } from './scene.js';

const DEG = 180 / Math.PI;

/**
 * The element of a generated scene: preset="none", paused, its own floor mirror at opacity 0.4
 * (the showroom's 30 x 30 with two 30 x 4 wall mirrors and its camera target; the pebbles'
 * BENCH-SCENE's 8 x 8), BENCH-SCENE's look.
 */
function builtMarkup(variant: Variant, orbit: readonly number[]): ElementMarkup {
  const room = variant.built === 'showroom';
  const side = room ? 2 * SHOWROOM_HALF : 8;
  const h = SHOWROOM_WALL_HEIGHT;
  const wall = (plane: string, center: string) => ({ plane, size: `${side} ${h}`, center, up: '0 1 0' });
  return {
    attributes: {
      preset: 'none',
      paused: '',
      time: '0',
      antialias: variant.elementAntialias ?? '4',
      recursion: String(variant.recursion),
      plane: '0 1 0 0',
      size: `${side} ${side}`,
      alpha: '0.4',
      ...benchLook(orbit),
      ...(room ? { 'camera-target': SHOWROOM_CAMERA.target.join(' ') } : {}),
    },
    surfaces: room ? [wall(`1 0 0 ${SHOWROOM_HALF}`, `${-SHOWROOM_HALF} ${h / 2} 0`), wall(`0 0 1 ${SHOWROOM_HALF}`, `0 ${h / 2} ${-SHOWROOM_HALF}`)] : [],
  };
}

/** The 10,000 pebbles as one InstancedMesh: one draw a pass, culled as a group. */
function addPebbles(element: PlanarMirrorElement): void {
  const built = pebbles();
  element.scene.add(new InstancedMesh(built.mesh, built.matrices, { ...PEBBLE_MATERIAL }));
}

/** Where the camera stands at t = 0 (OrbitCamera's placement). */
function cameraAtStart(): [number, number, number] {
  const { target, distance, elevation } = SHOWROOM_CAMERA;
  const a = cameraAzimuth(0);
  const e = elevation / DEG;
  return [target[0] + distance * Math.cos(e) * Math.sin(a), target[1] + distance * Math.sin(e), target[2] + distance * Math.cos(e) * Math.cos(a)];
}

/**
 * The 2,000 meshes, sharing one MeshData per shape (one upload each), in grid order or, with
 * `nearFirst`, nearest the camera's start first (the element draws opaque objects in scene
 * order: a diagnosis of what drawing order is worth, the camera moving 1.4 degrees in the frames timed);
 * with `batched`, merged into one StaticBatch instead (pieces of `batchTriangles`, else its default).
 */
function addShowroom(element: PlanarMirrorElement, variant: Variant): void {
  const built = showroom();
  const shapes: MeshData[] = built.shapes;
  const items = [...built.items];
  if (variant.nearFirst === true) {
    const eye = cameraAtStart();
    const distance = (p: readonly number[]) => Math.hypot(p[0] - eye[0], p[1] - eye[1], p[2] - eye[2]);
    items.sort((x, y) => distance(x.position) - distance(y.position));
  }
  const objects: MeshObject[] = [];
  for (const item of items) {
    const material = built.materials[item.material];
    const s = item.scale;
    objects.push(
      new MeshObject(shapes[item.shape], {
        position: item.position,
        rotation: [0, item.turn, 0],
        scale: [s, s, s],
        color: material.color,
        metalness: material.metalness,
        roughness: material.roughness,
        levelOfDetail: variant.fullDetail !== true,
      }),
    );
  }
  if (variant.batched) element.scene.add(new StaticBatch(objects, { maxTriangles: variant.batchTriangles }));
  else for (const object of objects) element.scene.add(object);
}

/** Mounts the element with its scene filled; resolves once its `load` says frame 0 is on screen. */
export async function create(canvas: HTMLCanvasElement, variant: Variant): Promise<Runner> {
  const room = variant.built === 'showroom';
  // The showroom's camera inside the room; the pebbles' BENCH-SCENE's.
  const place = (out: [number, number, number], t: number) => {
    if (!room) return benchOrbit(out, t);
    out[0] = cameraAzimuth(t) * DEG;
    out[1] = SHOWROOM_CAMERA.elevation;
    out[2] = SHOWROOM_CAMERA.distance;
    return out;
  };
  const orbit = place([0, 0, 0], 0);
  const element = await mountElement(canvas, builtMarkup(variant, orbit), room ? (el) => addShowroom(el, variant) : addPebbles);
  // The before of the gathered draws: an internal setting (the renderer's), not the element's API.
  if (variant.instancing === false) rendererOf(element)!.settings.instancing = false;
  let js = 0;
  return {
    drewFirstFrame: true,
    frame(t: number): void {
      element.cameraOrbit = place(orbit, t);
      const t0 = performance.now();
      element.drawFrames(1, 0);
      js = performance.now() - t0;
    },
    read: pixelReader(element),
    drawCalls: () => element.stats?.drawCalls ?? 0,
    triangles: () => element.stats?.triangles ?? 0,
    jsTime: () => js,
    shadowPasses: () => element.stats?.shadowPasses ?? 0,
  };
}
