import type { MaskingMode } from '../render/renderer.js';
import type { LoadingMode, RevealMode } from './loading-gate.js';
import type { MirrorAttributeProperties } from './mirror-attributes.js';
import type { ScenePreset } from './scene-stage.js';

/**
 * The properties of `<planar-mirror>`'s attributes (attribute-table.ts has their meaning and
 * defaults). Each takes its typed value or, for lists and numbers, the attribute's text, read as
 * the attribute reads it; booleans take true / false; null or undefined restores the default,
 * as removing the attribute does; a value of another type (`paused = 'off'`, `plane = 5`)
 * warns, fires `error` and is ignored. Nothing is thrown into the page. Setting a property
 * does not write its attribute.
 */
export interface PlanarMirrorProperties extends MirrorAttributeProperties {
  /** 'stencil' keeps reflections inside their mirrors; 'none' shows the leak. */
  get masking(): MaskingMode;
  set masking(value: MaskingMode | null | undefined);
  /** Bounces drawn: 1 a plain mirror, 2 or more mirrors inside mirrors (at most {@link MAX_RECURSION}). */
  get recursion(): number;
  set recursion(value: number | null | undefined);
  /** Shadow mapping off (`disable-shadows`). */
  get disableShadows(): boolean;
  set disableShadows(value: boolean | null | undefined);
  /** The shadow map's width and height in texels (a power of two, 128..4096). */
  get shadowMapSize(): number;
  set shadowMapSize(value: number | null | undefined);
  /**
   * Multisample antialiasing: 'auto' (4 samples on a GPU, none on a software rasterizer),
   * 'off', or a number of samples as text ('2', '4', '8'), clamped to the GPU's. Reading gives
   * 'auto', 'off' or the count as text.
   */
  get antialias(): string;
  set antialias(value: string | null | undefined);
  /** 'teapot' (the built-in scene) or 'none' (an empty stage). */
  get preset(): ScenePreset;
  set preset(value: ScenePreset | null | undefined);
  /** The URL of the glTF model shown instead of the preset, or null (the attribute as written). */
  get src(): string | null;
  set src(value: string | null | undefined);
  /** 'transparent' (the default: the page shows through), 'environment' or a CSS colour, as given. */
  get background(): string;
  set background(value: string | null | undefined);
  /** Scales the light before tone mapping (default 1). */
  get exposure(): number;
  set exposure(value: number | null | undefined);
  /** Scales the environment's light (default 1). */
  get environmentIntensity(): number;
  set environmentIntensity(value: number | null | undefined);
  /** The URL of the environment image in use, or null for the studio (a load in progress or failed leaves it). */
  get environmentImage(): string | null;
  set environmentImage(value: string | null | undefined);
  /** The sun's irradiance (default 4). */
  get sunIntensity(): number;
  set sunIntensity(value: number | null | undefined);
  /** The sun's colour as given (a CSS colour; default 'white'). */
  get sunColor(): string;
  set sunColor(value: string | null | undefined);
  /** The unit direction towards the sun. */
  get sunDirection(): [number, number, number];
  set sunDirection(value: readonly number[] | string | null | undefined);
  /** How dark the sun's shadows are, 0..1 (default 1). */
  get shadowIntensity(): number;
  set shadowIntensity(value: number | null | undefined);
  /** Stops the animation clock. */
  get paused(): boolean;
  set paused(value: boolean | null | undefined);
  /** The animation clock in seconds; set it to show an exact moment. */
  get time(): number;
  set time(value: number | null | undefined);
  /** [azimuth°, elevation°, distance]: where the camera goes (the controls ease towards it). */
  get cameraOrbit(): [number, number, number];
  set cameraOrbit(value: readonly number[] | string | null | undefined);
  /** The point the camera orbits and looks at. */
  get cameraTarget(): [number, number, number];
  set cameraTarget(value: readonly number[] | string | null | undefined);
  /** Orbit with pointer, touch and keyboard. */
  get cameraControls(): boolean;
  set cameraControls(value: boolean | null | undefined);
  /** With the controls: no zooming (the wheel scrolls the page). */
  get disableZoom(): boolean;
  set disableZoom(value: boolean | null | undefined);
  /** The least azimuth, elevation and distance the controls reach, as given ('auto auto auto' by default). */
  get minCameraOrbit(): string;
  set minCameraOrbit(value: string | null | undefined);
  /** The greatest azimuth, elevation and distance the controls reach, as given. */
  get maxCameraOrbit(): string;
  set maxCameraOrbit(value: string | null | undefined);
  /** How the camera eases to where the controls moved it, in milliseconds (0: at once). */
  get interpolationDecay(): number;
  set interpolationDecay(value: number | null | undefined);
  /** Turns the camera slowly about the target while nobody drags it. */
  get autoRotate(): boolean;
  set autoRotate(value: boolean | null | undefined);
  /** 'lazy': no context and no downloads until the element nears the viewport. */
  get loading(): LoadingMode;
  set loading(value: LoadingMode | null | undefined);
  /** The URL of the image shown until the first frame, or null. */
  get poster(): string | null;
  set poster(value: string | null | undefined);
  /** 'manual': the poster stays until `dismissPoster()`. */
  get reveal(): RevealMode;
  set reveal(value: RevealMode | null | undefined);
  /** The text alternative of the rendered image. */
  get alt(): string;
  set alt(value: string | null | undefined);
}
