// The minimal three.js bundle the size comparison builds: what the benchmark's three.js page uses.
export {
  DirectionalLight,
  HemisphereLight,
  Mesh,
  MeshPhongMaterial,
  PCFShadowMap,
  PerspectiveCamera,
  PlaneGeometry,
  Scene,
  WebGLRenderer,
} from 'three';
export { Reflector } from 'three/examples/jsm/objects/Reflector.js';
export { TeapotGeometry } from 'three/examples/jsm/geometries/TeapotGeometry.js';
