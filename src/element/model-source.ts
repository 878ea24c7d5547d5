import type { ReactiveController, ReactiveControllerHost } from 'lit';
import type { GLTFModel } from '../loaders/gltf/gltf-model.js';
import { loadGLTF } from '../loaders/gltf/load-gltf.js';
import type { WarmWait } from '../gl/warm-budget.js';
import { messageOf } from '../errors.js';
import { quoteURL } from '../text/url-text.js';
import { reportError } from './report-error.js';

/**
 * The phase of a `src` load a `progress` event names: `fetch` (the file, its buffers and images
 * arriving), `parse` (decoded, the model built), then, with `totalProgress` 1, what the first
 * frame is still waiting for before `load`: `textures` (going up to the GPU a few a frame) or
 * `shaders` (compiling).
 */
export type PlanarMirrorLoadPhase = 'fetch' | 'parse' | 'textures' | 'shaders';

/** What a `progress` event carries in its `detail` (as model-viewer's, with the phase). */
export interface PlanarMirrorProgressDetail {
  /** The fraction of the model loaded, 0 to 1, never decreasing; 1 once it is ready to draw. */
  totalProgress: number;
  /** The `src` being loaded. */
  url: string;
  /** What the load is doing now. */
  phase: PlanarMirrorLoadPhase;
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
  /** The phase the last `progress` named (so the first frame's phases are announced once each). */
  private phase: PlanarMirrorLoadPhase | null = null;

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
    const progress = (fraction: number, phase: PlanarMirrorLoadPhase): void => {
      if (loading.signal.aborted) return;
      this.phase = phase;
      host.dispatchEvent(new CustomEvent<PlanarMirrorProgressDetail>('progress', { detail: { totalProgress: fraction, url, phase } }));
    };
    progress(0, 'fetch');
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

  /**
   * The model is in and its first frame, drawn unseen, waited for `phase`: a `progress` of 1
   * naming it, once per change of phase (the element, until its `load`).
   */
  firstFrameWaited(phase: WarmWait): void {
    if (this.url === null || this.phase === phase) return;
    this.phase = phase;
    this.host.dispatchEvent(new CustomEvent<PlanarMirrorProgressDetail>('progress', { detail: { totalProgress: 1, url: this.url, phase } }));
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
