// The fidelity harness's page (tests/fidelity/fidelity.spec.ts): one scene drawn by
// <planar-mirror> and by the reference, three.js's MeshStandardMaterial lit by the same .hdr
// through its PMREM (as model-viewer lights a model), with the same camera, tone mapping (Khronos
// PBR Neutral), exposure and output (sRGB), each read back as the page would show it.
import '../../src/define';
import {
  DirectionalLight, EquirectangularReflectionMapping, Group, NeutralToneMapping, PerspectiveCamera,
  PMREMGenerator, Scene, SRGBColorSpace, WebGLRenderer,
} from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { HDRLoader } from 'three/examples/jsm/loaders/HDRLoader.js';

/** One scene of the harness. */
export interface FidelityCase {
  readonly name: string;
  readonly model: string;
  readonly environment: string;
  /** azimuth (degrees from +Z about +Y), elevation (degrees), distance: the element's camera-orbit. */
  readonly orbit: readonly [number, number, number];
  readonly target: readonly [number, number, number];
  /** A sun as well (irradiance, and the direction towards it); none: the image's light alone, as model-viewer's default. */
  readonly sun?: { readonly intensity: number; readonly direction: readonly [number, number, number] };
  /** environment-rotation (degrees): three.js's scene.environmentRotation.y. */
  readonly rotation?: number;
  /**
   * How three.js frames a normal map on a mesh without tangents: 'vertex' (default), per-vertex
   * tangents from its `computeTangents()` (Lengyel's method, as the element makes them); 'pixel',
   * its own default, a frame per pixel from screen-space derivatives.
   */
  readonly referenceTangents?: 'vertex' | 'pixel';
  /** False for a case shown for information, not held to the bar. */
  readonly held?: boolean;
}

export interface Frames {
  readonly width: number;
  readonly height: number;
  readonly element: number[];
  readonly reference: number[];
  readonly elementMs: number;
  readonly referenceMs: number;
  readonly referencePmremMs: number;
  readonly referenceFrameMs: number;
}

const DEG = Math.PI / 180;
/** How long three.js's PMREM and its frame took (for the docs: what the reference costs here). */
const timings = { pmrem: 0, render: 0 };

/** A canvas's pixels as a 2D canvas reads its PNG (unpremultiplied RGBA): the same path for both renderers. */
async function pixelsOf(dataURL: string): Promise<ImageData> {
  const image = new Image();
  image.src = dataURL;
  await image.decode();
  const canvas = document.createElement('canvas');
  canvas.width = image.width;
  canvas.height = image.height;
  const context = canvas.getContext('2d')!;
  context.drawImage(image, 0, 0);
  return context.getImageData(0, 0, image.width, image.height);
}

/** The element's frame: `src`, the image, no floor, no mirror, no shadows; after load and environment-change. */
async function drawElement(spec: FidelityCase, width: number, height: number): Promise<{ pixels: ImageData; position: number[]; scale: number[] }> {
  document.body.replaceChildren();
  const element = document.createElement('planar-mirror');
  element.style.width = `${width}px`;
  element.style.height = `${height}px`;
  const attributes: Record<string, string> = {
    'src': spec.model, 'environment-image': spec.environment, 'plane': 'none', 'floor': 'none', 'disable-shadows': '',
    'paused': '', 'camera-orbit': spec.orbit.join(' '), 'camera-target': spec.target.join(' '), 'interpolation-decay': '0',
    'sun-intensity': String(spec.sun?.intensity ?? 0), 'sun-direction': (spec.sun?.direction ?? [0, 1, 0]).join(' '),
    'environment-rotation': String(spec.rotation ?? 0),
  };
  for (const [name, value] of Object.entries(attributes)) element.setAttribute(name, value);
  const ready = Promise.all(['load', 'environment-change'].map((type) => new Promise<void>((resolve, reject) => {
    element.addEventListener(type, () => resolve(), { once: true });
    element.addEventListener('error', (event) => reject(new Error(event.detail.message)), { once: true });
    setTimeout(() => reject(new Error(`no ${type} within 60 s`)), 60_000);
  })));
  document.body.append(element);
  await ready;
  const model = element.model!;
  return { pixels: await pixelsOf(element.toDataURL()), position: [...model.position], scale: [...model.scale] };
}

/** three.js's frame of the same scene: the model placed where the element stood it. */
async function drawReference(spec: FidelityCase, width: number, height: number, position: number[], scale: number[]): Promise<ImageData> {
  const canvas = document.createElement('canvas');
  canvas.width = width;
  canvas.height = height;
  document.body.append(canvas);
  const renderer = new WebGLRenderer({ canvas, antialias: false, alpha: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(1);
  renderer.setSize(width, height, false);
  renderer.toneMapping = NeutralToneMapping;
  renderer.toneMappingExposure = 1;
  renderer.outputColorSpace = SRGBColorSpace;
  renderer.setClearColor(0x000000, 0);
  const scene = new Scene();
  const hdr = await new HDRLoader().loadAsync(spec.environment);
  hdr.mapping = EquirectangularReflectionMapping;
  const pmrem = new PMREMGenerator(renderer);
  const gl = renderer.getContext();
  const pixel = new Uint8Array(4);
  let t = performance.now();
  scene.environment = pmrem.fromEquirectangular(hdr).texture;
  gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
  timings.pmrem = performance.now() - t;
  scene.environmentRotation.y = (spec.rotation ?? 0) * DEG;
  if (spec.sun) {
    const light = new DirectionalLight(0xffffff, spec.sun.intensity);
    light.position.set(...spec.sun.direction);
    scene.add(light);
  }
  const gltf = await new GLTFLoader().loadAsync(spec.model);
  // The element filters its textures 8x anisotropically (src/gl/gpu-texture.ts), three.js once
  // unless told: the same here, so that the harness compares shading, not a filtering choice.
  const anisotropy = Math.min(8, renderer.capabilities.getMaxAnisotropy());
  gltf.scene.traverse((object: { material?: Record<string, unknown>; geometry?: { attributes: Record<string, unknown>; computeTangents(): void } }) => {
    const tangentless = object.material?.normalMap && object.geometry && !object.geometry.attributes.tangent;
    if (tangentless && (spec.referenceTangents ?? 'vertex') === 'vertex') object.geometry!.computeTangents();
    for (const value of Object.values(object.material ?? {})) {
      if (value && typeof value === 'object' && 'isTexture' in value) (value as unknown as { anisotropy: number }).anisotropy = anisotropy;
    }
  });
  const root = new Group();
  root.position.set(position[0], position[1], position[2]);
  root.scale.set(scale[0], scale[1], scale[2]);
  root.add(gltf.scene);
  scene.add(root);
  const [azimuth, elevation, distance] = spec.orbit;
  const [tx, ty, tz] = spec.target;
  const camera = new PerspectiveCamera(45, width / height, 0.01, 1000);
  camera.position.set(
    tx + distance * Math.cos(elevation * DEG) * Math.sin(azimuth * DEG),
    ty + distance * Math.sin(elevation * DEG),
    tz + distance * Math.cos(elevation * DEG) * Math.cos(azimuth * DEG),
  );
  camera.lookAt(tx, ty, tz);
  t = performance.now();
  renderer.render(scene, camera);
  gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
  timings.render = performance.now() - t;
  const pixels = await pixelsOf(canvas.toDataURL());
  pmrem.dispose();
  renderer.dispose();
  renderer.forceContextLoss();
  return pixels;
}

async function draw(spec: FidelityCase, width: number, height: number): Promise<Frames> {
  const t0 = performance.now();
  const element = await drawElement(spec, width, height);
  const t1 = performance.now();
  const reference = await drawReference(spec, width, height, element.position, element.scale);
  const t2 = performance.now();
  return {
    width, height, element: Array.from(element.pixels.data), reference: Array.from(reference.data),
    elementMs: t1 - t0, referenceMs: t2 - t1, referencePmremMs: timings.pmrem, referenceFrameMs: timings.render,
  };
}

declare global {
  interface Window {
    fidelity: { draw: typeof draw };
  }
}
window.fidelity = { draw };
