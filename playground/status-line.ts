import type { PlanarMirrorErrorDetail } from '../src/index';

/** The one-line status under the controls: the last error (red) or the last notice. */
export class StatusLine {
  constructor(private readonly output: HTMLElement) {
    this.info('Ready. Drag the scene to orbit, wheel to zoom, arrow keys and +/- when focused.');
  }

  info(text: string): void {
    this.output.textContent = text;
    this.output.dataset.kind = 'info';
  }

  error(text: string): void {
    this.output.textContent = text;
    this.output.dataset.kind = 'error';
  }

  /** Shows every `error` event that `source` fires (the element, or a `<mirror-surface>`). */
  listen(source: Element): void {
    source.addEventListener('error', (event) => {
      const detail = (event as CustomEvent<PlanarMirrorErrorDetail>).detail;
      if (!detail) return;
      const where = detail.attribute ? ` ${detail.attribute}=${JSON.stringify(detail.value ?? '')}` : '';
      this.error(`error (${detail.type}) on <${source.localName}>${where}: ${detail.message}`);
    });
  }
}
