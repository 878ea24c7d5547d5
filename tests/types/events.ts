// addEventListener on the elements is typed without casts: error's detail is our
// PlanarMirrorErrorDetail (not the DOM's ErrorEvent), progress and camera-change have theirs.
import type { PlanarMirrorErrorDetail, PlanarMirrorLoadPhase } from 'planar-mirror';

const element = document.createElement('planar-mirror');
element.addEventListener('error', (event) => {
  const detail: PlanarMirrorErrorDetail = event.detail;
  const type: 'attribute' | 'webgl-unavailable' | 'context-lost' | 'render' | 'scene' | 'environment' | 'model' = detail.type;
  console.log(type, detail.message, detail.attribute, detail.url);
});
element.addEventListener('progress', (event) => console.log(event.detail.totalProgress.toFixed(2), event.detail.url));
element.addEventListener('progress', (event) => {
  const phase: PlanarMirrorLoadPhase = event.detail.phase;
  const named: 'fetch' | 'parse' | 'textures' | 'shaders' = phase;
  console.log(named);
});
element.addEventListener('camera-change', (event) => console.log(event.detail.source === 'user-interaction'));
element.addEventListener('environment-change', (event) => console.log(event.detail.url?.length));
element.addEventListener('load', (event) => console.log(event.type));
// Events of HTMLElement keep their types.
element.addEventListener('click', (event) => console.log(event.clientX));

element.addEventListener('error', (event) => {
  // @ts-expect-error message is a string, not a number
  const wrong: number = event.detail.message;
  console.log(wrong);
});
element.addEventListener('progress', (event) => {
  // @ts-expect-error the progress detail has totalProgress, not loaded
  console.log(event.detail.loaded);
  // @ts-expect-error the phases are named: 'decode' is not one
  const wrong: PlanarMirrorLoadPhase = 'decode';
  console.log(wrong, event.detail.phase);
});

const surface = document.createElement('mirror-surface');
surface.plane = [1, 0, 0, 4];
const size: [number, number] = surface.size;
surface.addEventListener('error', (event) => console.log(event.detail.attribute, size));
// @ts-expect-error a <mirror-surface>'s alpha is a number
surface.alpha = 'half';
// @ts-expect-error boolean properties take booleans
element.paused = 'off';
