import type { PlanarMirrorLoopDetail } from './animation-player.js';
import type { PlanarMirrorEnvironmentChangeDetail } from './environment-source.js';
import type { PlanarMirrorProgressDetail } from './model-source.js';
import type { PlanarMirrorErrorDetail } from './report-error.js';

/** What a `camera-change` event carries in its `detail` (as model-viewer's). */
export interface PlanarMirrorCameraChangeDetail {
  /**
   * What moved the camera: the user, with the controls (`user-interaction`, at once); `auto-rotate`
   * (`automatic`, with the frame); an attribute, a property or a model's framing (`none`, with
   * the frame).
   */
  source: 'user-interaction' | 'automatic' | 'none';
}

/** What a `model-visibility` event carries in its `detail` (as model-viewer's). */
export interface PlanarMirrorModelVisibilityDetail {
  /** Whether the drawn frame shows the `src` model (false once it is removed, or while the poster covers it). */
  visible: boolean;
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
  /** The camera moved: the user with the controls, auto-rotate, or a camera attribute or property (`detail.source`). */
  'camera-change': CustomEvent<PlanarMirrorCameraChangeDetail>;
  /** A drawn frame first shows the `src` model, or no longer shows it (`detail.visible`). */
  'model-visibility': CustomEvent<PlanarMirrorModelVisibilityDetail>;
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
