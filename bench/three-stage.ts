// What every three.js bench page starts from (three.ts, three-built.ts): BENCH-SCENE's
// renderer (clear colour, PCF shadows, every draw of the frame counted), camera and sun, and at
// the element's quality (`physical`) RoomEnvironment through PMREM with Neutral tone mapping
// instead of the hemisphere light.
import {
  DirectionalLight,
  HemisphereLight,
  NeutralToneMapping,
  PCFShadowMap,
  PMREMGenerator,
  type Object3D,
  PerspectiveCamera,
  Scene,
  WebGLRenderer,
} from 'three';
import { RoomEnvironment } from 'three/examples/jsm/environments/RoomEnvironment.js';
import type { Reflector } from 'three/examples/jsm/objects/Reflector.js';
import type { Runner } from './pm.js';

export interface ThreeStage {
  readonly renderer: WebGLRenderer;
  readonly scene: Scene;
  readonly camera: PerspectiveCamera;
  readonly sun: DirectionalLight;
  readonly gl: WebGL2RenderingContext;
}

/** The renderer on `canvas` (antialiased or not), an empty scene lit by BENCH-SCENE's sun (shadow frustum +-4, near 1, far 20). */
export function threeStage(canvas: HTMLCanvasElement, antialias: boolean, physical: boolean): ThreeStage {
  const renderer = new WebGLRenderer({ canvas, antialias, stencil: true });
  renderer.setPixelRatio(1);
  renderer.setSize(canvas.width, canvas.height, false);
  renderer.setClearColor(0x202020);
  renderer.shadowMap.enabled = true;
  renderer.shadowMap.type = PCFShadowMap;
  // Count every draw of the frame (shadow map and reflector passes too): reset per frame by hand.
  renderer.info.autoReset = false;
  const scene = new Scene();
  const camera = new PerspectiveCamera(45, canvas.width / canvas.height, 0.1, 100);
  if (physical) {
    // The PBR and glTF cases: image-based light from RoomEnvironment, prefiltered once by PMREM
    // (as the three.js examples do), instead of the hemisphere light; Neutral tone mapping, as ours.
    const pmrem = new PMREMGenerator(renderer);
    scene.environment = pmrem.fromScene(new RoomEnvironment(), 0.04).texture;
    pmrem.dispose();
    renderer.toneMapping = NeutralToneMapping;
  } else {
    scene.add(new HemisphereLight(0xffffff, 0x404040, 1));
  }
  const sun = new DirectionalLight(0xffffff, 2.5);
  sun.position.set(3, 8, 4);
  sun.castShadow = true;
  sun.shadow.mapSize.set(1024, 1024);
  const sc = sun.shadow.camera;
  sc.left = -4;
  sc.right = 4;
  sc.top = 4;
  sc.bottom = -4;
  sc.near = 1;
  sc.far = 20;
  scene.add(sun);
  return { renderer, scene, camera, sun, gl: renderer.getContext() as WebGL2RenderingContext };
}

/** Each reflector's own pass renders the scene with the other reflectors hidden: 1 + N passes a frame (BENCH-SCENE's single bounce). */
export function singleBounce(reflectors: readonly Reflector[]): void {
  for (const r of reflectors) {
    const others: Object3D[] = reflectors.filter((o) => o !== r);
    const original = r.onBeforeRender;
    r.onBeforeRender = function (...args: Parameters<typeof original>) {
      for (const o of others) o.visible = false;
      original.apply(this, args);
      for (const o of others) o.visible = true;
    };
  }
}

/**
 * The bench's runner over a stage: each frame `place(t)` sets the camera and the scene, then one
 * `render()`, timed on its own (its JS time) with every draw of it counted; `read` is the
 * one-pixel read-back that waits for the frame.
 */
export function threeRunner(stage: ThreeStage, place: (t: number) => void, extra: Partial<Runner> = {}): Runner {
  const { renderer, scene, camera, gl } = stage;
  const pixel = new Uint8Array(4);
  let calls = 0;
  let triangles = 0;
  let js = 0;
  return {
    ...extra,
    frame(t: number): void {
      place(t);
      renderer.info.reset();
      const t0 = performance.now();
      renderer.render(scene, camera);
      js = performance.now() - t0;
      calls = renderer.info.render.calls;
      triangles = renderer.info.render.triangles;
    },
    read(): void {
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
    },
    drawCalls: () => calls,
    triangles: () => triangles,
    jsTime: () => js,
  };
}
