import '../src/index';
import { Box } from '../src/core';
import type { PlanarMirrorElement } from '../src/index';
import { byId, reportStatus } from './docs-page';
import { FACING_WALLS, MANAGED, TOUR_STAGES, type Attributes, type TourStage } from './tour-stages';

// The technique tour: ONE live element (software rasterizers are slow) whose attributes follow the
// picked stage; the switch turns that stage's fix off and on.

const element = byId<PlanarMirrorElement>('tour-element');
const fix = byId<HTMLInputElement>('fix');
const fixLabel = byId('fix-label');
const caption = byId('caption');
const animate = byId<HTMLInputElement>('animate');
reportStatus(element, byId('status'));

/** Tilted through the floor (as the playground's custom object): its lower end is under the mirror. */
const piercingBox = new Box({ position: [1.9, 0, 1.3], rotation: [0, 0, 0.8], width: 0.4, height: 3, depth: 0.4, color: '#4080c0' });
let boxAdded = false;
let current: TourStage = TOUR_STAGES[0];

function apply(attributes: Attributes): void {
  for (const [name, value] of Object.entries(attributes)) {
    if (value === null) element.removeAttribute(name);
    else element.setAttribute(name, value);
  }
}

function setExtras(stage: TourStage): void {
  const wantBox = stage.extra === 'piercing-box';
  if (wantBox !== boxAdded) {
    if (wantBox) element.scene.add(piercingBox);
    else element.scene.remove(piercingBox);
    boxAdded = wantBox;
    element.requestRender();
  }
  const walls = element.querySelectorAll(':scope > mirror-surface');
  if (stage.extra === 'facing-walls' && walls.length === 0) {
    for (const wall of FACING_WALLS) {
      const surface = document.createElement('mirror-surface');
      for (const [name, value] of Object.entries(wall)) if (value !== null) surface.setAttribute(name, value);
      element.append(surface);
    }
  } else if (stage.extra !== 'facing-walls') {
    for (const wall of Array.from(walls)) wall.remove();
  }
}

function showFix(): void {
  apply(fix.checked ? current.on : current.off);
  caption.textContent = fix.checked ? current.onCaption : current.offCaption;
}

function pick(stage: TourStage): void {
  current = stage;
  const attributes: Record<string, string | null> = {};
  for (const name of MANAGED) attributes[name] = null;
  Object.assign(attributes, stage.attributes, fix.checked ? stage.on : stage.off);
  // While animating, the clock runs on: a stage's frozen time only applies to a paused view.
  if (animate.checked) delete attributes.time;
  apply(attributes);
  setExtras(stage);
  fixLabel.textContent = stage.toggle;
  caption.textContent = fix.checked ? stage.onCaption : stage.offCaption;
  for (const article of Array.from(document.querySelectorAll<HTMLElement>('[data-stage]'))) {
    if (article.dataset.stage === stage.id) article.setAttribute('aria-current', 'step');
    else article.removeAttribute('aria-current');
  }
}

for (const button of Array.from(document.querySelectorAll<HTMLButtonElement>('[data-show]'))) {
  const stage = TOUR_STAGES.find((s) => s.id === button.dataset.show);
  if (!stage) throw new Error(`tour: no stage "${button.dataset.show}"`);
  button.addEventListener('click', () => {
    fix.checked = true;
    pick(stage);
    history.replaceState(null, '', `#stage-${stage.id}`);
  });
}
fix.addEventListener('change', showFix);
animate.addEventListener('change', () => element.toggleAttribute('paused', !animate.checked));

const fromHash = TOUR_STAGES.find((s) => location.hash === `#stage-${s.id}`);
pick(fromHash ?? TOUR_STAGES[0]);
