import { MirrorSurfaceElement } from './element/mirror-surface-element.js';
import { PlanarMirrorElement } from './element/planar-mirror-element.js';

/**
 * Defines `<planar-mirror>` and `<mirror-surface>`. Safe to run twice (two copies of the package
 * on one page): an existing definition is kept, with a warning. Does nothing outside a browser.
 */
export function defineElements(): void {
  if (typeof customElements === 'undefined') return;
  define('mirror-surface', MirrorSurfaceElement);
  define('planar-mirror', PlanarMirrorElement);
}

function define(name: string, constructor: CustomElementConstructor): void {
  const existing = customElements.get(name);
  if (existing) {
    if (existing !== constructor) console.warn(`planar-mirror: <${name}> is already defined (another copy of planar-mirror?); keeping the first definition`);
    return;
  }
  customElements.define(name, constructor);
}

defineElements();
