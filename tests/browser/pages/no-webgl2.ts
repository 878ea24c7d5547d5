// A browser without WebGL2: getContext('webgl2') answers null, before the package loads.
// Every error event is recorded (they do not bubble, so listeners go on the element first).
const original = HTMLCanvasElement.prototype.getContext;
HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, id: string, options?: unknown) {
  if (id === 'webgl2') return null;
  return original.call(this, id as '2d', options as CanvasRenderingContext2DSettings);
} as typeof original;

const state = window as unknown as { errors: unknown[]; planarMirrorReady: boolean };
state.errors = [];
for (const element of document.querySelectorAll('planar-mirror')) {
  element.addEventListener('error', (event) => state.errors.push((event as unknown as CustomEvent).detail));
}
await import('../../../src/index.js');
(window as unknown as { planarMirrorDebug: unknown }).planarMirrorDebug = (await import('../../../src/element/debug-info.js')).debugInfo;
state.planarMirrorReady = true;

export {};
