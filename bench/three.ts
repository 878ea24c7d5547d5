// three.js side of the benchmark: WebGLRenderer, Reflector and TeapotGeometry (GLTFLoader for
// the glTF case), r187.
import {
  AnimationMixer,
  DirectionalLight,
  HemisphereLight,
  Mesh,
  MeshPhongMaterial,
  MeshPhysicalMaterial,
  MeshStandardMaterial,
  NeutralToneMapping,
  PCFShadowMap,
  PMREMGenerator,
  PerspectiveCamera,
  PlaneGeometry,
  Scene,
  SphereGeometry,
  WebGLRenderer,
  type Object3D,
} from 'three';
import { RoomEnvironment } from 'three/examples/jsm/environments/RoomEnvironment.js';
import { TeapotGeometry } from 'three/examples/jsm/geometries/TeapotGeometry.js';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { Reflector } from 'three/examples/jsm/objects/Reflector.js';
import type { Runner } from './pm.js';
import { blurReflector } from './three-blur.js';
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
  const renderer = new WebGLRenderer({ canvas, antialias: variant.antialias === true, stencil: true });
  renderer.setPixelRatio(1);
  renderer.setSize(canvas.width, canvas.height, false);
  renderer.setClearColor(0x202020);
  renderer.shadowMap.enabled = true;
  renderer.shadowMap.type = PCFShadowMap;
  // Count every draw of the frame (shadow map and reflector passes too): reset per frame by hand.
  renderer.info.autoReset = false;
  const gl = renderer.getContext();

  const scene = new Scene();
  const camera = new PerspectiveCamera(45, canvas.width / canvas.height, 0.1, 100);
  const physical = variant.pbr === true || variant.model === true || variant.walker === true || variant.physical === true;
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

  const teapots: Mesh[] = [];
  // The glTF case: the model in place of the teapot, its MeshStandardMaterials from the loader
  // (it stands on y = 0, centred, as made).
  let model: Object3D | null = null;
  // The animated case: the walker, its "Walk" clip on an AnimationMixer set to each frame's time.
  let mixer: AnimationMixer | null = null;
  if (variant.model || variant.walker) {
    const gltf = await new GLTFLoader().loadAsync(variant.walker ? WALKER_URL : MODEL_URL);
    model = gltf.scene;
    model.traverse((object: Object3D) => {
      object.castShadow = true;
      object.receiveShadow = true; // planar-mirror's lit shader always self-shadows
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
  if (variant.singleBounce) {
    // Each reflector's own pass renders the scene with the other reflectors hidden: 1 + N passes.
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
  const pixel = new Uint8Array(4);
  let calls = 0;
  let triangles = 0;
  return {
    frame(t: number): void {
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
      renderer.info.reset();
      renderer.render(scene, camera);
      calls = renderer.info.render.calls;
      triangles = renderer.info.render.triangles;
    },
    read(): void {
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
    },
    drawCalls: () => calls,
    triangles: () => triangles,
    animationCost: mixer && model ? () => animationCost(mixer!, model!) : undefined,
  };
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
