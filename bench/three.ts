// three.js side of the benchmark: WebGLRenderer, Reflector and TeapotGeometry (GLTFLoader for
// the glTF case), r187.
import { AnimationMixer, Mesh, MeshPhongMaterial, MeshPhysicalMaterial, MeshStandardMaterial, PlaneGeometry, SphereGeometry, type Object3D } from 'three';
import { TeapotGeometry } from 'three/examples/jsm/geometries/TeapotGeometry.js';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { Reflector } from 'three/examples/jsm/objects/Reflector.js';
import type { Runner } from './pm.js';

/** The anisotropic samples planar-mirror's textures take by default (src/scene/texture.ts). */
const ELEMENT_ANISOTROPY = 8;
import { blurReflector } from './three-blur.js';
import { singleBounce, threeRunner, threeStage } from './three-stage.js';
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
  WALKER_URL,
  cameraAzimuth,
  modelTurn,
  teapotTurn,
  teapotY,
  type Variant,
} from './scene.js';

export async function create(canvas: HTMLCanvasElement, variant: Variant): Promise<Runner> {
  const physical = variant.pbr === true || variant.model === true || variant.walker === true || variant.physical === true;
  const stage = threeStage(canvas, variant.antialias === true, physical);
  const { renderer, scene, camera } = stage;

  const teapots: Mesh[] = [];
  // The glTF case: the model in place of the teapot, its MeshStandardMaterials from the loader
  // (it stands on y = 0, centred, as made).
  let model: Object3D | null = null;
  // The animated case: the walker, its "Walk" clip on an AnimationMixer set to each frame's time.
  let mixer: AnimationMixer | null = null;
  if (variant.model || variant.walker) {
    const gltf = await new GLTFLoader().loadAsync(variant.walker ? WALKER_URL : MODEL_URL);
    model = gltf.scene;
    // planar-mirror filters textures with 8 anisotropic samples by default (Texture's
    // `anisotropy`); three.js's default is 1: equal quality takes its textures to the same.
    const anisotropy = Math.min(ELEMENT_ANISOTROPY, renderer.capabilities.getMaxAnisotropy());
    model.traverse((object: Object3D) => {
      object.castShadow = true;
      object.receiveShadow = true; // planar-mirror's lit shader always self-shadows
      const material = (object as Mesh).material as MeshStandardMaterial | undefined;
      if (material === undefined) return;
      for (const map of [material.map, material.normalMap, material.roughnessMap, material.metalnessMap, material.aoMap, material.emissiveMap]) if (map) map.anisotropy = anisotropy;
    });
    scene.add(model);
    if (variant.walker) {
      mixer = new AnimationMixer(model);
      mixer.clipAction(gltf.animations.find((clip) => clip.name === 'Walk')!).play();
    }
  } else {
    const geometry = new TeapotGeometry(1, 8);
    const material = variant.physical
      ? new MeshPhysicalMaterial(COATED_TEAPOT)
      : variant.pbr
      ? new MeshStandardMaterial(PBR_TEAPOT)
      : new MeshPhongMaterial({ color: 0xc8a060, specular: 0x444444, shininess: 60 });
    if (variant.teapots === 1) {
      teapots.push(new Mesh(geometry, material));
    } else {
      for (const p of GRID_POSITIONS) {
        const mesh = new Mesh(geometry, material);
        mesh.position.set(p[0], p[1], p[2]);
        mesh.scale.setScalar(GRID_SCALE);
        teapots.push(mesh);
      }
    }
  }
  for (const teapot of teapots) {
    teapot.castShadow = true;
    teapot.receiveShadow = true; // planar-mirror's lit shader always self-shadows
    scene.add(teapot);
  }
  if (variant.physical) {
    const { radius, position, color, roughness, transmission, thickness, ior } = GLASS_SPHERE;
    const glass = new Mesh(new SphereGeometry(radius, 32, 21), new MeshPhysicalMaterial({ color, roughness, transmission: variant.plainGlass ? 0 : transmission, thickness, ior }));
    glass.position.set(...position);
    glass.castShadow = true;
    glass.receiveShadow = true;
    scene.add(glass);
  }

  const reflectors: Reflector[] = [];
  const reflectorOptions = { clipBias: 0.003, textureWidth: 960, textureHeight: 540, multisample: variant.multisample };
  const hasFloorMirror = variant.mirrors.includes('floor');
  const floorLook = { color: 0x9a9a9a, transparent: hasFloorMirror, opacity: hasFloorMirror ? 0.4 : 1 };
  const floor = new Mesh(
    new PlaneGeometry(8, 8),
    physical
      ? new MeshStandardMaterial({ ...floorLook, metalness: 0, roughness: 1 })
      : new MeshPhongMaterial({ ...floorLook, specular: 0x000000 }),
  );
  floor.rotation.x = -Math.PI / 2;
  floor.receiveShadow = true;
  scene.add(floor);
  for (const id of variant.mirrors) {
    if (id === 'floor') {
      const r = new Reflector(new PlaneGeometry(8, 8), reflectorOptions);
      r.rotation.x = -Math.PI / 2;
      floor.position.y = 0.001;
      reflectors.push(r);
      if (variant.blur) blurReflector(renderer, r);
    } else if (id === 'wallX') {
      const r = new Reflector(new PlaneGeometry(8, 4), reflectorOptions);
      r.position.set(-4, 2, 0);
      r.rotation.y = Math.PI / 2;
      reflectors.push(r);
    } else if (id === 'wallZ') {
      const r = new Reflector(new PlaneGeometry(8, 4), reflectorOptions);
      r.position.set(0, 2, -4);
      reflectors.push(r);
    }
  }
  for (const r of reflectors) scene.add(r);
  if (variant.singleBounce) singleBounce(reflectors);
  return threeRunner(
    stage,
    (t) => {
      const a = cameraAzimuth(t);
      camera.position.set(CAMERA_RADIUS * Math.sin(a), CAMERA_HEIGHT, CAMERA_RADIUS * Math.cos(a));
      camera.lookAt(CAMERA_TARGET[0], CAMERA_TARGET[1], CAMERA_TARGET[2]);
      if (mixer) {
        mixer.setTime(t);
      } else if (model) {
        model.rotation.y = modelTurn(t);
      } else if (variant.teapots === 1) {
        teapots[0].position.y = teapotY(t);
        teapots[0].rotation.y = teapotTurn(t);
      } else {
        for (let k = 0; k < teapots.length; k++) teapots[k].rotation.y = teapotTurn(t) + k;
      }
    },
    { animationCost: mixer && model ? () => animationCost(mixer!, model!) : undefined },
  );
}

/**
 * three.js's animation CPU cost a frame (ms), as planar-mirror's is measured: the mixer set to
 * the frame's time, the world matrices and the skeletons' bone matrices (what a render does
 * before drawing), over 2,000 frames after 200 to warm up.
 */
function animationCost(mixer: AnimationMixer, model: Object3D): number {
  const skeletons: { update(): void }[] = [];
  model.traverse((object) => {
    const skeleton = (object as { skeleton?: { update(): void } }).skeleton;
    if (skeleton && !skeletons.includes(skeleton)) skeletons.push(skeleton);
  });
  const frame = (i: number) => {
    mixer.setTime((i / 60) % 1);
    model.updateMatrixWorld(true);
    for (const skeleton of skeletons) skeleton.update();
  };
  for (let i = 0; i < 200; i++) frame(i);
  const t0 = performance.now();
  for (let i = 0; i < 2000; i++) frame(i);
  return (performance.now() - t0) / 2000;
}
