import type { ReactiveController, ReactiveControllerHost } from 'lit';
import type { GLTFModel } from '../loaders/gltf/gltf-model.js';
import { loadGLTF } from '../loaders/gltf/load-gltf.js';
import { messageOf } from '../errors.js';
import { quoteURL } from '../text/url-text.js';
import { reportError } from './report-error.js';

/** What a `progress` event carries in its `detail` (as model-viewer's). */
export interface PlanarMirrorProgressDetail {
  /** The fraction of the model loaded, 0 to 1, never decreasing; 1 once it is ready to draw. */
  totalProgress: number;
  /** The `src` being loaded. */
  url: string;
}

/** The element, as the model source reports to it. */
export type ModelSourceHost = ReactiveControllerHost & HTMLElement;

/** What the stage does as a model comes and goes. */
export interface ModelSourceEvents {
  /** A model loaded (or, with null, `src` was removed): show it; throws, changing nothing, to refuse it. */
  show(model: GLTFModel | null): void;
  /** A load failed (reported already): what the element shows stays. */
  failed(): void;
}

/**
 * The `src` attribute: loads the glTF model it names (a newer value, or the element leaving
 * the page, aborts an older load), reporting `progress` events as it goes, and hands the model
 * to the element once it is ready. A failed load is reported (an `error` event of type 'model'
 * with the URL and the reason) and what the element showed stays. No value (or an empty one):
 * no model (the element shows its preset).
 */
export class ModelSource implements ReactiveController {
  /** The URL of the model in use (null: none); a load in progress or failed leaves it. */
  url: string | null = null;
  /** The URL being loaded, or null. */
  private pendingUrl: string | null = null;
  private loading: AbortController | null = null;

  /** @param mayLoad false while a `loading="lazy"` element is far from the viewport: nothing is fetched. */
  constructor(
    private readonly host: ModelSourceHost,
    private readonly events: ModelSourceEvents,
    private readonly mayLoad: () => boolean = () => true,
  ) {
    host.addController(this);
  }

  /** The element joined the page: a load not started, or aborted by leaving, starts. */
  hostConnected(): void {
    this.connected();
  }

  /** The element left the page: a load in progress is aborted (it starts again on reconnecting). */
  hostDisconnected(): void {
    this.abort();
  }

  /** Whether a load is in progress (the element's `load` waits for it). */
  get pending(): boolean {
    return this.pendingUrl !== null;
  }

  /** Starts using `url`, or none (null). */
  set(url: string | null): void {
    this.abort();
    this.pendingUrl = url;
    if (url === null) {
      if (this.url !== null) {
        this.url = null;
        this.events.show(null);
      }
      return;
    }
    if (this.host.isConnected && this.mayLoad()) this.start(url);
  }

  /** A load not started (a lazy element that neared the viewport), or aborted by leaving, starts. */
  connected(): void {
    if (this.pendingUrl !== null && this.loading === null && this.host.isConnected && this.mayLoad()) this.start(this.pendingUrl);
  }

  /** Aborts a load in progress (the element left the page, or `src` changed). */
  abort(): void {
    this.loading?.abort();
    this.loading = null;
  }

  private start(url: string): void {
    const loading = new AbortController();
    this.loading = loading;
    const host = this.host;
    const progress = (fraction: number): void => {
      if (loading.signal.aborted) return;
      host.dispatchEvent(new CustomEvent<PlanarMirrorProgressDetail>('progress', { detail: { totalProgress: fraction, url } }));
    };
    progress(0);
    loadGLTF(url, { signal: loading.signal, progress }).then(
      (model) => {
        if (loading.signal.aborted) return;
        this.loading = null;
        this.pendingUrl = null;
        const previous = this.url;
        this.url = url;
        try {
          // The stage may refuse a model it cannot show (one without extent).
          this.events.show(model);
        } catch (error) {
          this.url = previous;
          this.fail(url, error);
        }
      },
      (error: unknown) => {
        if (loading.signal.aborted) return;
        this.loading = null;
        this.pendingUrl = null;
        this.fail(url, error);
      },
    );
  }

  private fail(url: string, error: unknown): void {
    reportError(this.host, {
      type: 'model',
      url,
      message: `src ${quoteURL(url)} was not loaded, the scene before it stays: ${messageOf(error)}`,
    });
    this.events.failed();
  }
}
