import type { ReactiveController, ReactiveControllerHost } from 'lit';
import type { EnvironmentImage } from '../loaders/load-environment.js';
import type { Renderer } from '../render/renderer.js';
import { messageOf } from '../errors.js';
import { quoteURL } from '../text/url-text.js';
import { reportError } from './report-error.js';
import { sharedEnvironmentImage } from '../loaders/shared-environment-load.js';

/** model-viewer's names of its built-in lights: both are our studio. */
const STUDIO_WORDS: readonly string[] = ['neutral', 'legacy'];

/** What an `environment-change` event carries in its `detail`. */
export interface PlanarMirrorEnvironmentChangeDetail {
  /** The `environment-image` now lighting the scene, or null for the built-in studio. */
  url: string | null;
}

/**
 * The `environment-image` attribute: loads the URL (a newer value aborts an older load), keeps
 * the image once decoded and hands it to the renderer (`Renderer.environment`) on the next frame.
 * A failed load is reported (an `error` event of type 'environment' naming the URL and the
 * reason) and the light before it stays. No value (or an empty one), `neutral` or `legacy`
 * (model-viewer's words for its built-in lights) is the built-in studio. Each element's light is
 * its own; elements with the same URL share the decoded image (shared-environment-load.ts) and
 * so its prefiltered cube on the GPU.
 */
export class EnvironmentSource implements ReactiveController {
  /** The URL of the image in use (null: the studio); a load in progress or failed leaves it. */
  url: string | null = null;
  /** environment-image as given (`neutral` reads back as `neutral`). */
  given: string | null = null;
  private image: EnvironmentImage | null = null;
  /** The maps do not yet show {@link image}. */
  private stale = false;
  /** A new light was given that no `environment-change` has announced yet. */
  private unannounced = false;
  private loading: AbortController | null = null;
  /** An image the renderer refused (skybox-image: reported once). */
  private refused: EnvironmentImage | null = null;

  /** A URL waiting for a lazy element to near the viewport. */
  private waiting: string | null = null;

  /**
   * `changed` is called when a new light is ready to apply (the element asks for a frame);
   * `mayLoad` is false while a `loading="lazy"` element is far from the viewport.
   */
  constructor(
    private readonly host: ReactiveControllerHost & HTMLElement & { requestRender(): void },
    private readonly mayLoad: () => boolean = () => true,
    /** The attribute it serves, for its messages: environment-image, or skybox-image (the sky's own). */
    private readonly attribute = 'environment-image',
  ) {
    host.addController(this);
  }

  hostConnected(): void {
    this.connected();
  }

  /** What the property reads: the URL in use, or the studio's word when one was given (null: none). */
  get value(): string | null {
    const given = this.given;
    return given !== null && STUDIO_WORDS.includes(given.toLowerCase()) ? given : this.url;
  }

  /** A lazy element neared the viewport: the image it waited with loads now. */
  connected(): void {
    const url = this.waiting;
    this.waiting = null;
    if (url !== null && this.mayLoad()) this.set(url);
  }

  /** Starts using `url`: a URL to load, or null (`neutral`, `legacy`) for the studio. */
  set(given: string | null): void {
    this.loading?.abort();
    this.loading = null;
    this.waiting = null;
    const url = given !== null && STUDIO_WORDS.includes(given.toLowerCase()) ? null : given;
    this.given = given;
    if (url !== null && !this.mayLoad()) {
      this.waiting = url;
      return;
    }
    if (url === null) {
      this.use(null, null);
      return;
    }
    const loading = new AbortController();
    this.loading = loading;
    // The decoders load with the first environment image: a page without one never fetches them.
    import('../loaders/load-environment.js')
      .then(({ loadEnvironmentImage }) => sharedEnvironmentImage(url, loadEnvironmentImage))
      .then(
      (image) => {
        if (loading.signal.aborted) return;
        this.loading = null;
        this.use(url, image);
      },
      (error: unknown) => {
        if (loading.signal.aborted) return;
        this.loading = null;
        reportError(this.host, {
          type: 'environment',
          url,
          message: `${this.attribute} ${quoteURL(url)} was not loaded, the light before it stays: ${messageOf(error)}`,
        });
      },
    );
  }

  /** The element's renderer is new (first connect, a restored context): apply an image again. */
  renew(): void {
    if (this.image) this.stale = true;
  }

  /** Gives `renderer` the new light, if one is waiting (a no-op on most frames). */
  apply(renderer: Renderer): void {
    if (!this.stale) return;
    this.stale = false;
    try {
      renderer.environment = this.image;
    } catch (error) {
      this.unannounced = false;
      reportError(this.host, { type: 'environment', message: `${this.attribute} ${quoteURL(this.url ?? '')}: ${messageOf(error)}` });
    }
  }

  /**
   * skybox-image's part of the frame: the sky shows its image (null: the light's), and, where
   * `lights` (no environment-image given), it lights the scene too, as model-viewer's skybox-image
   * does. Setting the same image again costs nothing; one the GPU refuses is reported once.
   */
  applySky(renderer: Renderer, lights: boolean): void {
    const image = this.image;
    if (image !== null && image === this.refused) return;
    try {
      renderer.skybox = image;
      if (lights) renderer.environment = image;
    } catch (error) {
      this.refused = image;
      reportError(this.host, { type: 'environment', message: `${this.attribute} ${quoteURL(this.url ?? '')}: ${messageOf(error)}` });
    }
  }

  private use(url: string | null, image: EnvironmentImage | null): void {
    // Removing the attribute before any image was shown leaves the maps as they are.
    if (image === null && this.image === null) {
      this.url = null;
      return;
    }
    this.url = url;
    this.image = image;
    this.stale = true;
    this.unannounced = true;
    this.host.requestRender();
  }

  /**
   * A frame was drawn: if it was the first with a new light (an image, or the studio again),
   * fires `environment-change` (model-viewer's name; detail `{ url }`, null for the studio), so a
   * page or a screenshot tool knows the final light is on.
   */
  frameDrawn(): void {
    if (!this.unannounced || this.stale) return;
    this.unannounced = false;
    const detail: PlanarMirrorEnvironmentChangeDetail = { url: this.url };
    this.host.dispatchEvent(new CustomEvent('environment-change', { detail }));
  }
}
