import type { ReactiveController, ReactiveControllerHost } from 'lit';

/** The drawing buffer follows the device pixel ratio up to this cap (cost grows with its square). */
export const MAX_PIXEL_RATIO = 2;

/**
 * The element's box and its pixels: its CSS size (a ResizeObserver), the device pixel ratio
 * (capped at {@link MAX_PIXEL_RATIO}; a change, from zoom or another screen, redraws) and the
 * drawing buffer's size that follows from both. A change of either asks the element for a frame.
 * Observed while the element is connected.
 */
export class Viewport implements ReactiveController {
  cssWidth = 0;
  cssHeight = 0;
  /** The drawing buffer's size, after {@link measure}. */
  width = 1;
  height = 1;
  private resize: ResizeObserver | null = null;
  private ratioQuery: MediaQueryList | null = null;

  constructor(private readonly host: ReactiveControllerHost & HTMLElement & { requestRender(): void }) {
    host.addController(this);
  }

  hostConnected(): void {
    this.resize = new ResizeObserver(this.onResize);
    this.resize.observe(this.host);
    const rect = this.host.getBoundingClientRect();
    this.cssWidth = rect.width;
    this.cssHeight = rect.height;
    this.watchPixelRatio();
  }

  hostDisconnected(): void {
    this.resize?.disconnect();
    this.resize = null;
    this.ratioQuery?.removeEventListener('change', this.onPixelRatioChange);
    this.ratioQuery = null;
  }

  /** The box's aspect (width / height), or `fallback` while it has no size. */
  aspect(fallback: number): number {
    return this.cssWidth > 0 && this.cssHeight > 0 ? this.cssWidth / this.cssHeight : fallback;
  }

  /** Works out the drawing buffer's size; false for a zero-size (or display: none) box: nothing to draw. */
  measure(): boolean {
    if (this.cssWidth <= 0 || this.cssHeight <= 0) return false;
    const ratio = Math.min(MAX_PIXEL_RATIO, window.devicePixelRatio || 1);
    this.width = Math.max(1, Math.round(this.cssWidth * ratio));
    this.height = Math.max(1, Math.round(this.cssHeight * ratio));
    return true;
  }

  private watchPixelRatio(): void {
    if (typeof matchMedia !== 'function') return;
    this.ratioQuery?.removeEventListener('change', this.onPixelRatioChange);
    this.ratioQuery = matchMedia(`(resolution: ${window.devicePixelRatio || 1}dppx)`);
    this.ratioQuery.addEventListener('change', this.onPixelRatioChange);
  }

  private readonly onPixelRatioChange = (): void => {
    this.watchPixelRatio();
    this.host.requestRender();
  };

  private readonly onResize = (entries: ResizeObserverEntry[]): void => {
    const box = entries[entries.length - 1].contentRect;
    if (box.width === this.cssWidth && box.height === this.cssHeight) return;
    this.cssWidth = box.width;
    this.cssHeight = box.height;
    this.host.requestRender();
  };
}
