import type { PlanarMirrorErrorDetail } from '../src/index';

/** The one-line status under the element: the last error (red) or the last notice. */
export class StatusLine {
  /** The attribute the shown error is about, if any. */
  private errorAttribute: string | null = null;

  constructor(private readonly output: HTMLElement) {
    this.info('Ready. Drag the scene to orbit, wheel to zoom, arrow keys and +/- when focused.');
  }

  info(text: string): void {
    this.output.textContent = text;
    this.output.dataset.kind = 'info';
    this.errorAttribute = null;
  }

  error(text: string, attribute: string | null = null): void {
    this.output.textContent = text;
    this.output.dataset.kind = 'error';
    this.errorAttribute = attribute;
  }

  /** Whether the line shows an error about `attribute` (so that fixing it may clear it). */
  isErrorAbout(attribute: string): boolean {
    return this.errorAttribute === attribute;
  }

  /** Shows every `error` event that `source` fires (the element, or a `<mirror-surface>`). */
  listen(source: Element): void {
    source.addEventListener('error', (event) => {
      const detail = (event as CustomEvent<PlanarMirrorErrorDetail>).detail;
      if (!detail) return;
      // The message already names the attribute and the rejected value.
      const where = source.localName === 'planar-mirror' ? '' : ` on <${source.localName}>`;
      this.error(`Error (${detail.type})${where}: ${detail.message}`, detail.attribute ?? null);
    });
  }
}
