import '../src/index';
import { loadOBJ } from '../src/core';
import type { PlanarMirrorElement } from '../src/index';
import { byId, reportStatus, showCode } from './docs-page';
import { archPoints } from './examples/arch-points';
import { OrbitingGem } from './examples/orbiting-gem';
import gemSource from './examples/orbiting-gem.ts?raw';
import plainSample from './samples/plain.html?raw';
import reactSample from './samples/react.jsx?raw';
import vueSample from './samples/vue.vue?raw';

// The examples page: each live view is made from the very markup and code shown beside it.
// `data-example-ready` marks a view whose script part (objects) is in place, for the tests.

const SIZE = 'style="width: 320px; height: 200px"';

const ROOM = `<planar-mirror camera-controls recursion="2" camera-orbit="45 20 11"
    ${SIZE}>
  <mirror-surface plane="1 0 0 4" size="8 4" center="-4 2 0" up="0 1 0" alpha="0.25"></mirror-surface>
  <mirror-surface plane="0 0 1 4" size="8 4" center="0 2 -4" up="0 1 0" alpha="0.25"></mirror-surface>
</planar-mirror>`;

const CORRIDOR = `<planar-mirror camera-controls recursion="4" size="6 24"
    camera-orbit="31 5 10.5" camera-target="-3 1 0"
    ${SIZE}>
  <mirror-surface plane="1 0 0 3" size="24 4" center="-3 2 0" up="0 1 0" alpha="0.15"></mirror-surface>
  <mirror-surface plane="-1 0 0 3" size="24 4" center="3 2 0" up="0 1 0" alpha="0.15"></mirror-surface>
</planar-mirror>`;

const SHAPES = `<planar-mirror camera-controls plane="none" recursion="2"
    camera-orbit="45 8 10" camera-target="-1.5 1.5 -1.5" ${SIZE}>
  <mirror-surface plane="1 0 0 4" size="2.4 2.4" center="-4 1.8 0.6" up="0 1 0"
      shape="ellipse" alpha="0.1"></mirror-surface>
  <mirror-surface plane="0 0 1 4" center="0.4 1.8 -4" up="0 1 0" alpha="0.1"
      shape="polygon" points="${archPoints(2.4, 3.4, 12)}"></mirror-surface>
</planar-mirror>`;

const GLOSSY = `<planar-mirror camera-controls roughness="0.5" alpha="0.15"
    camera-orbit="30 15 9" background="environment" ${SIZE}>
  <mirror-surface plane="0 0 1 4" size="8 4" center="0 2 -4" up="0 1 0"
      alpha="0.2" roughness="0.1"></mirror-surface>
</planar-mirror>`;

const CUSTOM = `<planar-mirror camera-controls alpha="0.3" ${SIZE}></planar-mirror>`;

const CUSTOM_USE = `${CUSTOM}

<script type="module">
  import { OrbitingGem } from './orbiting-gem.js';
  document.querySelector('planar-mirror').scene.add(new OrbitingGem());
</script>`;

/** The model's URL, relative to this page (so the built site works from any folder). */
const MODEL_URL = '../models/pyramid.obj';

const OBJ = `<planar-mirror id="obj-view" camera-controls camera-orbit="20 20 10"
    ${SIZE}></planar-mirror>

<script type="module">
  import { loadOBJ } from 'planar-mirror/core';
  const view = document.getElementById('obj-view');
  const pyramid = await loadOBJ('models/pyramid.obj', {
    position: [2.3, 0, -0.6], rotation: [0, 0.6, 0], color: '#c05a50',
  });
  view.scene.add(pyramid);
</script>`;

/** A glTF model on the floor mirror: one attribute. The URL is relative to this page. */
const GLTF = `<planar-mirror src="../models/vase.glb" camera-controls
    environment-image="../environments/softbox.hdr" ${SIZE}></planar-mirror>

<script type="module">
  const view = document.querySelector('planar-mirror');
  view.addEventListener('progress', (event) => console.log(event.detail.totalProgress));
  view.addEventListener('load', () => console.log(view.model.parts.length, 'parts'));
  view.addEventListener('error', (event) => console.warn(event.detail.message));
</script>`;

/** An animated model between the floor and a wall mirror. The URL is relative to this page. */
const ANIMATED = `<planar-mirror src="../models/walker.glb" autoplay camera-controls
    recursion="2" alpha="0.2" camera-orbit="35 12 4.2" camera-target="0 0.8 0" ${SIZE}>
  <mirror-surface plane="0 0 1 1.2" size="4 2.4" center="0 1.2 -1.2" up="0 1 0"
      alpha="0.15"></mirror-surface>
</planar-mirror>

<script type="module">
  const view = document.querySelector('planar-mirror');
  view.addEventListener('load', () => console.log(view.availableAnimations)); // ['Walk', 'Idle']
  // view.animationName = 'Idle'; view.timeScale = 0.5; view.currentTime = 0.25; view.pause();
</script>`;

const status = byId('status');

function mount(hostId: string, markup: string): PlanarMirrorElement {
  const host = byId(hostId);
  host.innerHTML = markup.slice(0, markup.indexOf('</planar-mirror>') + '</planar-mirror>'.length);
  const element = host.querySelector('planar-mirror')!;
  reportStatus(element, status);
  return element;
}

const asPackage = (source: string): string => source.replace(/'\.\.\/\.\.\/src\/index'/g, "'planar-mirror'");

showCode('room-code', ROOM);
mount('room-live', ROOM).dataset.exampleReady = '';

showCode('corridor-code', CORRIDOR);
mount('corridor-live', CORRIDOR).dataset.exampleReady = '';

showCode('glossy-code', GLOSSY);
mount('glossy-live', GLOSSY).dataset.exampleReady = '';

showCode('shapes-code', SHAPES);
mount('shapes-live', SHAPES).dataset.exampleReady = '';

showCode('custom-code', `// orbiting-gem.ts\n${asPackage(gemSource)}`);
showCode('custom-use', CUSTOM_USE);
const custom = mount('custom-live', CUSTOM);
custom.scene.add(new OrbitingGem());
custom.dataset.exampleReady = '';

showCode('obj-code', OBJ);
const objView = mount('obj-live', OBJ);
loadOBJ(MODEL_URL, { position: [2.3, 0, -0.6], rotation: [0, 0.6, 0], color: '#c05a50' })
  .then((pyramid) => {
    objView.scene.add(pyramid);
    objView.dataset.exampleReady = '';
  })
  .catch((error: unknown) => {
    status.textContent = `OBJ model failed: ${error instanceof Error ? error.message : String(error)}`;
    status.dataset.kind = 'error';
  });

showCode('model-code', GLTF);
const modelView = mount('model-live', GLTF);
modelView.addEventListener('load', () => {
  if (modelView.model) modelView.dataset.exampleReady = '';
});

showCode('animated-code', ANIMATED);
const animatedView = mount('animated-live', ANIMATED);
animatedView.addEventListener('load', () => {
  if (animatedView.availableAnimations.length > 0) animatedView.dataset.exampleReady = '';
});

showCode('plain-code', plainSample);
showCode('react-code', reactSample);
showCode('vue-code', vueSample);
