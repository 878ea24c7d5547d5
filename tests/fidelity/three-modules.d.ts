// three.js ships no types of its own (they are @types/three, not a dependency here): the harness's
// page uses its classes untyped.
declare module 'three';
declare module 'three/examples/jsm/loaders/GLTFLoader.js';
declare module 'three/examples/jsm/loaders/HDRLoader.js';
