// The benchmark scene of ../shared/BENCH-SCENE.md as plain numbers, shared by both
// implementations so that they cannot drift apart. Units: y up, angles in radians.

export const WIDTH = 960;
export const HEIGHT = 540;
/** Frames are drawn at t = i / 60 s; nothing reads the wall clock. */
export const FPS = 60;

/** Camera azimuth at time t; position (6 sin a, 3, 6 cos a), looking at (0, 0.5, 0). */
export function cameraAzimuth(t: number): number {
  return 0.5 + 0.25 * t;
}
export const CAMERA_RADIUS = 6;
export const CAMERA_HEIGHT = 3;
export const CAMERA_TARGET: readonly [number, number, number] = [0, 0.5, 0];

/** The single teapot: (0, 1 + 0.5 sin t, 0), turned about y by 0.8 t. */
export function teapotY(t: number): number {
  return 1 + 0.5 * Math.sin(t);
}
export function teapotTurn(t: number): number {
  return 0.8 * t;
}

/**
 * The 20-teapot variant: teapots of scale 0.3 (local y -0.3..0.3) standing on the floor
 * (y = 0.3) on a 5 x 4 grid, x in {-3, -1.5, 0, 1.5, 3}, z in {-2.25, -0.75, 0.75, 2.25};
 * teapot k turns about y by 0.8 t + k (they do not bob).
 */
export const GRID_SCALE = 0.3;
export const GRID_POSITIONS: readonly (readonly [number, number, number])[] = (() => {
  const out: [number, number, number][] = [];
  for (let row = 0; row < 4; row++) {
    for (let column = 0; column < 5; column++) out.push([-3 + 1.5 * column, GRID_SCALE, -2.25 + 1.5 * row]);
  }
  return out;
})();

/** One benchmark case. Mirrors: 'floor' (plane 0 1 0 0, 8x8), 'wallX' at (-4, 2, 0) facing +x,
 * 'wallZ' at (0, 2, -4) facing +z (both 8 wide, 4 high), 'wallFar' at (7, 2, 0) facing -x. */
export interface Variant {
  id: string;
  label: string;
  mirrors: readonly ('floor' | 'wallX' | 'wallZ' | 'wallFar')[];
  teapots: 1 | 20;
  /** planar-mirror's recursion setting. */
  recursion: number;
  /** three.js: Reflector multisampling (BENCH-SCENE: default 4). */
  multisample: number;
  /** three.js: hide the reflectors from each other's passes (single bounce). */
  singleBounce: boolean;
  /**
   * The physically based case: the teapot in {@link PBR_TEAPOT}, lit by the sun and an
   * environment (planar-mirror: its built-in studio; three.js: MeshStandardMaterial with
   * RoomEnvironment through PMREMGenerator as scene.environment, Neutral tone mapping).
   */
  pbr?: boolean;
  /**
   * The glTF case: {@link MODEL_URL} instead of the teapot, standing on the floor and turning
   * (planar-mirror: loadGLTF or `<planar-mirror src>`; three.js: GLTFLoader), lit as the PBR case.
   */
  model?: boolean;
  /** planar-mirror through `<planar-mirror>` (bench/pm-element.ts) instead of `Renderer`. */
  element?: boolean;
  /** The element's `antialias` attribute ('off' or a sample count; bench/pm-element-scene.ts writes '4' when unset). */
  elementAntialias?: 'off' | '2' | '4' | '8';
  /** This many elements of 320 x 240 on one page, drawn by their own animation frames (bench/many-elements.ts). */
  many?: number;
  /** What one element draws while idle (bench/idle-element.ts): `paused` and unchanged, or not paused and scrolled off screen. */
  idle?: 'paused' | 'offscreen';
  /** The glossy-floor case (#15): the element's floor mirror at this `roughness`. */
  glossy?: boolean;
  roughness?: number;
  /** three.js: a two-pass Gaussian on the floor Reflector's target (bench/three-blur.ts). */
  blur?: boolean;
  /**
   * The animated case (#24): {@link WALKER_URL} walking ("Walk", a 1 s loop) on the floor mirror
   * instead of the teapot, its animation at the frame's time (planar-mirror: `<planar-mirror src
   * autoplay>` on its clock; three.js: GLTFLoader + AnimationMixer.setTime), lit as the PBR case.
   */
  walker?: boolean;
  /**
   * The generated scenes of issue #26 (bench/built-scenes.ts), in place of the teapot: the
   * showroom (2,000 meshes, a 30 x 30 floor mirror and two wall mirrors, the camera inside) or
   * the pebbles (10,000 instances of one small mesh on the floor mirror). Nothing moves in them.
   */
  built?: 'showroom' | 'pebbles';
  /** The showroom's meshes added to the element's scene nearest the camera first (a diagnosis of drawing order). */
  nearFirst?: boolean;
  /** The showroom's MeshObjects made with `levelOfDetail: false`: every pass draws the full meshes (the element before levels of detail). */
  fullDetail?: boolean;
  /** Built scenes through the element: false draws every object alone (RendererSettings.instancing off), for the gathered draws' before/after. */
  instancing?: boolean;
  /** The showroom's meshes merged by material into one StaticBatch (static batching, #26), `batchTriangles` a piece at most. */
  batched?: boolean;
  batchTriangles?: number;
  /**
   * The canvas's size as a fraction of 960 x 540 (default 1): a small canvas keeps the vertex
   * work and drops most of the pixels, which splits a frame's cost between the two.
   */
  scale?: number;
  /** The glTF model stands still (the camera orbits): the static case of the shadow map. */
  still?: boolean;
  /** Both canvases multisampled (`antialias: true`; the element's default). Default false. */
  antialias?: boolean;
  /**
   * The material extensions' case (#27): the teapot in {@link COATED_TEAPOT} and the glass sphere
   * {@link GLASS_SPHERE} beside it, lit as the PBR case (three.js: MeshPhysicalMaterial for both).
   * `plainGlass`: the sphere opaque (transmission 0), to measure what transmission costs.
   */
  physical?: boolean;
  plainGlass?: boolean;
}

/** The physical case's teapot: red car paint under a clear coat (KHR_materials_clearcoat). */
export const COATED_TEAPOT = { color: '#a01818', metalness: 0.3, roughness: 0.5, clearcoat: 1, clearcoatRoughness: 0.05 } as const;
/** The physical case's glass sphere beside the teapot: radius 0.6, its thickness its diameter. */
export const GLASS_SPHERE = { radius: 0.6, position: [1.9, 0.6, 0.6] as [number, number, number], color: '#ffffff', roughness: 0.05, transmission: 1, thickness: 1.2, ior: 1.5 } as const;

/** The PBR cases' teapot: gold (glTF's linear 1, 0.766, 0.336 in sRGB), fully metallic, roughness 0.3. */
export const PBR_TEAPOT = { color: '#ffe39d', metalness: 1, roughness: 0.3 } as const;

/**
 * The glTF case's model (scripts/make-bench-model.mjs): a bumpy (2, 3) torus knot, 100,800
 * triangles in two primitives, uvs, a 512 x 512 PNG base colour texture; about 2.04 wide, 2.13
 * high and 1.01 deep, standing on y = 0 with its footprint centred on the origin.
 */
export const MODEL_URL = '/bench/models/bench-knot.glb';

/**
 * The animated case's model (scripts/make-animated-models.mjs): a figure of 20 joints and 5,355
 * vertices in two primitives on one skin, about 1.8 tall, standing on y = 0; "Walk" is a 1 s loop.
 */
export const WALKER_URL = '/models/walker.glb';

/** The model stands on the floor (it does not bob) and turns about y as the teapot does. */
export function modelTurn(t: number): number {
  return teapotTurn(t);
}
