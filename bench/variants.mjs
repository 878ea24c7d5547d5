// Every benchmark case (bench/scene.ts `Variant`), by id: run.mjs pairs them into rows, profile.mjs
// profiles the planar-mirror ones pass by pass.
const base = { teapots: 1, recursion: 1, multisample: 4, singleBounce: false };
export const V = {
  none: { ...base, id: 'none', label: 'no mirror', mirrors: [] },
  floor: { ...base, id: 'floor', label: 'one floor mirror', mirrors: ['floor'] },
  floorMs0: { ...base, id: 'floorMs0', label: 'one floor mirror (Reflector multisample 0)', mirrors: ['floor'], multisample: 0 },
  floorAA: { ...base, id: 'floorAA', label: 'one floor mirror, antialias: true', mirrors: ['floor'], antialias: true },
  three1: { ...base, id: 'three1', label: 'three mirrors, single bounce', mirrors: ['floor', 'wallX', 'wallZ'], singleBounce: true },
  three1AA: { ...base, id: 'three1AA', label: 'three mirrors, single bounce, antialias: true', mirrors: ['floor', 'wallX', 'wallZ'], singleBounce: true, antialias: true },
  three3: { ...base, id: 'three3', label: 'three mirrors, recursion 3 / three.js default', mirrors: ['floor', 'wallX', 'wallZ'], recursion: 3 },
  three3AA: { ...base, id: 'three3AA', label: 'three mirrors, recursion 3 / three.js default, antialias: true', mirrors: ['floor', 'wallX', 'wallZ'], recursion: 3, antialias: true },
  // three.js at the element's quality: MeshStandardMaterial teapot and floor, RoomEnvironment
  // through PMREM, Neutral tone mapping (bench/three.ts `pbr`), as the element's PBR shading
  // and built-in studio environment; with and without canvas antialiasing.
  pbrFloorAA: { ...base, id: 'pbrFloorAA', label: 'PBR teapot, one floor mirror, antialias: true', mirrors: ['floor'], pbr: true, antialias: true },
  pbrThree1: { ...base, id: 'pbrThree1', label: 'PBR teapot, three mirrors, single bounce', mirrors: ['floor', 'wallX', 'wallZ'], singleBounce: true, pbr: true },
  pbrThree1AA: { ...base, id: 'pbrThree1AA', label: 'PBR teapot, three mirrors, single bounce, antialias: true', mirrors: ['floor', 'wallX', 'wallZ'], singleBounce: true, pbr: true, antialias: true },
  pbrThree3: { ...base, id: 'pbrThree3', label: 'PBR teapot, three mirrors, recursion 3 / three.js default', mirrors: ['floor', 'wallX', 'wallZ'], recursion: 3, pbr: true },
  // The same with the Reflector's targets not multisampled either (multisample 0): equal
  // antialiasing (none) against the element's antialias="off" rows (#33).
  pbrFloorMs0: { ...base, id: 'pbrFloorMs0', label: 'PBR teapot, one floor mirror, Reflector multisample 0', mirrors: ['floor'], pbr: true, multisample: 0 },
  pbrThree1Ms0: { ...base, id: 'pbrThree1Ms0', label: 'PBR teapot, three mirrors, single bounce, Reflector multisample 0', mirrors: ['floor', 'wallX', 'wallZ'], singleBounce: true, pbr: true, multisample: 0 },
  pbrThree3Ms0: { ...base, id: 'pbrThree3Ms0', label: 'PBR teapot, three mirrors, recursion 3, Reflector multisample 0', mirrors: ['floor', 'wallX', 'wallZ'], recursion: 3, pbr: true, multisample: 0 },
  pbrThree3AA: { ...base, id: 'pbrThree3AA', label: 'PBR teapot, three mirrors, recursion 3 / three.js default, antialias: true', mirrors: ['floor', 'wallX', 'wallZ'], recursion: 3, pbr: true, antialias: true },
  // `<planar-mirror>` through its public API (bench/pm-element.ts, pm-element-scene.ts): the teapot
  // preset on its clock, the floor mirror its own, the walls <mirror-surface> children;
  // `elementAntialias` is its antialias attribute.
  elNoneOff: { ...base, id: 'elNoneOff', label: 'no mirror, element antialias="off"', mirrors: [], element: true, elementAntialias: 'off' },
  elFloor: { ...base, id: 'elFloor', label: 'one floor mirror, element antialias="4"', mirrors: ['floor'], element: true, elementAntialias: '4' },
  elFloorOff: { ...base, id: 'elFloorOff', label: 'one floor mirror, element antialias="off"', mirrors: ['floor'], element: true, elementAntialias: 'off' },
  elThree1: { ...base, id: 'elThree1', label: 'three mirrors, single bounce, element antialias="4"', mirrors: ['floor', 'wallX', 'wallZ'], element: true, elementAntialias: '4' },
  elThree1Off: { ...base, id: 'elThree1Off', label: 'three mirrors, single bounce, element antialias="off"', mirrors: ['floor', 'wallX', 'wallZ'], element: true, elementAntialias: 'off' },
  elThree3: { ...base, id: 'elThree3', label: 'three mirrors, recursion 3, element antialias="4"', mirrors: ['floor', 'wallX', 'wallZ'], recursion: 3, element: true, elementAntialias: '4' },
  elThree3Off: { ...base, id: 'elThree3Off', label: 'three mirrors, recursion 3, element antialias="off"', mirrors: ['floor', 'wallX', 'wallZ'], recursion: 3, element: true, elementAntialias: 'off' },
  // Elements of 320 x 240 on one page, one floor mirror, drawn by their animation frames (bench/many-elements.ts).
  many8: { ...base, id: 'many8', label: '8 elements of 320x240 on one page, one floor mirror each, antialias="4"', mirrors: ['floor'], element: true, elementAntialias: '4', many: 8 },
  many1: { ...base, id: 'many1', label: 'the same page with 1 element', mirrors: ['floor'], element: true, elementAntialias: '4', many: 1 },
  // What an element draws while nothing changes (bench/idle-element.ts).
  idlePaused: { ...base, id: 'idlePaused', label: 'paused element, camera and scene unchanged', mirrors: ['floor'], element: true, elementAntialias: '4', idle: 'paused' },
  idleOffscreen: { ...base, id: 'idleOffscreen', label: 'element not paused, scrolled off screen', mirrors: ['floor'], element: true, elementAntialias: '4', idle: 'offscreen' },
  facing4: { ...base, id: 'facing4', label: 'two facing mirrors, recursion 4', mirrors: ['wallX', 'wallFar'], recursion: 4 },
  teapots20: { ...base, id: 'teapots20', label: '20 teapots, one floor mirror', mirrors: ['floor'], teapots: 20 },
  // The physically based teapot (bench/scene.ts PBR_TEAPOT) under an environment; three.js:
  // MeshStandardMaterial with RoomEnvironment through PMREM (bench/three.ts).
  pbrNone: { ...base, id: 'pbrNone', label: 'PBR teapot, no mirror', mirrors: [], pbr: true },
  pbrFloor: { ...base, id: 'pbrFloor', label: 'PBR teapot, one floor mirror', mirrors: ['floor'], pbr: true },
  // The glTF model (bench/models/bench-knot.glb, 100,800 triangles, textured) on the floor mirror,
  // both sides antialiased: planar-mirror's element at its defaults (and its Renderer beside it),
  // three.js GLTFLoader + Reflector (multisample 4) on an antialias: true canvas.
  gltfElement: { ...base, id: 'gltfElement', label: 'glTF model (100,800 triangles), one floor mirror, element antialias="4"', mirrors: ['floor'], model: true, element: true, elementAntialias: '4' },
  // The glTF model through the element without a mirror (plane="none": the model on an opaque floor), for the profile.
  gltfElementNone: { ...base, id: 'gltfElementNone', label: 'glTF model, no mirror (plane="none"), element antialias="4"', mirrors: [], model: true, element: true, elementAntialias: '4' },
  gltfRenderer: { ...base, id: 'gltfRenderer', label: 'glTF model, one floor mirror, antialiased, pm Renderer', mirrors: ['floor'], model: true, antialias: true },
  gltfNone: { ...base, id: 'gltfNone', label: 'glTF model, no mirror, antialiased, pm Renderer', mirrors: [], model: true, antialias: true },
  // Glossy mirrors (#15): the BENCH-SCENE floor through <planar-mirror>, sharp and roughness 0.5
  // (bench/pm-element.ts, antialias="4"); three.js: Reflector + a two-pass Gaussian on its target
  // (bench/three-blur.ts), antialiased; the sharp one against the plain Reflector, antialiased.
  glossSharp: { ...base, id: 'glossSharp', label: 'one floor mirror, element antialias="4", roughness 0', mirrors: ['floor'], element: true, elementAntialias: '4', roughness: 0 },
  glossFloor: { ...base, id: 'glossFloor', label: 'one glossy floor mirror (roughness 0.5), element antialias="4"', mirrors: ['floor'], element: true, elementAntialias: '4', roughness: 0.5 },
  glossThree: { ...base, id: 'glossThree', label: 'one floor Reflector + two-pass Gaussian blur, antialiased', mirrors: ['floor'], blur: true, antialias: true },
  // The walking figure (#24): bench/scene.ts WALKER_URL walking on the floor mirror, both sides
  // antialiased: the element with src + autoplay on its clock; three.js GLTFLoader + AnimationMixer + Reflector.
  walkElement: { ...base, id: 'walkElement', label: 'walking figure (20 joints, 5,355 vertices), one floor mirror, element antialias="4"', mirrors: ['floor'], walker: true, element: true, elementAntialias: '4' },
  walkThree: { ...base, id: 'walkThree', label: 'walking figure, one floor mirror, antialiased', mirrors: ['floor'], walker: true, antialias: true },
  // The generated scenes of issue #26 (bench/built-scenes.ts; nothing moves, the camera orbits):
  // the showroom, 2,000 meshes on a 30 x 30 floor mirror with two 30 x 4 wall mirrors, the camera
  // inside, through `<planar-mirror preset="none">` whose scene the page fills with MeshObjects
  // (bench/pm-element-built.ts), against three.js (bench/three-built.ts: a Reflector per mirror,
  // single bounce, frustum culling on) at equal quality and antialiasing; and the pebbles,
  // 10,000 instances of one 36-triangle mesh on the 8 x 8 floor mirror (the element's
  // InstancedMesh, three.js's InstancedMesh).
  showroomOff: { ...base, id: 'showroomOff', label: 'showroom: 2,000 meshes, floor + 2 wall mirrors, camera inside, element antialias="off"', mirrors: ['floor', 'wallX', 'wallZ'], built: 'showroom', element: true, elementAntialias: 'off' },
  showroomEl: { ...base, id: 'showroomEl', label: 'showroom: 2,000 meshes, floor + 2 wall mirrors, camera inside, element antialias="4"', mirrors: ['floor', 'wallX', 'wallZ'], built: 'showroom', element: true, elementAntialias: '4' },
  // The same page with the meshes added nearest the camera first: what drawing order is worth (the element draws in scene order).
  showroomNearFirst: { ...base, id: 'showroomNearFirst', label: 'showroom, element antialias="off", meshes added nearest the camera first', mirrors: ['floor', 'wallX', 'wallZ'], built: 'showroom', element: true, elementAntialias: 'off', nearFirst: true },
  // The same meshes merged by material into one StaticBatch (planar-mirror/core): a few merged draws a pass, each piece culled.
  showroomBatchOff: { ...base, id: 'showroomBatchOff', label: 'showroom, the 2,000 meshes in one StaticBatch, element antialias="off"', mirrors: ['floor', 'wallX', 'wallZ'], built: 'showroom', element: true, elementAntialias: 'off', batched: true },
  showroomBatchEl: { ...base, id: 'showroomBatchEl', label: 'showroom, the 2,000 meshes in one StaticBatch, element antialias="4"', mirrors: ['floor', 'wallX', 'wallZ'], built: 'showroom', element: true, elementAntialias: '4', batched: true },
  showroomBatch64k: { ...base, id: 'showroomBatch64k', label: 'showroom, one StaticBatch of pieces up to 65,536 triangles, element antialias="off"', mirrors: ['floor', 'wallX', 'wallZ'], built: 'showroom', element: true, elementAntialias: 'off', batched: true, batchTriangles: 65536 },
  showroomBatch4k: { ...base, id: 'showroomBatch4k', label: 'showroom, one StaticBatch of pieces up to 4,096 triangles (the default before 2026-12-24), element antialias="off"', mirrors: ['floor', 'wallX', 'wallZ'], built: 'showroom', element: true, elementAntialias: 'off', batched: true, batchTriangles: 4096 },
  // The same page with every MeshObject's levelOfDetail off: full meshes in every pass (what the simplified levels save).
  showroomAlone: { ...base, id: 'showroomAlone', label: 'showroom, element antialias="off", each mesh drawn alone (instancing off)', mirrors: ['floor', 'wallX', 'wallZ'], built: 'showroom', element: true, elementAntialias: 'off', instancing: false },
  showroomFullDetail: { ...base, id: 'showroomFullDetail', label: 'showroom, element antialias="off", every mesh drawn whole (levelOfDetail: false)', mirrors: ['floor', 'wallX', 'wallZ'], built: 'showroom', element: true, elementAntialias: 'off', fullDetail: true },
  // The same page for the heap row: 1,000 frames on a 96 x 54 canvas (its own id: another mode).
  showroomHeap: { ...base, id: 'showroomHeap', label: 'showroom, element antialias="off"', mirrors: ['floor', 'wallX', 'wallZ'], built: 'showroom', element: true, elementAntialias: 'off' },
  // The vertex / pixel split: the same showroom on a 96 x 54 canvas (both sides).
  showroomOffSmall: { ...base, id: 'showroomOffSmall', label: 'showroom, element antialias="off", 96 x 54 canvas', mirrors: ['floor', 'wallX', 'wallZ'], built: 'showroom', element: true, elementAntialias: 'off', scale: 0.1 },
  showroomThreeMs0Small: { ...base, id: 'showroomThreeMs0Small', label: 'showroom, three.js, no antialiasing, 96 x 54 canvas', mirrors: ['floor', 'wallX', 'wallZ'], built: 'showroom', pbr: true, singleBounce: true, multisample: 0, scale: 0.1 },
  showroomThreeMs0: { ...base, id: 'showroomThreeMs0', label: 'showroom, three.js, no antialiasing (Reflector multisample 0)', mirrors: ['floor', 'wallX', 'wallZ'], built: 'showroom', pbr: true, singleBounce: true, multisample: 0 },
  showroomThreeAA: { ...base, id: 'showroomThreeAA', label: 'showroom, three.js antialias: true (Reflector multisample 4)', mirrors: ['floor', 'wallX', 'wallZ'], built: 'showroom', pbr: true, singleBounce: true, antialias: true },
  pebblesOff: { ...base, id: 'pebblesOff', label: 'pebbles: 10,000 instances of a 36-triangle mesh (InstancedMesh), one floor mirror, element antialias="off"', mirrors: ['floor'], built: 'pebbles', element: true, elementAntialias: 'off' },
  pebblesEl: { ...base, id: 'pebblesEl', label: 'pebbles: 10,000 instances of a 36-triangle mesh (InstancedMesh), one floor mirror, element antialias="4"', mirrors: ['floor'], built: 'pebbles', element: true, elementAntialias: '4' },
  pebblesThreeMs0: { ...base, id: 'pebblesThreeMs0', label: 'pebbles, three.js InstancedMesh, no antialiasing (Reflector multisample 0)', mirrors: ['floor'], built: 'pebbles', pbr: true, multisample: 0 },
  pebblesThreeAA: { ...base, id: 'pebblesThreeAA', label: 'pebbles, three.js InstancedMesh, antialias: true (Reflector multisample 4)', mirrors: ['floor'], built: 'pebbles', pbr: true, antialias: true },
  // The glTF model standing still while the camera orbits: the shadow map's static case.
  gltfStill: { ...base, id: 'gltfStill', label: 'glTF model standing still (camera orbits), one floor mirror, element antialias="off"', mirrors: ['floor'], model: true, still: true, element: true, elementAntialias: 'off' },
  // The material extensions (#27): a clear-coated teapot and a glass sphere on the floor mirror,
  // antialiased (pm Renderer: the context's multisampling; three.js: MeshPhysicalMaterial, whose
  // transmission renders the opaque scene again into its own target); and with the sphere opaque.
  physFloor: { ...base, id: 'physFloor', label: 'clear-coated teapot + glass sphere, one floor mirror, antialias: true', mirrors: ['floor'], physical: true, antialias: true },
  physOpaque: { ...base, id: 'physOpaque', label: 'clear-coated teapot + opaque sphere, one floor mirror, antialias: true', mirrors: ['floor'], physical: true, plainGlass: true, antialias: true },
  gltfThree: { ...base, id: 'gltfThree', label: 'glTF model (100,800 triangles), one floor mirror, antialiased', mirrors: ['floor'], model: true, antialias: true },
};
