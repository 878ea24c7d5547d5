import type { PlanarMirrorLoopDetail } from './animation-player.js';
import type { PlanarMirrorEnvironmentChangeDetail } from './environment-source.js';
import type { PlanarMirrorProgressDetail } from './model-source.js';
import type { PlanarMirrorErrorDetail } from './report-error.js';

/** What a `camera-change` event carries in its `detail` (as model-viewer's). */
export interface PlanarMirrorCameraChangeDetail {
  /** What moved the camera: the user, with the controls. */
  source: 'user-interaction';
}

/**
 * The events of `<planar-mirror>`, for typed `addEventListener` (`error` is our CustomEvent,
 * not the DOM's ErrorEvent; `progress` ours, not a ProgressEvent). None bubbles.
 */
export interface PlanarMirrorElementEventMap extends Omit<HTMLElementEventMap, 'error' | 'progress' | 'load' | 'play' | 'pause'> {
  /** The first frame is on screen (with `src`, the first that shows the model; again for each new `src`). */
  load: Event;
  /** How much of the `src` model has loaded. */
  progress: CustomEvent<PlanarMirrorProgressDetail>;
  /** A bad attribute value, no WebGL2, a lost context, a model or image that did not load, a scene object that threw. */
  error: CustomEvent<PlanarMirrorErrorDetail>;
  /** The user moved the camera with the controls. */
  'camera-change': CustomEvent<PlanarMirrorCameraChangeDetail>;
  /**
   * A new light is on: the first frame lit by a new `environment-image` (or by the studio again,
   * once the attribute is removed) has been drawn. As model-viewer's.
   */
  'environment-change': CustomEvent<PlanarMirrorEnvironmentChangeDetail>;
  /** The lost WebGL context came back; the scene is drawn again. */
  'context-restored': Event;
  /** The `src` model's animation started playing (`play()`, `autoplay`). */
  play: Event;
  /** `pause()` stopped the animation and the clock. */
  pause: Event;
  /** The animation began a repetition anew (`detail.count`: how many since `play()`). */
  loop: CustomEvent<PlanarMirrorLoopDetail>;
  /** The last of `play({ repetitions })`'s repetitions ended; the model holds its last pose. */
  finished: Event;
}
