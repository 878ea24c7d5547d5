// three.js side of the generated scenes (bench/built-scenes.ts, issue #26), at the element's
// quality (MeshStandardMaterial, RoomEnvironment through PMREM, Neutral tone mapping: three-stage.ts):
// the showroom as 2,000 Meshes (one BufferGeometry per shape, one material per colour) with a
// Reflector per mirror, single bounce, frustum culling on (three's default); the pebbles as one
// InstancedMesh. Both sides draw the same triangles: the geometries are the same arrays.
import { BufferAttribute, BufferGeometry, InstancedMesh, Mesh, MeshStandardMaterial, PlaneGeometry, type Object3D } from 'three';
import { Reflector } from 'three/examples/jsm/objects/Reflector.js';
import { PEBBLE_COUNT, PEBBLE_MATERIAL, SHOWROOM_CAMERA, SHOWROOM_HALF, SHOWROOM_WALL_HEIGHT, pebbles, showroom } from './built-scenes.js';
import type { Triangles } from './low-poly.js';
import type { Runner } from './pm.js';
import { CAMERA_HEIGHT, CAMERA_RADIUS, CAMERA_TARGET, cameraAzimuth, type Variant } from './scene.js';
import { singleBounce, threeRunner, threeStage } from './three-stage.js';

function bufferGeometry(mesh: Triangles): BufferGeometry {
  const geometry = new BufferGeometry();
  geometry.setAttribute('position', new BufferAttribute(mesh.positions, 3));
  geometry.setAttribute('normal', new BufferAttribute(mesh.normals, 3));
  geometry.setIndex(new BufferAttribute(mesh.indices, 1));
  return geometry;
}

/** A Reflector of `width` x `height` (BENCH-SCENE's options, the variant's multisampling). */
function reflector(variant: Variant, width: number, height: number): Reflector {
  return new Reflector(new PlaneGeometry(width, height), { clipBias: 0.003, textureWidth: Math.round(960 * (variant.scale ?? 1)), textureHeight: Math.round(540 * (variant.scale ?? 1)), multisample: variant.multisample });
}

export function create(canvas: HTMLCanvasElement, variant: Variant): Runner {
  const stage = threeStage(canvas, variant.antialias === true, true);
  const { scene, camera, sun } = stage;
  const room = variant.built === 'showroom';
  const half = room ? SHOWROOM_HALF : 4;
  const casters: Object3D[] = [];
  if (room) {
    const built = showroom();
    const geometries = built.shapes.map(bufferGeometry);
    const materials = built.materials.map((m) => new MeshStandardMaterial(m));
    for (const item of built.items) {
      const mesh = new Mesh(geometries[item.shape], materials[item.material]);
      mesh.position.set(item.position[0], item.position[1], item.position[2]);
      mesh.rotation.y = item.turn;
      mesh.scale.setScalar(item.scale);
      casters.push(mesh);
    }
    // The shadow frustum around the whole room (its bounding sphere, radius under 21.5), as a
    // page would set it for a static scene: BENCH-SCENE's sun direction, 30 away.
    const s = 30 / Math.hypot(3, 8, 4);
    sun.position.set(3 * s, 8 * s, 4 * s);
    const sc = sun.shadow.camera;
    sc.left = sc.bottom = -21.5;
    sc.right = sc.top = 21.5;
    sc.near = 1;
    sc.far = 60;
    sc.updateProjectionMatrix();
  } else {
    const built = pebbles();
    const instances = new InstancedMesh(bufferGeometry(built.mesh), new MeshStandardMaterial(PEBBLE_MATERIAL), PEBBLE_COUNT);
    instances.instanceMatrix.array.set(built.matrices);
    instances.instanceMatrix.needsUpdate = true;
    instances.computeBoundingSphere();
    casters.push(instances);
  }
  for (const object of casters) {
    object.castShadow = true;
    object.receiveShadow = true; // planar-mirror's lit shader always self-shadows
    scene.add(object);
  }
  // The floor mirror and, over it, the floor at opacity 0.4 (BENCH-SCENE's), 0.001 above it.
  const floor = new Mesh(new PlaneGeometry(2 * half, 2 * half), new MeshStandardMaterial({ color: 0x9a9a9a, transparent: true, opacity: 0.4, metalness: 0, roughness: 1 }));
  floor.rotation.x = -Math.PI / 2;
  floor.position.y = 0.001;
  floor.receiveShadow = true;
  scene.add(floor);
  const reflectors = [reflector(variant, 2 * half, 2 * half)];
  reflectors[0].rotation.x = -Math.PI / 2;
  if (room) {
    const wallX = reflector(variant, 2 * half, SHOWROOM_WALL_HEIGHT);
    wallX.position.set(-half, SHOWROOM_WALL_HEIGHT / 2, 0);
    wallX.rotation.y = Math.PI / 2;
    const wallZ = reflector(variant, 2 * half, SHOWROOM_WALL_HEIGHT);
    wallZ.position.set(0, SHOWROOM_WALL_HEIGHT / 2, -half);
    reflectors.push(wallX, wallZ);
    // The element's recursion 1: each mirror's pass without the others (1 + 3 passes).
    singleBounce(reflectors);
  }
  for (const r of reflectors) scene.add(r);

  const DEG = Math.PI / 180;
  return threeRunner(stage, (t) => {
    const a = cameraAzimuth(t);
    if (room) {
      const { target, distance, elevation } = SHOWROOM_CAMERA;
      const e = elevation * DEG;
      camera.position.set(target[0] + distance * Math.cos(e) * Math.sin(a), target[1] + distance * Math.sin(e), target[2] + distance * Math.cos(e) * Math.cos(a));
      camera.lookAt(target[0], target[1], target[2]);
    } else {
      camera.position.set(CAMERA_RADIUS * Math.sin(a), CAMERA_HEIGHT, CAMERA_RADIUS * Math.cos(a));
      camera.lookAt(CAMERA_TARGET[0], CAMERA_TARGET[1], CAMERA_TARGET[2]);
    }
  });
}
