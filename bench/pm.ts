// planar-mirror side of the benchmark: the library's programmatic API, no element, so a
// variant without any mirror (an opaque floor quad) is possible.
import { vec3 } from 'gl-matrix';
import { createWebGL2Context } from '../src/gl/context.js';
import { loadGLTF, type GLTFModel } from '../src/loaders/gltf/load-gltf.js';
import { Mirror } from '../src/render/mirror.js';
import { Renderer } from '../src/render/renderer.js';
import { Scene } from '../src/scene/scene.js';
import { detailLevelsSettled } from '../src/scene/detail-library.js';
import { defaultLighting } from '../src/scene/lighting.js';
import { Quad, Sphere, Teapot } from '../src/scene/shapes.js';
import {
  CAMERA_HEIGHT,
  CAMERA_RADIUS,
  CAMERA_TARGET,
  GRID_POSITIONS,
  GRID_SCALE,
  COATED_TEAPOT,
  GLASS_SPHERE,
  MODEL_URL,
  PBR_TEAPOT,
  cameraAzimuth,
  modelTurn,
  teapotTurn,
  teapotY,
  type Variant,
} from './scene.js';

const DEG = 180 / Math.PI;

/**
 * BENCH-SCENE's lights in our shading model (glTF metallic-roughness since #10). three.js
 * r187 shades with albedo / pi * (hemisphere + 2.5 * N.L * shadow); our Lambert divides by pi
 * too, so the sun is 2.5. Our ambient light is the built-in studio environment (image-based),
 * three's the hemisphere light: the images are alike, not equal (docs/BENCHMARKS.md).
 */
const LIGHTING = { ...defaultLighting(), sunColor: [1, 1, 1] as [number, number, number], sunIntensity: 2.5, shadowIntensity: 1, environmentIntensity: 1, exposure: 1 };

/** An 8 x 4 wall mirror standing on the floor: `center` is 2 up (BENCH-SCENE.md). */
function wall(plane: [number, number, number, number], center: [number, number, number]): Mirror {
  return new Mirror({ plane, size: [8, 4], center });
}

export interface Runner {
  /** True when create() already drew frame 0 (the element announces its first frame itself). */
  readonly drewFirstFrame?: boolean;
  frame(t: number): void;
  read(): void;
  drawCalls(): number;
  triangles(): number;
  /** The last frame's synchronous draw call in ms (JS time: `drawFrames` or `render()`), where the page times it apart. */
  jsTime?: () => number;
  /** Shadow-map passes the last frame drew (the element's `stats.shadowPasses`). */
  shadowPasses?: () => number;
  /** The animated case: the animation's CPU cost a frame in ms (sampling and joint matrices), measured apart from the frames. */
  animationCost?: () => number;
  /**
   * Resolves once work the implementation does off the frame after load is done (planar-mirror:
   * the levels of detail of the scene's meshes): the timed frames are the steady state a page
   * shows a moment after load, not its first frames.
   */
  settled?: () => Promise<void>;
}

export async function create(canvas: HTMLCanvasElement, variant: Variant): Promise<Runner> {
  const gl = createWebGL2Context(canvas, { antialias: variant.antialias === true });
  const scene = new Scene();
  const teapots: Teapot[] = [];
  // The PBR case: a gold metal under the built-in studio (the element's default environment).
  const teapotOptions = variant.physical ? COATED_TEAPOT : variant.pbr ? PBR_TEAPOT : ({ color: '#c8a060' } as const);
  if (variant.physical) scene.add(new Sphere({ ...GLASS_SPHERE, segments: 32, ...(variant.plainGlass && { transmission: 0 }) }));
  // The glTF case: the model in place of the teapot (made to stand on y = 0, centred).
  let model: GLTFModel | null = null;
  if (variant.model) {
    model = await loadGLTF(MODEL_URL);
    scene.add(model);
  } else if (variant.teapots === 1) {
    teapots.push(new Teapot(teapotOptions));
  } else {
    for (const p of GRID_POSITIONS) teapots.push(new Teapot({ ...teapotOptions, position: p, scale: [GRID_SCALE, GRID_SCALE, GRID_SCALE] }));
  }
  for (const teapot of teapots) scene.add(teapot);
  const mirrors: Mirror[] = [];
  for (const id of variant.mirrors) {
    if (id === 'floor') mirrors.push(new Mirror({ plane: [0, 1, 0, 0], size: [8, 8], alpha: 0.4, color: '#9a9a9a' }));
    else if (id === 'wallX') mirrors.push(wall([1, 0, 0, 4], [-4, 2, 0]));
    else if (id === 'wallZ') mirrors.push(wall([0, 0, 1, 4], [0, 2, -4]));
    else mirrors.push(wall([-1, 0, 0, 7], [7, 2, 0]));
  }
  if (!variant.mirrors.includes('floor')) {
    scene.add(new Quad({ width: 8, height: 8, color: '#9a9a9a', roughness: 1, castsShadow: false }));
  }
  const renderer = new Renderer(gl, scene);
  renderer.setSize(canvas.width, canvas.height);
  renderer.mirrors = mirrors;
  const settings = renderer.settings;
  settings.recursion = variant.recursion;
  settings.shadowMapSize = 1024;
  settings.lighting = LIGHTING;
  // BENCH-SCENE's clear colour (the element's default is transparent).
  settings.clearColor = [0x20 / 255, 0x20 / 255, 0x20 / 255, 1];
  if ((variant as { shadows?: boolean }).shadows === false) settings.shadows = false;
  const light = renderer.light;
  vec3.set(light.position, 3, 8, 4);
  vec3.set(light.target, 0, 0, 0);
  light.extent = 4;
  light.near = 1;
  light.far = 20;
  const camera = renderer.camera;
  camera.fov = 45;
  camera.near = 0.1;
  camera.far = 100;
  vec3.copy(camera.target, CAMERA_TARGET);
  // (6 sin a, 3, 6 cos a) around (0, 0.5, 0): distance 6.5, elevation atan(2.5 / 6), azimuth a.
  const rise = CAMERA_HEIGHT - CAMERA_TARGET[1];
  camera.distance = Math.hypot(CAMERA_RADIUS, rise);
  camera.elevation = Math.atan2(rise, CAMERA_RADIUS) * DEG;
  const pixel = new Uint8Array(4);
  return {
    frame(t: number): void {
      camera.azimuth = cameraAzimuth(t) * DEG;
      if (model) {
        model.rotation[1] = modelTurn(t);
      } else if (variant.teapots === 1) {
        teapots[0].position[1] = teapotY(t);
        teapots[0].rotation[1] = teapotTurn(t);
      } else {
        for (let k = 0; k < teapots.length; k++) teapots[k].rotation[1] = teapotTurn(t) + k;
      }
      renderer.render();
    },
    read(): void {
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
    },
    drawCalls: () => renderer.stats.drawCalls,
    triangles: () => renderer.stats.triangles,
    settled: detailLevelsSettled,
  };
}
