import type { PlanarMirrorErrorDetail } from '../src/index';

// Small helpers the docs pages share.

export function byId<T extends HTMLElement>(id: string): T {
  const found = document.getElementById(id);
  if (!found) throw new Error(`docs: #${id} is missing from the page`);
  return found as T;
}

/** Puts `text` into a `<pre><code>` (as text: samples are never parsed as HTML). */
export function showCode(id: string, text: string): void {
  byId(id).textContent = text.trimEnd();
}

/**
 * Shows the `error` events of the element and its `<mirror-surface>` children in `output`
 * (a `role="status"` line), and "loaded" once the first frame is on screen.
 */
export function reportStatus(element: Element, output: HTMLElement): void {
  const show = (source: Element) =>
    source.addEventListener('error', (event) => {
      const detail = (event as CustomEvent<PlanarMirrorErrorDetail>).detail;
      if (!detail) return;
      output.textContent = `Error (${detail.type}): ${detail.message}`;
      output.dataset.kind = 'error';
    });
  show(element);
  for (const surface of Array.from(element.querySelectorAll('mirror-surface'))) show(surface);
  element.addEventListener('load', () => {
    if (output.dataset.kind !== 'error') output.textContent = 'Loaded: drag to orbit, wheel to zoom.';
  }, { once: true });
}
