import { vec3 } from 'gl-matrix';
import { LitElement, css, html, type PropertyValues } from 'lit';
import { PlanarMirrorError } from '../errors.js';
import type { FrameStats } from '../gl/gl-device.js';
import { SharedContext } from '../gl/shared-context.js';
import { DEFAULT_SHADOW_MAP_SIZE } from '../gl/shadow-target.js';
import { WebGLUnavailableError } from '../gl/webgl-unavailable-error.js';
import { applyMirrorOptions, Mirror, type ClippingMode, type MirrorOptions, type MirrorShape } from '../render/mirror.js';
import { resolveMirrorOptions } from '../render/mirror-options.js';
import { MASKING_MODES, MAX_RECURSION, Renderer, type MaskingMode } from '../render/renderer.js';
import { Scene } from '../scene/scene.js';
import { BobbingTeapot, PresetFloor } from '../scene/teapot-preset.js';
import {
  parseCameraOrbit,
  parseChoice,
  parseInteger,
  parseNumberInRange,
  parseShadowMapSize,
  parseSwitch,
  parseVector3,
} from '../text/attribute-parsers.js';
import { CameraControls, type Orbit } from './camera-controls.js';
import { EnvironmentAttribute } from './environment-attribute.js';
import type { GLTFModel } from '../gltf/gltf-model.js';
import { ModelSource } from './model-source.js';
import { stageModel } from './model-stage.js';
import { DEFAULT_FOV_DEGREES } from '../render/orbit-camera.js';
import { checkDrawFrames, MAX_TIME } from './draw-frames.js';
import { FrameGuard } from './frame-guard.js';
import { applyLookAttribute, DEFAULT_BACKGROUND, defaultLook, isLookAttribute, LOOK_ATTRIBUTES, type LookAttribute, type SceneLook } from './look-attributes.js';
import { applyMirrorAttribute, isMirrorAttribute, MIRROR_ATTRIBUTES, type MirrorAttribute } from './mirror-attributes.js';
import { propertyText } from './property-values.js';
import { messageOf, reportError } from './report-error.js';
import { describeValue } from '../text/value-text.js';

/** Scene presets: the built-in teapot scene, or an empty stage for the page to fill. */
export type ScenePreset = 'teapot' | 'none';
const PRESETS: readonly ScenePreset[] = ['teapot', 'none'];

/** The drawing buffer follows the device pixel ratio up to this cap (cost grows with its square). */
export const MAX_PIXEL_RATIO = 2;

const ELEMENT_ATTRIBUTES = [
  'masking',
  'recursion',
  'shadows',
  'shadow-map-size',
  'paused',
  'time',
  'camera-orbit',
  'camera-target',
  'camera-controls',
  'preset',
  'alt',
  'environment-image',
  'src',
] as const;
type ElementAttribute = (typeof ELEMENT_ATTRIBUTES)[number];

/** What {@link PlanarMirrorElement.debug} reports about the shared context (tests, diagnostics). */
export interface PlanarMirrorDebugInfo {
  /** The WebGL2 context every element draws with. */
  gl: WebGL2RenderingContext;
  /** GPU objects created and deleted on it since it was made (or last restored). */
  created: number;
  deleted: number;
  live: number;
  /** Geometries on the GPU (each shared by every object that draws it). */
  meshes: number;
  /** Elements drawing with it now. */
  elements: number;
  /** Objects shared by every element on it: programs, the environment maps and shadow maps (one per size in use). */
  sharedObjects: number;
}

const OWN_MIRROR = "the element's own mirror: its attributes describe it";
const CHILD_MIRROR = "a <mirror-surface> child's mirror: remove the child element instead";
const CONTEXT_LOST_MESSAGE = 'the WebGL context was lost; waiting for it to be restored';

const DEFAULT_ORBIT: Orbit = Object.freeze({ azimuth: 30, elevation: 25, distance: 9 }) as Orbit;

/**
 * `<planar-mirror>`: a 3D scene with real-time planar mirrors (stencil-masked, obliquely
 * clipped, shadow-mapped). Its own attributes describe its first mirror; more mirrors are
 * `<mirror-surface>` children.
 *
 * @element planar-mirror
 * @attr {string} [plane=0 1 0 0] - The mirror's plane a b c d (a x + b y + c z + d = 0; the normal points to the reflecting side), or none: the stage has no mirror of its own (only its <mirror-surface> children and script mirrors), and the teapot preset stands on an opaque floor.
 * @attr {string} [size=8 8] - The mirror's width and height, each above 0 and at most 10000.
 * @attr {number} [alpha=0.4] - Opacity of the surface over its reflection, 0..1: 0 a perfect mirror, 1 opaque.
 * @attr {'oblique' | 'discard' | 'none'} [clipping=oblique] - How geometry behind the mirror is kept out of the reflection.
 * @attr {string} up - The direction x y z of the mirror quad's up edge; unset: world +Y (world -Z for floors and ceilings).
 * @attr {string} center - A point x y z the mirror quad is centred on, projected onto the plane (so one slightly off it works); unset: the plane's point nearest the origin.
 * @attr {boolean} [fresnel=off] - A switch (present, on or off): opacity rises towards grazing angles.
 * @attr {'rectangle' | 'ellipse' | 'polygon'} [shape=rectangle] - The mirror's outline: the size rectangle, the ellipse inscribed in it, or the polygon of points.
 * @attr {string} points - The polygon's corners "x y, x y, …" (3 to 1024) in the mirror's frame: x along its right edge, y along up, from its centre; either winding, not crossing itself. Used with shape="polygon"; unset: the size rectangle.
 * @attr {'stencil' | 'none'} [masking=stencil] - 'stencil' keeps reflections inside their mirrors; 'none' shows the leak.
 * @attr {number} [recursion=1] - Bounces drawn, 1..8: 2 or more shows mirrors inside mirrors; a mirror seen past the last bounce is drawn as a plain panel of its colour.
 * @attr {boolean} [shadows=on] - A switch (present, on or off): shadow mapping.
 * @attr {number} [shadow-map-size=1024] - The shadow map's width and height in texels: a power of two, 128..4096.
 * @attr {boolean} [paused=off] - A switch (present, on or off): stops the animation clock.
 * @attr {number} [time=0] - The animation clock in seconds; set it to show an exact moment.
 * @attr {string} [camera-orbit=30 25 9] - Azimuth and elevation in degrees, and distance.
 * @attr {string} [camera-target=0 0.5 0] - The point the camera orbits and looks at, x y z.
 * @attr {boolean} [camera-controls=off] - A switch (present, on or off): orbit with pointer, touch and keyboard.
 * @attr {'teapot' | 'none'} [preset=teapot] - The built-in scene, or an empty stage for the page to fill.
 * @attr {string} [alt=A 3D scene with a mirror] - The text alternative of the rendered image.
 * @attr {string} [background=transparent] - transparent (the page shows through), environment (the studio drawn as the sky, in mirrors too) or any CSS colour.
 * @attr {number} [exposure=1] - Scales the light before tone mapping (Khronos PBR Neutral), 0..100.
 * @attr {number} [environment-intensity=1] - Scales the environment's light (the built-in studio), 0..100.
 * @attr {string} environment-image - The URL of an equirectangular image (.hdr, PNG, JPEG; at most 4096 x 2048) to light the scene with instead of the studio; shared by every element on the page, the last one set wins.
 * @attr {number} [sun-intensity=4] - The sun's irradiance, 0..1000 (a white matte surface facing it shows intensity / π of its colour).
 * @attr {string} [sun-color=white] - The sun's colour, any CSS colour (its alpha is ignored).
 * @attr {string} [sun-direction=3 8 4] - The direction x y z towards the sun (not zero); it casts the shadows.
 * @attr {number} [shadow-intensity=1] - How dark the sun's shadows are, 0 (none) to 1.
 * @slot - Fallback content, shown when WebGL2 is unavailable.
 * @attr {string} src - The URL of a glTF 2.0 model (.glb, or .gltf with its files beside it) shown instead of the preset, standing on the floor mirror, centred and framed; removing it brings the preset back.
 * @fires load - When the first frame is on screen, and again when the first frame with a new `src` model is.
 * @fires progress - A CustomEvent whose detail is {@link PlanarMirrorProgressDetail}: how much of the `src` model has loaded.
 * @fires error - A CustomEvent whose detail is {@link PlanarMirrorErrorDetail}: a bad attribute value, no WebGL2, a lost context.
 * @fires context-restored - The WebGL context came back after a loss; the scene is drawn again.
 * @fires camera-change - After the user moved the camera with the controls.
 * @csspart canvas - The canvas the scene is drawn in.
 * @cssprop [--planar-mirror-focus-ring=2px solid #4c9ffe] - The focus ring with camera-controls.
 */
export class PlanarMirrorElement extends LitElement {
  static override styles = css`
    :host {
      display: inline-block;
      position: relative;
      width: 300px;
      height: 150px;
      contain: content;
    }
    :host(:focus-visible) {
      outline: var(--planar-mirror-focus-ring, 2px solid #4c9ffe);
      outline-offset: 2px;
    }
    canvas {
      display: block;
      width: 100%;
      height: 100%;
      touch-action: none;
    }
    :host([camera-controls]) canvas {
      cursor: grab;
    }
    canvas[hidden],
    .fallback[hidden] {
      display: none;
    }
  `;

  static override get observedAttributes(): string[] {
    return [...super.observedAttributes, ...MIRROR_ATTRIBUTES, ...ELEMENT_ATTRIBUTES, ...LOOK_ATTRIBUTES];
  }

  /** The objects drawn: add and remove your own {@link SceneObject}s. */
  readonly scene = new Scene();

  private readonly firstMirror = new Mirror();
  /** The background, the light and the exposure, as the look attributes set them. */
  private readonly look = defaultLook();
  /** The look attributes' texts as last applied (null: the default), for their properties. */
  private readonly lookText: Partial<Record<LookAttribute, string | null>> = {};
  /** False with plane="none": the stage draws only its children's and script's mirrors. */
  private hasOwnMirror = true;
  /** The teapot preset's opaque floor, in the scene while the stage has no mirror of its own. */
  private readonly presetFloor = new PresetFloor();
  private readonly childMirrors = new Map<Element, Mirror>();
  private mirrorList: Mirror[] = [this.firstMirror];
  private maskingValue: MaskingMode = 'stencil';
  private recursionValue = 1;
  private shadowsValue = true;
  private shadowMapSizeValue = DEFAULT_SHADOW_MAP_SIZE;
  private pausedValue = false;
  private timeValue = 0;
  private readonly orbit: Orbit = { ...DEFAULT_ORBIT };
  private readonly target: [number, number, number] = [0, 0.5, 0];
  /** What removing camera-orbit / camera-target restores: the defaults, or a model's framing. */
  private readonly defaultOrbit: Orbit = { ...DEFAULT_ORBIT };
  private readonly defaultTarget: [number, number, number] = [0, 0.5, 0];
  /** The `src` model in the scene, or null. */
  private shownModel: GLTFModel | null = null;
  private readonly modelSource = new ModelSource(this, {
    loaded: (model) => this.showModel(model),
    removed: () => this.showModel(null),
    failed: () => {
      this.applyPreset();
      this.requestRender();
    },
  });
  private cameraControlsValue = false;
  private presetValue: ScenePreset = 'teapot';
  private altValue = 'A 3D scene with a mirror';
  private readonly presetObjects = [new BobbingTeapot()];
  private readonly environmentLight = new EnvironmentAttribute(this, () => this.requestRender());

  private canvas: HTMLCanvasElement | null = null;
  /** The element's canvas shows frames drawn on the page's shared WebGL context. */
  private output: CanvasRenderingContext2D | null = null;
  private shared: SharedContext | null = null;
  private renderer: Renderer | null = null;
  private readonly lastStats: FrameStats = { drawCalls: 0, triangles: 0, reflectionPasses: 0, mirrorsCulled: 0, objectsCulled: 0, shadowPasses: 0 };
  private failed = false;
  /** A frame is being drawn (a scene object's draw() may remove the element meanwhile). */
  private drawing = false;
  private readonly guard = new FrameGuard(this);
  private loaded = false;
  private frameHandle = 0;
  private lastFrameTime: number | null = null;
  private visibleOnScreen = true;
  private reducedMotion = false;
  private cssWidth = 0;
  private cssHeight = 0;
  private controls: CameraControls | null = null;
  private resizeObserver: ResizeObserver | null = null;
  private intersectionObserver: IntersectionObserver | null = null;
  private mutationObserver: MutationObserver | null = null;
  private motionQuery: MediaQueryList | null = null;
  /** Matches the current device pixel ratio; its change (zoom, another screen) redraws. */
  private ratioQuery: MediaQueryList | null = null;

  constructor() {
    super();
    // The renderer frees what a removed object used; the element only draws again.
    this.scene.subscribe(() => this.requestRender());
    this.applyPreset();
  }

  // ---- Typed properties (each mirrors an attribute; bad values warn and are ignored) ----
  // A property takes its typed value or the attribute's text, read as the attribute reads it
  // (`shadows = 'off'` is off; the TypeScript types name only the typed value, so a typed page
  // is told of a string where a number belongs, while plain JavaScript gets the tolerance); null or undefined restores the default, as removing the
  // attribute does; a value of another type warns, fires `error` and is ignored. Nothing
  // thrown reaches the page (property-values.ts).

  /**
   * The first mirror's plane a, b, c, d (normal towards the reflecting side), or null after
   * `plane = 'none'`: the stage has no mirror of its own.
   */
  get plane(): [number, number, number, number] | null {
    if (!this.hasOwnMirror) return null;
    const p = this.firstMirror.plane;
    return [p[0], p[1], p[2], p[3]];
  }
  set plane(value: readonly number[] | string | null | undefined) {
    this.setFromProperty('plane', value);
  }

  /** Opacity of the first mirror's surface over its reflection: 0 a perfect mirror, 1 opaque. */
  get alpha(): number {
    return this.firstMirror.alpha;
  }
  set alpha(value: number | null | undefined) {
    this.setFromProperty('alpha', value);
  }

  /** How geometry behind the mirror is kept out of it: 'oblique', 'discard' or 'none'. */
  get clipping(): ClippingMode {
    return this.firstMirror.clipping;
  }
  set clipping(value: ClippingMode | null | undefined) {
    this.setFromProperty('clipping', value);
  }

  /** The first mirror's width and height. */
  get size(): [number, number] {
    return [this.firstMirror.size[0], this.firstMirror.size[1]];
  }
  set size(value: readonly number[] | string | null | undefined) {
    this.setFromProperty('size', value);
  }

  /** The first mirror's up direction hint, or null for the default. */
  get up(): [number, number, number] | null {
    const m = this.firstMirror;
    return m.hasUpHint ? [m.up[0], m.up[1], m.up[2]] : null;
  }
  set up(value: readonly number[] | string | null | undefined) {
    this.setFromProperty('up', value);
  }

  /**
   * The point the first mirror is centred on (projected onto its plane), as given, or null for
   * the default: the plane's point nearest the origin.
   */
  get center(): [number, number, number] | null {
    const m = this.firstMirror;
    return m.hasCenter ? [m.center[0], m.center[1], m.center[2]] : null;
  }
  set center(value: readonly number[] | string | null | undefined) {
    this.setFromProperty('center', value);
  }

  /** The first mirror's outline: 'rectangle' (its size), 'ellipse' (inscribed in it) or 'polygon' (its points). */
  get shape(): MirrorShape {
    return this.firstMirror.shape as MirrorShape;
  }
  set shape(value: MirrorShape | null | undefined) {
    this.setFromProperty('shape', value);
  }

  /**
   * The first mirror's polygon corners `[x, y]` in its own frame (right, up, from its centre), or
   * null when unset; takes `'x y, x y, …'`, pairs or a flat list of numbers.
   */
  get points(): [number, number][] | null {
    return this.firstMirror.points;
  }
  set points(value: readonly (readonly [number, number])[] | readonly number[] | string | null | undefined) {
    this.setFromProperty('points', value);
  }

  /** Whether the first mirror's opacity rises towards grazing angles. */
  get fresnel(): boolean {
    return this.firstMirror.material.fresnel;
  }
  set fresnel(value: boolean | null | undefined) {
    this.setFromProperty('fresnel', value);
  }

  /** 'stencil' keeps reflections inside their mirrors; 'none' shows the leak. */
  get masking(): MaskingMode {
    return this.maskingValue;
  }
  set masking(value: MaskingMode | null | undefined) {
    this.setFromProperty('masking', value);
  }

  /** Bounces drawn: 1 is a plain mirror, 2 or more shows mirrors inside mirrors (max {@link MAX_RECURSION}). */
  get recursion(): number {
    return this.recursionValue;
  }
  set recursion(value: number | null | undefined) {
    this.setFromProperty('recursion', value);
  }

  /** Shadow mapping on or off. */
  get shadows(): boolean {
    return this.shadowsValue;
  }
  set shadows(value: boolean | null | undefined) {
    this.setFromProperty('shadows', value);
  }

  /** The shadow map's width and height in texels (a power of two, 128..4096). */
  get shadowMapSize(): number {
    return this.shadowMapSizeValue;
  }
  set shadowMapSize(value: number | null | undefined) {
    this.setFromProperty('shadow-map-size', value);
  }

  /** Stops the animation clock. */
  get paused(): boolean {
    return this.pausedValue;
  }
  set paused(value: boolean | null | undefined) {
    this.setFromProperty('paused', value);
  }

  /** The animation clock in seconds; set it to show an exact moment. */
  get time(): number {
    return this.timeValue;
  }
  set time(value: number | null | undefined) {
    this.setFromProperty('time', value);
  }

  /** [azimuth°, elevation°, distance]. */
  get cameraOrbit(): [number, number, number] {
    return [this.orbit.azimuth, this.orbit.elevation, this.orbit.distance];
  }
  set cameraOrbit(value: readonly number[] | string | null | undefined) {
    this.setFromProperty('camera-orbit', value);
  }

  /** 'transparent' (the default: the page shows through), 'environment' or a CSS colour. */
  get background(): string {
    return this.lookText.background ?? DEFAULT_BACKGROUND;
  }
  set background(value: string | null | undefined) {
    this.setFromProperty('background', value);
  }

  /** Scales the light before tone mapping (default 1). */
  get exposure(): number {
    return this.look.lighting.exposure;
  }
  set exposure(value: number | null | undefined) {
    this.setFromProperty('exposure', value);
  }

  /** Scales the environment's light (default 1). */
  get environmentIntensity(): number {
    return this.look.lighting.environmentIntensity;
  }
  set environmentIntensity(value: number | null | undefined) {
    this.setFromProperty('environment-intensity', value);
  }

  /** The sun's irradiance (default 4). */
  get sunIntensity(): number {
    return this.look.lighting.sunIntensity;
  }
  set sunIntensity(value: number | null | undefined) {
    this.setFromProperty('sun-intensity', value);
  }

  /** The sun's colour as given (a CSS colour; default 'white'). */
  get sunColor(): string {
    return this.lookText['sun-color'] ?? 'white';
  }
  set sunColor(value: string | null | undefined) {
    this.setFromProperty('sun-color', value);
  }

  /** The unit direction towards the sun. */
  get sunDirection(): [number, number, number] {
    return [...this.look.sunDirection];
  }
  set sunDirection(value: readonly number[] | string | null | undefined) {
    this.setFromProperty('sun-direction', value);
  }

  /** How dark the sun's shadows are, 0..1 (default 1). */
  get shadowIntensity(): number {
    return this.look.lighting.shadowIntensity;
  }
  set shadowIntensity(value: number | null | undefined) {
    this.setFromProperty('shadow-intensity', value);
  }

  /** The URL of the environment image in use, or null for the studio (a load in progress or failed leaves it). */
  /** The URL of the glTF model shown instead of the preset (the `src` attribute), or null. */
  get src(): string | null {
    return this.getAttribute('src');
  }
  set src(value: string | null | undefined) {
    if (value === null || value === undefined) this.removeAttribute('src');
    else this.setAttribute('src', String(value));
  }

  /**
   * The loaded `src` model (its parts' materials may be changed; then `requestRender()`), or
   * null while there is none or the first is still loading.
   */
  get model(): GLTFModel | null {
    return this.shownModel;
  }

  get environmentImage(): string | null {
    return this.environmentLight.url;
  }
  set environmentImage(value: string | null | undefined) {
    this.setFromProperty('environment-image', value);
  }

  /** The point the camera orbits and looks at. */
  get cameraTarget(): [number, number, number] {
    return [...this.target];
  }
  set cameraTarget(value: readonly number[] | string | null | undefined) {
    this.setFromProperty('camera-target', value);
  }

  /** Orbit with pointer, touch and keyboard. */
  get cameraControls(): boolean {
    return this.cameraControlsValue;
  }
  set cameraControls(value: boolean | null | undefined) {
    this.setFromProperty('camera-controls', value);
  }

  /** 'teapot' (the built-in scene) or 'none' (an empty stage). */
  get preset(): ScenePreset {
    return this.presetValue;
  }
  set preset(value: ScenePreset | null | undefined) {
    this.setFromProperty('preset', value);
  }

  /** The text alternative of the rendered image. */
  get alt(): string {
    return this.altValue;
  }
  set alt(value: string | null | undefined) {
    this.setFromProperty('alt', value);
  }

  /** The last frame's costs: draw calls, reflection passes, culled mirrors and objects. */
  get stats(): Readonly<FrameStats> | null {
    return this.renderer ? { ...this.lastStats } : null;
  }

  /**
   * Diagnostics of the WebGL2 context that every element on the page shares (null before the
   * first element connected, or without WebGL2): tests count GPU objects with it.
   */
  static debug(): PlanarMirrorDebugInfo | null {
    const shared = SharedContext.peek();
    if (!shared) return null;
    const resources = shared.device.resources;
    return {
      gl: shared.device.gl,
      created: resources.created,
      deleted: resources.deleted,
      live: resources.live,
      meshes: shared.meshCount,
      elements: PlanarMirrorElement.connectedCount,
      sharedObjects: shared.sharedObjectCount,
    };
  }

  private static connectedCount = 0;

  /** Every mirror drawn: the element's own first (unless plane="none"), then the `<mirror-surface>` children and script-added ones. */
  get mirrors(): readonly Mirror[] {
    return this.mirrorList;
  }

  /**
   * Adds a mirror from script; returns the handle to change it (`handle.set({ ... })`) and to
   * pass to {@link removeMirror}. Each option takes its typed value or its attribute's text.
   *
   * @throws PlanarMirrorError naming the option and the value, when one is invalid (nothing is added)
   */
  addMirror(options: MirrorOptions = {}): Mirror {
    const mirror = new Mirror();
    applyMirrorOptions(mirror, resolveMirrorOptions(options, 'addMirror'));
    this.mirrorList = [...this.mirrorList, mirror];
    this.requestRender();
    return mirror;
  }

  /**
   * Removes a mirror that {@link addMirror} added. The element's own mirror (its attributes)
   * and a `<mirror-surface>` child's (remove the child) are not script's to remove: asking
   * warns and fires `error` (type 'scene'), and the mirror stays. An unknown handle is ignored.
   */
  removeMirror(mirror: Mirror): void {
    if (mirror === this.firstMirror || [...this.childMirrors.values()].includes(mirror)) {
      const owner = mirror === this.firstMirror ? OWN_MIRROR : CHILD_MIRROR;
      reportError(this, { type: 'scene', message: `removeMirror: this is ${owner}` });
      return;
    }
    if (!this.mirrorList.includes(mirror)) return;
    this.mirrorList = this.mirrorList.filter((m) => m !== mirror);
    this.requestRender();
  }

  /**
   * Draws `count` frames now, the clock advancing `step` seconds before each (unless paused):
   * for offline rendering, soak tests and benchmarks, without waiting for animation frames.
   *
   * @throws PlanarMirrorError, before drawing anything, when `count` is not a whole number from
   *   0 to {@link MAX_DRAW_FRAMES} or `step` is not a finite number ≥ 0 (see draw-frames.ts)
   */
  drawFrames(count: number, step = 1 / 60): void {
    checkDrawFrames(count, step, this.timeValue);
    for (let i = 0; i < count; i++) {
      if (!this.pausedValue) this.timeValue += step;
      this.drawFrame();
    }
  }

  /** Draws a frame now and returns it as a data URL (for screenshots and tests). */
  toDataURL(type = 'image/png'): string {
    this.drawFrame();
    return this.canvas?.toDataURL(type) ?? '';
  }

  /** Asks for a frame (after changing scene objects from script). */
  requestRender(): void {
    if (this.frameHandle === 0 && this.isConnected && this.renderer) {
      this.frameHandle = requestAnimationFrame(this.onAnimationFrame);
    }
  }

  // ---- Attributes ----

  override attributeChangedCallback(name: string, old: string | null, value: string | null): void {
    if (isMirrorAttribute(name) || isLookAttribute(name) || (ELEMENT_ATTRIBUTES as readonly string[]).includes(name)) {
      // Applied even when the text is unchanged: a property set since then may have replaced
      // the value without touching the attribute.
      this.applyAttribute(name as MirrorAttribute | ElementAttribute | LookAttribute, value, name);
      return;
    }
    super.attributeChangedCallback(name, old, value);
  }

  private setFromProperty(attribute: MirrorAttribute | ElementAttribute | LookAttribute, value: unknown): void {
    let text: string | null;
    try {
      text = propertyText(attribute, value);
    } catch (error) {
      reportError(this, { type: 'attribute', message: messageOf(error), attribute, value: describeValue(value) });
      return;
    }
    this.applyAttribute(attribute, text, attribute);
  }

  /** Parses and applies a value; a bad one is reported and the last good value kept. */
  private applyAttribute(name: MirrorAttribute | ElementAttribute | LookAttribute, text: string | null, label: string): void {
    try {
      if (isLookAttribute(name)) {
        applyLookAttribute(this.look, name, text);
        this.lookText[name] = text;
      } else if (name === 'plane' && text !== null && text.trim().toLowerCase() === 'none') this.setOwnMirror(false);
      else if (isMirrorAttribute(name)) {
        applyMirrorAttribute(this.firstMirror, name, text);
        if (name === 'plane') this.setOwnMirror(true);
      } else this.applyElementAttribute(name, text);
    } catch (error) {
      reportError(this, { type: 'attribute', message: messageOf(error), attribute: label, value: text ?? '' });
      return;
    }
    this.requestRender();
  }

  private applyElementAttribute(name: ElementAttribute, text: string | null): void {
    const present = text !== null;
    switch (name) {
      case 'masking':
        this.maskingValue = present ? parseChoice(text, 'masking', MASKING_MODES) : 'stencil';
        return;
      case 'recursion': {
        const value = present ? parseInteger(text, 'recursion', 1, Number.MAX_SAFE_INTEGER) : 1;
        if (value > MAX_RECURSION) {
          reportError(this, {
            type: 'attribute',
            message: `recursion is clamped to ${MAX_RECURSION}: each level redraws the scene per visible mirror, and the stencil counts levels`,
            attribute: 'recursion',
            value: text ?? '',
          });
        }
        this.recursionValue = Math.min(value, MAX_RECURSION);
        return;
      }
      case 'shadows':
        this.shadowsValue = present ? parseSwitch(text, 'shadows') : true;
        return;
      case 'shadow-map-size':
        this.shadowMapSizeValue = present ? parseShadowMapSize(text, 'shadow-map-size') : DEFAULT_SHADOW_MAP_SIZE;
        return;
      case 'paused':
        this.pausedValue = present ? parseSwitch(text, 'paused') : false;
        if (!this.pausedValue) this.lastFrameTime = null;
        return;
      case 'time':
        this.timeValue = present ? parseNumberInRange(text, 'time', 0, MAX_TIME) : 0;
        return;
      case 'camera-orbit': {
        if (present) {
          const [azimuth, elevation, distance] = parseCameraOrbit(text, 'camera-orbit');
          Object.assign(this.orbit, { azimuth, elevation, distance });
        } else {
          Object.assign(this.orbit, this.defaultOrbit);
        }
        return;
      }
      case 'camera-target': {
        const target = present ? parseVector3(text, 'camera-target') : this.defaultTarget;
        this.target.splice(0, 3, ...target);
        return;
      }
      case 'camera-controls':
        this.cameraControlsValue = present ? parseSwitch(text, 'camera-controls') : false;
        this.updateControls();
        return;
      case 'preset':
        this.presetValue = present ? parseChoice(text, 'preset', PRESETS) : 'teapot';
        this.applyPreset();
        return;
      case 'alt':
        this.altValue = text ?? 'A 3D scene with a mirror';
        this.requestUpdate();
        return;
      case 'environment-image':
        this.environmentLight.set(text);
        return;
      case 'src':
        this.modelSource.set(text);
        // While the first model loads, the stage shows no preset.
        this.applyPreset();
        return;
    }
  }

  // ---- Lifecycle ----

  override connectedCallback(): void {
    super.connectedCallback();
    this.observeChildren();
    this.modelSource.connected();
    if (typeof matchMedia === 'function') {
      this.motionQuery = matchMedia('(prefers-reduced-motion: reduce)');
      this.reducedMotion = this.motionQuery.matches;
      this.motionQuery.addEventListener('change', this.onMotionPreference);
      this.watchPixelRatio();
    }
    if (this.canvas) this.start();
  }

  override disconnectedCallback(): void {
    super.disconnectedCallback();
    this.modelSource.abort();
    this.stop();
    this.mutationObserver?.disconnect();
    this.mutationObserver = null;
    this.motionQuery?.removeEventListener('change', this.onMotionPreference);
    this.motionQuery = null;
    this.ratioQuery?.removeEventListener('change', this.onPixelRatioChange);
    this.ratioQuery = null;
  }

  private watchPixelRatio(): void {
    this.ratioQuery?.removeEventListener('change', this.onPixelRatioChange);
    this.ratioQuery = matchMedia(`(resolution: ${window.devicePixelRatio || 1}dppx)`);
    this.ratioQuery.addEventListener('change', this.onPixelRatioChange);
  }

  private readonly onPixelRatioChange = (): void => {
    this.watchPixelRatio();
    this.requestRender();
  };

  protected override render(): unknown {
    return html`<canvas part="canvas" role="img" aria-label=${this.altValue} ?hidden=${this.failed}></canvas>
      <div class="fallback" ?hidden=${!this.failed}><slot></slot></div>`;
  }

  protected override firstUpdated(changed: PropertyValues): void {
    super.firstUpdated(changed);
    this.canvas = this.renderRoot.querySelector('canvas');
    if (this.isConnected) this.start();
  }

  /** Creates the GL resources and starts observing size, visibility and children. */
  private start(): void {
    if (!this.canvas || this.renderer || this.failed) return;
    try {
      const shared = SharedContext.acquire();
      this.output ??= this.canvas.getContext('2d');
      if (!this.output) throw new PlanarMirrorError('the canvas has no 2D context to show frames in');
      this.shared = shared;
      shared.add(this);
      PlanarMirrorElement.connectedCount++;
      if (shared.lost) {
        // Lost before this element came: it is told now, and drawn if the context comes back.
        reportError(this, { type: 'context-lost', message: CONTEXT_LOST_MESSAGE });
      } else {
        this.renderer = new Renderer(shared.device.gl, this.scene);
        this.environmentLight.renew();
      }
    } catch (error) {
      this.failed = error instanceof WebGLUnavailableError;
      reportError(this, {
        type: error instanceof WebGLUnavailableError ? 'webgl-unavailable' : 'render',
        message: messageOf(error),
      });
      this.requestUpdate();
      return;
    }
    this.resizeObserver = new ResizeObserver(this.onResize);
    this.resizeObserver.observe(this);
    if (typeof IntersectionObserver === 'function') {
      this.intersectionObserver = new IntersectionObserver(this.onIntersection);
      this.intersectionObserver.observe(this);
    }
    this.updateControls();
    const rect = this.getBoundingClientRect();
    this.cssWidth = rect.width;
    this.cssHeight = rect.height;
    this.requestRender();
  }

  /** Stops the frame loop and frees every GPU resource (the element may be connected again). */
  private stop(): void {
    if (this.frameHandle) cancelAnimationFrame(this.frameHandle);
    this.frameHandle = 0;
    this.lastFrameTime = null;
    this.resizeObserver?.disconnect();
    this.resizeObserver = null;
    this.intersectionObserver?.disconnect();
    this.intersectionObserver = null;
    this.controls?.dispose();
    this.controls = null;
    // The shared context stays (other elements, a reconnect); what this element made on it
    // goes, at once or, when a draw() removed the element mid-frame, as that frame ends.
    if (this.renderer) {
      if (!this.drawing) this.renderer.dispose();
      this.renderer = null;
    }
    if (this.shared) {
      if (!this.drawing) this.shared.remove(this);
      this.shared = null;
      PlanarMirrorElement.connectedCount--;
    }
  }

  private isAnimating(): boolean {
    return !this.pausedValue && !this.reducedMotion && this.visibleOnScreen;
  }

  private readonly onAnimationFrame = (now: number): void => {
    this.frameHandle = 0;
    if (this.isAnimating()) {
      if (this.lastFrameTime !== null) this.timeValue += Math.min(0.1, (now - this.lastFrameTime) / 1000);
      this.lastFrameTime = now;
    } else {
      this.lastFrameTime = null;
    }
    this.drawFrame();
    if (this.isAnimating()) this.requestRender();
  };

  /** Brings the renderer up to date with the element and draws one frame. */
  private drawFrame(): void {
    const renderer = this.renderer;
    const canvas = this.canvas;
    const shared = this.shared;
    const output = this.output;
    if (!renderer || !canvas || !shared || !output || shared.lost) return;
    // Nothing to show in a zero-size (or display: none) box; the ResizeObserver wakes us.
    if (this.cssWidth <= 0 || this.cssHeight <= 0) return;
    const ratio = Math.min(MAX_PIXEL_RATIO, window.devicePixelRatio || 1);
    const width = Math.max(1, Math.round(this.cssWidth * ratio));
    const height = Math.max(1, Math.round(this.cssHeight * ratio));
    if (canvas.width !== width) canvas.width = width;
    if (canvas.height !== height) canvas.height = height;
    shared.reserve(width, height);
    renderer.setSize(width, height);
    const settings = renderer.settings;
    settings.masking = this.maskingValue;
    settings.recursion = this.recursionValue;
    settings.shadows = this.shadowsValue;
    settings.shadowMapSize = this.shadowMapSizeValue;
    copyLook(renderer, this.look);
    this.environmentLight.apply(shared.device);
    const camera = renderer.camera;
    camera.azimuth = this.orbit.azimuth;
    camera.elevation = this.orbit.elevation;
    camera.distance = this.orbit.distance;
    camera.target[0] = this.target[0];
    camera.target[1] = this.target[1];
    camera.target[2] = this.target[2];
    renderer.mirrors = this.mirrorList;
    this.guard.update(this.scene, this.timeValue);
    // An update() may have removed the element: stop() freed the renderer, draw nothing on it.
    if (this.renderer !== renderer) return;
    this.drawing = true;
    const drawn = this.guard.render(renderer);
    this.drawing = false;
    if (this.renderer !== renderer) {
      // A draw() removed the element; stop() left the frame's GPU objects to be freed here.
      renderer.dispose();
      if (this.shared !== shared) shared.remove(this);
      return;
    }
    if (!drawn) return;
    copyStats(this.lastStats, renderer.stats);
    // The frame lies in the shared canvas's bottom-left corner (GL's origin); 'copy' replaces
    // the previous frame, alpha included.
    output.globalCompositeOperation = 'copy';
    output.drawImage(shared.canvas, 0, shared.canvas.height - height, width, height, 0, 0, width, height);
    // A model on its way is what the page waits for: its first frame is the one announced.
    if (!this.loaded && !this.modelSource.pending) {
      this.loaded = true;
      this.dispatchEvent(new Event('load'));
    }
  }

  private readonly onResize = (entries: ResizeObserverEntry[]): void => {
    const box = entries[entries.length - 1].contentRect;
    if (box.width === this.cssWidth && box.height === this.cssHeight) return;
    this.cssWidth = box.width;
    this.cssHeight = box.height;
    this.requestRender();
  };

  private readonly onIntersection = (entries: IntersectionObserverEntry[]): void => {
    this.visibleOnScreen = entries[entries.length - 1].isIntersecting;
    this.requestRender();
  };

  private readonly onMotionPreference = (event: MediaQueryListEvent): void => {
    this.reducedMotion = event.matches;
    this.requestRender();
  };

  /**
   * The shared context was lost (called by {@link SharedContext}); the last frame stays shown.
   * @internal
   */
  contextLost(): void {
    if (this.frameHandle) cancelAnimationFrame(this.frameHandle);
    this.frameHandle = 0;
    // GPU objects are gone with the context; the renderer forgets them (deleting on a lost
    // context does nothing) and a new one is made on restore.
    this.renderer?.dispose();
    this.renderer = null;
    reportError(this, { type: 'context-lost', message: CONTEXT_LOST_MESSAGE });
  }

  /**
   * The shared context is back with a new device (called by {@link SharedContext}).
   * @internal
   */
  contextRestored(): void {
    if (!this.shared || this.renderer) return;
    try {
      this.renderer = new Renderer(this.shared.device.gl, this.scene);
      this.environmentLight.renew();
    } catch (error) {
      reportError(this, { type: 'render', message: messageOf(error) });
      return;
    }
    this.dispatchEvent(new Event('context-restored'));
    this.requestRender();
  }

  private updateControls(): void {
    const wanted = this.cameraControlsValue && this.isConnected;
    if (wanted && !this.controls) {
      this.controls = new CameraControls(this, this.orbit, this.onControlsChange);
      if (!this.hasAttribute('tabindex')) this.tabIndex = 0;
    } else if (!wanted && this.controls) {
      this.controls.dispose();
      this.controls = null;
      if (this.getAttribute('tabindex') === '0') this.removeAttribute('tabindex');
    }
  }

  private readonly onControlsChange = (): void => {
    this.requestRender();
    this.dispatchEvent(new Event('camera-change'));
  };

  private applyPreset(): void {
    for (const object of this.presetObjects) this.scene.remove(object);
    this.scene.remove(this.presetFloor);
    // A `src` model replaces the preset; while the first one loads, the stage stays empty.
    const showsModel = this.shownModel !== null;
    if (!showsModel && (this.presetValue !== 'teapot' || this.modelSource.pending)) return;
    if (!showsModel) for (const object of this.presetObjects) this.scene.add(object);
    // Without its floor mirror the teapot (or the model) stands on an opaque floor, drawn before it.
    if (!this.hasOwnMirror) this.scene.add(this.presetFloor);
  }

  /**
   * Puts a loaded `src` model on the stage in place of the preset (or of the model before), or
   * takes it away (null): it stands on the floor mirror, centred, and unless the page set them,
   * the camera distance and target frame it and the mirror's size is three times its footprint.
   */
  private showModel(model: GLTFModel | null): void {
    if (this.shownModel) this.scene.remove(this.shownModel);
    this.shownModel = model;
    const camera = { distance: DEFAULT_ORBIT.distance, target: [0, 0.5, 0] as [number, number, number] };
    let mirrorSize: string | null = null;
    if (model) {
      const aspect = this.cssWidth > 0 && this.cssHeight > 0 ? this.cssWidth / this.cssHeight : 2;
      const stage = stageModel(model.localBounds, this.floorHeight(), (DEFAULT_FOV_DEGREES * Math.PI) / 180, aspect);
      vec3.copy(model.position, stage.position);
      camera.distance = stage.distance;
      camera.target = stage.target;
      mirrorSize = `${stage.mirrorSize} ${stage.mirrorSize}`;
      this.scene.add(model);
      this.loaded = false;
    }
    this.defaultOrbit.distance = camera.distance;
    this.defaultTarget.splice(0, 3, ...camera.target);
    if (!this.hasAttribute('camera-orbit')) Object.assign(this.orbit, this.defaultOrbit);
    if (!this.hasAttribute('camera-target')) this.target.splice(0, 3, ...this.defaultTarget);
    if (!this.hasAttribute('size')) applyMirrorAttribute(this.firstMirror, 'size', mirrorSize);
    this.applyPreset();
    this.requestRender();
  }

  /** The height a model stands at: the element's own mirror when it is a floor, else y = 0. */
  private floorHeight(): number {
    const [a, b, c, d] = this.firstMirror.plane;
    const length = Math.hypot(a, b, c);
    return this.hasOwnMirror && b > 0.99 * length ? -d / b : 0;
  }

  /** plane="none" takes the element's own mirror out of the list (and lays the preset's floor); a plane puts it back. */
  private setOwnMirror(own: boolean): void {
    if (own === this.hasOwnMirror) return;
    this.hasOwnMirror = own;
    const others = this.mirrorList.filter((m) => m !== this.firstMirror);
    this.mirrorList = own ? [this.firstMirror, ...others] : others;
    this.applyPreset();
  }

  // ---- <mirror-surface> children ----

  private observeChildren(): void {
    this.mutationObserver = new MutationObserver(() => this.collectChildMirrors());
    this.mutationObserver.observe(this, { childList: true });
    this.collectChildMirrors();
  }

  /**
   * Rebuilds the mirror list from the `<mirror-surface>` children (in document order); called
   * by a child when its attributes change.
   * @internal
   */
  collectChildMirrors(): void {
    const scriptMirrors = this.mirrorList.filter((m) => m !== this.firstMirror && ![...this.childMirrors.values()].includes(m));
    const seen = new Map<Element, Mirror>();
    for (const child of Array.from(this.children)) {
      const mirror = (child as { mirror?: unknown }).mirror;
      if (child.localName === 'mirror-surface' && mirror instanceof Mirror) seen.set(child, mirror);
    }
    this.childMirrors.clear();
    for (const [child, mirror] of seen) this.childMirrors.set(child, mirror);
    this.mirrorList = [...(this.hasOwnMirror ? [this.firstMirror] : []), ...seen.values(), ...scriptMirrors];
    this.requestRender();
  }
}

/** The element's background and light into the renderer (no allocation: frame loop). */
function copyLook(renderer: Renderer, look: SceneLook): void {
  const settings = renderer.settings;
  const from = look.lighting;
  const to = settings.lighting;
  for (let i = 0; i < 4; i++) settings.clearColor[i] = look.clearColor[i];
  settings.sky = look.sky;
  for (let i = 0; i < 3; i++) to.sunColor[i] = from.sunColor[i];
  to.sunIntensity = from.sunIntensity;
  to.shadowIntensity = from.shadowIntensity;
  to.environmentIntensity = from.environmentIntensity;
  to.exposure = from.exposure;
  renderer.light.setDirection(look.sunDirection);
}

function copyStats(out: FrameStats, from: Readonly<FrameStats>): void {
  out.drawCalls = from.drawCalls;
  out.triangles = from.triangles;
  out.reflectionPasses = from.reflectionPasses;
  out.mirrorsCulled = from.mirrorsCulled;
  out.objectsCulled = from.objectsCulled;
  out.shadowPasses = from.shadowPasses;
}

declare global {
  interface HTMLElementTagNameMap {
    'planar-mirror': PlanarMirrorElement;
  }
}
