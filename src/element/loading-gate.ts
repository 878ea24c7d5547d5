import type { ReactiveController, ReactiveControllerHost } from 'lit';

export type LoadingMode = 'auto' | 'lazy' | 'eager';
export type RevealMode = 'auto' | 'manual';
export const LOADING_MODES: readonly LoadingMode[] = ['auto', 'lazy', 'eager'];
export const REVEAL_MODES: readonly RevealMode[] = ['auto', 'manual'];

/** How near the viewport a lazy element starts (model-viewer starts its lazy loads about as early). */
export const LAZY_MARGIN = '200px';

/**
 * `loading`, `poster` and `reveal`: whether the element may start yet (a lazy one waits, with
 * no WebGL context and no download, until it nears the viewport) and whether its poster is
 * shown (until the first frame, or with reveal="manual" until `dismissPoster()`).
 */
export class LoadingGate implements ReactiveController {
  loading!: LoadingMode;
  reveal!: RevealMode;
  poster!: string | null;
  /** The element came near the viewport (or is not lazy). */
  private near = false;
  private drawn = false;
  private dismissed = false;
  private observer: IntersectionObserver | null = null;
  /**
   * Between hostConnected and hostDisconnected. Not `host.isConnected`: an element the parser
   * makes already in the page is connected while its constructor gives the table's defaults, and
   * `loading="auto"` then must not count as having arrived before `loading="lazy"` is read.
   */
  private connected = false;

  /** `ready` is called once a waiting element may start; the poster's changes re-render the host. */
  constructor(
    private readonly host: ReactiveControllerHost & HTMLElement,
    private readonly ready: () => void,
  ) {
    host.addController(this);
  }

  setLoading(loading: LoadingMode): void {
    this.loading = loading;
    if (loading !== 'lazy' && this.connected) this.arrive();
  }

  setReveal(reveal: RevealMode): void {
    this.reveal = reveal;
    this.host.requestUpdate();
  }

  setPoster(url: string | null): void {
    this.poster = url;
    this.host.requestUpdate();
  }

  /** Whether the element may make its context and fetch what it shows. */
  get mayStart(): boolean {
    return this.loading !== 'lazy' || this.near;
  }

  /** Whether the poster (its image or the `poster` slot) covers the element. */
  get posterShown(): boolean {
    return !this.dismissed && (this.reveal === 'manual' || !this.drawn);
  }

  /** The element joined the page: a lazy one watches for the viewport. */
  hostConnected(): void {
    this.connected = true;
    if (this.mayStart || typeof IntersectionObserver !== 'function') {
      this.arrive();
      return;
    }
    this.observer = new IntersectionObserver(this.onIntersection, { rootMargin: LAZY_MARGIN });
    this.observer.observe(this.host);
  }

  hostDisconnected(): void {
    this.connected = false;
    this.unobserve();
  }

  private unobserve(): void {
    this.observer?.disconnect();
    this.observer = null;
  }

  /** The first frame (with `src`, the first showing the model) is on screen. */
  frameDrawn(): void {
    if (this.drawn) return;
    this.drawn = true;
    this.host.requestUpdate();
  }

  dismiss(): void {
    if (this.dismissed) return;
    this.dismissed = true;
    this.host.requestUpdate();
  }

  private arrive(): void {
    this.unobserve();
    const first = !this.near;
    this.near = true;
    if (first || this.loading !== 'lazy') this.ready();
  }

  private readonly onIntersection = (entries: IntersectionObserverEntry[]): void => {
    if (entries[entries.length - 1].isIntersecting) this.arrive();
  };
}
