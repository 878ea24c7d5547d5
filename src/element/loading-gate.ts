import { parseChoice } from '../text/attribute-parsers.js';
import type { AttributeBinding } from './attribute-element.js';

export type LoadingMode = 'auto' | 'lazy' | 'eager';
export type RevealMode = 'auto' | 'manual';
const LOADING_MODES: readonly LoadingMode[] = ['auto', 'lazy', 'eager'];
const REVEAL_MODES: readonly RevealMode[] = ['auto', 'manual'];

/** How near the viewport a lazy element starts (model-viewer starts its lazy loads about as early). */
export const LAZY_MARGIN = '200px';

/**
 * `loading`, `poster` and `reveal`: whether the element may start yet (a lazy one waits, with
 * no WebGL context and no download, until it nears the viewport) and whether its poster is
 * shown (until the first frame, or with reveal="manual" until `dismissPoster()`).
 */
export class LoadingGate {
  loading: LoadingMode = 'auto';
  reveal: RevealMode = 'auto';
  poster: string | null = null;
  /** The element came near the viewport (or is not lazy). */
  private near = false;
  private drawn = false;
  private dismissed = false;
  private observer: IntersectionObserver | null = null;
  readonly bindings: ReadonlyMap<string, AttributeBinding>;

  /** `ready` is called once a waiting element may start; `changed` when the poster should show or hide. */
  constructor(
    private readonly host: HTMLElement,
    private readonly ready: () => void,
    private readonly changed: () => void,
  ) {
    this.bindings = new Map<string, AttributeBinding>([
      ['loading', {
        read: () => this.loading,
        apply: (text) => {
          this.loading = text === null ? 'auto' : parseChoice(text, 'loading', LOADING_MODES);
          if (this.loading !== 'lazy' && this.host.isConnected) this.arrive();
        },
      }],
      ['reveal', {
        read: () => this.reveal,
        apply: (text) => {
          this.reveal = text === null ? 'auto' : parseChoice(text, 'reveal', REVEAL_MODES);
          this.changed();
        },
      }],
      ['poster', {
        read: () => this.poster,
        apply: (text) => {
          this.poster = text?.trim() || null;
          this.changed();
        },
      }],
    ]);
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
  connect(): void {
    if (this.mayStart || typeof IntersectionObserver !== 'function') {
      this.arrive();
      return;
    }
    this.observer = new IntersectionObserver(this.onIntersection, { rootMargin: LAZY_MARGIN });
    this.observer.observe(this.host);
  }

  disconnect(): void {
    this.observer?.disconnect();
    this.observer = null;
  }

  /** The first frame (with `src`, the first showing the model) is on screen. */
  frameDrawn(): void {
    if (this.drawn) return;
    this.drawn = true;
    this.changed();
  }

  dismiss(): void {
    if (this.dismissed) return;
    this.dismissed = true;
    this.changed();
  }

  private arrive(): void {
    this.disconnect();
    const first = !this.near;
    this.near = true;
    if (first || this.loading !== 'lazy') this.ready();
  }

  private readonly onIntersection = (entries: IntersectionObserverEntry[]): void => {
    if (entries[entries.length - 1].isIntersecting) this.arrive();
  };
}
