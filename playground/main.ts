import '../src/index';
import type { PlanarMirrorElement, PlanarMirrorProgressDetail } from '../src/index';
import { AnimationControls } from './animation-controls';
import { productionControls } from './production-controls';
import { applyAttribute } from './apply-attribute';
import { AttributeControls } from './attribute-controls';
import { Demos } from './demos';
import { FileDrop } from './file-drop';
import { MaterialControls } from './material-controls';
import { PolygonEditor } from './polygon-editor';
import { copyText, elementSnippet } from './snippet';
import { StageSelector } from './stage-selector';
import { startStatsPanel } from './stats-panel';
import { StatusLine } from './status-line';

// The playground page: wires the element to its controls, stages, snippet and demos.

function byId<T extends HTMLElement>(id: string): T {
  const found = document.getElementById(id);
  if (!found) throw new Error(`playground: #${id} is missing from index.html`);
  return found as T;
}

const element = document.querySelector('planar-mirror') as PlanarMirrorElement;
const status = new StatusLine(byId('status'));
status.listen(element);

const initialAttributes: Record<string, string> = {};
for (const attribute of Array.from(element.attributes)) initialAttributes[attribute.name] = attribute.value;

const snippetCode = byId<HTMLElement>('snippet-code');
let demos: Demos | null = null;
let material: MaterialControls | null = null;
const refreshSnippet = (): void => {
  snippetCode.textContent = elementSnippet(element, [...(demos?.notes ?? []), ...(material?.notes ?? [])]);
};

/** Applies one attribute; a rejected value is shown by the status line (the element's error event). */
function set(attribute: string, value: string | null): string | null {
  const error = applyAttribute(element, attribute, value);
  if (error === null && status.isErrorAbout(attribute)) {
    status.info(`${attribute} accepted: ${value === null ? '(default)' : JSON.stringify(value)}`);
  }
  return error;
}

function setMany(attributes: Readonly<Record<string, string | null>>): void {
  for (const [name, value] of Object.entries(attributes)) set(name, value);
  controls.sync();
}

const stages = new StageSelector(byId('stage'), byId('stage-explanation'), (stage) => {
  setMany(stage.attributes);
  status.info(`Stage ${stage.title}`);
});

const controls = new AttributeControls(byId('controls'), element, (attribute, value) => {
  stages.noteChange(attribute);
  return set(attribute, value);
});

demos = new Demos(
  element,
  {
    setAttributes: (attributes) => {
      stages.clear();
      setMany(attributes);
    },
    changed: refreshSnippet,
  },
  status,
  initialAttributes,
);
byId('demo-room').addEventListener('click', () => demos?.roomOfMirrors());
byId('demo-corridor').addEventListener('click', () => demos?.infiniteCorridor());
byId('demo-shapes').addEventListener('click', () => demos?.shapedMirrors());
byId('demo-objects').addEventListener('click', () => demos?.customObjects());
byId('demo-obj').addEventListener('click', () => void demos?.objModel());
byId('demo-batch').addEventListener('click', () => demos?.batchedBoxes());
byId('demo-field').addEventListener('click', () => demos?.sphereField());
const detailSwitch = byId<HTMLInputElement>('demo-detail');
detailSwitch.addEventListener('change', () => demos?.setLevelOfDetail(detailSwitch.checked));
// A model loaded later (another src) gets the switch's state too.
element.addEventListener('load', () => demos?.setLevelOfDetail(detailSwitch.checked));
byId('demo-reset').addEventListener('click', () => {
  demos?.reset();
  material?.reset();
});

material = new MaterialControls(
  element,
  {
    color: byId('material-color'), metalness: byId('material-metalness'), roughness: byId('material-roughness'),
    object: byId('material-object'), extensions: byId('material-extensions'),
  },
  refreshSnippet,
);

// Dragging the camera changes the orbit inside the element: write it back to the attribute so
// that the sliders and the snippet follow.
element.addEventListener('camera-change', () => {
  const [azimuth, elevation, distance] = element.cameraOrbit;
  set('camera-orbit', `${round(azimuth, 1)} ${round(elevation, 1)} ${round(distance, 2)}`);
  controls.sync('camera-orbit');
});

element.addEventListener('load', () => status.info('Loaded: the first frame is on screen.'), { once: true });

new MutationObserver(refreshSnippet).observe(element, { attributes: true, childList: true, subtree: true });
refreshSnippet();

const copyButton = byId<HTMLButtonElement>('snippet-copy');
copyButton.addEventListener('click', async () => {
  try {
    await copyText(snippetCode.textContent ?? '');
    copyButton.textContent = 'Copied';
    status.info('Snippet copied to the clipboard.');
  } catch (error) {
    status.error(`Copy failed: ${error instanceof Error ? error.message : String(error)}`);
  }
  window.setTimeout(() => (copyButton.textContent = 'Copy'), 1500);
});

startStatsPanel(element, byId('stats'));

new FileDrop(element.parentElement as HTMLElement, status, (kind, url, file) => {
  if (kind === 'environment') {
    set('environment-image', url);
    controls.sync('environment-image');
    status.info(`Environment: ${file.name} (yours, read in this page only).`);
  } else {
    set('src', url);
    controls.sync('src');
    status.info(`Loading your model ${file.name} (read in this page only)…`);
  }
});

// A model's progress, and its first frame.
element.addEventListener('progress', (event) => {
  const { totalProgress, phase } = (event as unknown as CustomEvent<PlanarMirrorProgressDetail>).detail;
  const doing = { fetch: 'fetching', parse: 'decoding', textures: 'sending its textures to the GPU', shaders: 'compiling its shaders' }[phase];
  if (totalProgress < 1) status.info(`Loading the model (${doing}): ${Math.round(totalProgress * 100)}%`);
  else status.info(phase === 'parse' ? 'Loaded; drawing its first frame…' : `Loaded; its first frame is ${doing}…`);
});
element.addEventListener('load', () => {
  if (element.model) status.info(`Model shown: ${element.model.parts.length} part(s), standing on the mirror.`);
});

const animation = new AnimationControls(
  element,
  { name: byId('animation-name'), play: byId('animation-play'), time: byId('animation-time'), clock: byId('animation-clock') },
  (attributes) => {
    stages.clear();
    setMany(attributes);
  },
);
byId('animation-walker').addEventListener('click', () => animation.load('models/walker.glb'));
byId('animation-morph').addEventListener('click', () => animation.load('models/morph-shape.glb'));

productionControls(
  element,
  { ktx2: byId('production-ktx2'), lights: byId('production-lights'), variants: byId('production-variants'), variant: byId('production-variant') },
  (attributes) => {
    stages.clear();
    setMany(attributes);
  },
  (text) => status.info(text),
);

new PolygonEditor(
  element,
  (attribute, value) => {
    const error = set(attribute, value);
    controls.sync(attribute);
    return error;
  },
  { add: byId('polygon-add'), remove: byId('polygon-remove'), arch: byId('polygon-arch') },
  refreshSnippet,
);

function round(value: number, digits: number): number {
  const scale = 10 ** digits;
  return Math.round(value * scale) / scale;
}
