import { PlanarMirrorError } from '../errors.js';
import { MAX_CAMERA_DISTANCE } from '../limits.js';
import type { OrbitCamera } from '../render/orbit-camera.js';
import { parseCameraOrbit, parseNumberInRange, parseVector3 } from '../text/attribute-parsers.js';
import { quoteText } from '../text/quote-text.js';
import type { AttributeBinding } from './attribute-element.js';

/** The orbit the camera takes: degrees, degrees, units. */
export interface Orbit {
  azimuth: number;
  elevation: number;
  distance: number;
}

const DEFAULT_ORBIT: Readonly<Orbit> = Object.freeze({ azimuth: 30, elevation: 25, distance: 9 });
const DEFAULT_TARGET: readonly [number, number, number] = [0, 0.5, 0];
/** The limits `auto` stands for: azimuth unlimited, the elevation camera-orbit accepts, the nearest zoom. */
const AUTO_MIN: readonly number[] = [-Infinity, -89, 0.5];
const AUTO_MAX: readonly number[] = [Infinity, 89, MAX_CAMERA_DISTANCE];
/** auto-rotate's speed, degrees per second (model-viewer's default). */
const AUTO_ROTATE_DEGREES_PER_SECOND = 30;
/** Closer than this (degrees, or units of distance) the eased camera has arrived. */
const SETTLED = 1e-3;

/**
 * The camera's orbit and target: the goal (what `camera-orbit` and the controls set, and what
 * the properties read) and the orbit drawn, which eases towards the goal when the controls or
 * `auto-rotate` moved it (`interpolation-decay`; at once with reduced motion). The attributes
 * jump: a page that sets `camera-orbit` gets that view in the next frame. The controls stay
 * within `min-camera-orbit` / `max-camera-orbit`.
 */
export class CameraRig {
  readonly goal: Orbit = { ...DEFAULT_ORBIT };
  readonly shown: Orbit = { ...DEFAULT_ORBIT };
  readonly target: [number, number, number] = [...DEFAULT_TARGET];
  readonly min: number[] = [...AUTO_MIN];
  readonly max: number[] = [...AUTO_MAX];
  decay = 50;
  autoRotate = false;
  /** The user holds the camera (a drag): auto-rotate waits. */
  held = false;
  /** What removing camera-orbit / camera-target restores: the defaults, or a model's framing. */
  private readonly defaultOrbit: Orbit = { ...DEFAULT_ORBIT };
  private readonly defaultTarget: [number, number, number] = [...DEFAULT_TARGET];
  private minText = 'auto auto auto';
  private maxText = 'auto auto auto';
  readonly bindings: ReadonlyMap<string, AttributeBinding>;

  constructor() {
    this.bindings = new Map<string, AttributeBinding>([
      ['camera-orbit', { read: () => [this.goal.azimuth, this.goal.elevation, this.goal.distance], apply: (text) => this.setOrbit(text) }],
      ['camera-target', { read: () => [...this.target], apply: (text) => this.target.splice(0, 3, ...(text === null ? this.defaultTarget : parseVector3(text, 'camera-target'))) }],
      ['min-camera-orbit', { read: () => this.minText, apply: (text) => (this.minText = parseLimits(this.min, text, AUTO_MIN, 'min-camera-orbit')) }],
      ['max-camera-orbit', { read: () => this.maxText, apply: (text) => (this.maxText = parseLimits(this.max, text, AUTO_MAX, 'max-camera-orbit')) }],
      ['interpolation-decay', { read: () => this.decay, apply: (text) => (this.decay = text === null ? 50 : parseNumberInRange(text, 'interpolation-decay', 0, 10000)) }],
      ['auto-rotate', { read: () => this.autoRotate, apply: (text) => (this.autoRotate = text !== null) }],
    ]);
  }

  /**
   * A model's framing becomes the default distance and target (null: the scene's defaults);
   * they are taken now unless the page set its own (`orbitGiven`, `targetGiven`).
   */
  frame(distance: number | null, target: readonly number[] | null, orbitGiven: boolean, targetGiven: boolean): void {
    this.defaultOrbit.distance = distance ?? DEFAULT_ORBIT.distance;
    this.defaultTarget.splice(0, 3, ...(target ?? DEFAULT_TARGET));
    if (!orbitGiven) this.jump(this.defaultOrbit);
    if (!targetGiven) this.target.splice(0, 3, ...this.defaultTarget);
  }

  /** Turns the goal by these degrees (the controls), within the limits. */
  rotate(azimuthDegrees: number, elevationDegrees: number): void {
    const goal = this.goal;
    goal.azimuth = clamp(goal.azimuth + azimuthDegrees, this.min[0], this.max[0]);
    // Unlimited azimuth wraps, so the number stays small however long one drags.
    if (this.min[0] === -Infinity && this.max[0] === Infinity) goal.azimuth = ((goal.azimuth % 360) + 360) % 360;
    goal.elevation = clamp(goal.elevation + elevationDegrees, this.min[1], this.max[1]);
  }

  /** Multiplies the goal's distance (the controls), within the limits. */
  zoom(factor: number): void {
    this.goal.distance = clamp(this.goal.distance * factor, this.min[2], this.max[2]);
  }

  /**
   * Advances `seconds`: auto-rotation, then the drawn orbit eased towards the goal. Returns
   * true while the camera still moves (the frame loop draws on). No allocation: frame loop.
   */
  step(seconds: number, reducedMotion: boolean): boolean {
    const rotating = this.autoRotate && !reducedMotion && !this.held;
    if (rotating && seconds > 0) this.rotate(AUTO_ROTATE_DEGREES_PER_SECOND * seconds, 0);
    const goal = this.goal;
    const shown = this.shown;
    // Shortest way round: from 350° to 10° is +20°, not -340°.
    const azimuth = ((((goal.azimuth - shown.azimuth) % 360) + 540) % 360) - 180;
    const elevation = goal.elevation - shown.elevation;
    const distance = goal.distance - shown.distance;
    const settled = Math.abs(azimuth) < SETTLED && Math.abs(elevation) < SETTLED && Math.abs(distance) < SETTLED * shown.distance;
    if (reducedMotion || this.decay === 0 || settled) {
      this.jump(goal);
      return rotating;
    }
    // Exponential decay: after `decay` ms about 63% of the way is covered, whatever the frame rate.
    const k = 1 - Math.exp((-seconds * 1000) / this.decay);
    shown.azimuth += azimuth * k;
    shown.elevation += elevation * k;
    shown.distance += distance * k;
    return true;
  }

  /** The drawn orbit and the target into the renderer's camera (no allocation). */
  applyTo(camera: OrbitCamera): void {
    camera.azimuth = this.shown.azimuth;
    camera.elevation = this.shown.elevation;
    camera.distance = this.shown.distance;
    camera.target[0] = this.target[0];
    camera.target[1] = this.target[1];
    camera.target[2] = this.target[2];
  }

  private setOrbit(text: string | null): void {
    if (text === null) {
      this.jump(this.defaultOrbit);
      return;
    }
    const [azimuth, elevation, distance] = parseCameraOrbit(text, 'camera-orbit');
    this.jump({ azimuth, elevation, distance });
  }

  private jump(orbit: Readonly<Orbit>): void {
    Object.assign(this.goal, orbit);
    Object.assign(this.shown, orbit);
  }
}

function clamp(value: number, min: number, max: number): number {
  return Math.max(min, Math.min(max, value));
}

/**
 * Orbit limits "azimuth elevation distance", each a number or `auto` (its entry of `auto`),
 * into `out`; returns the text as given (what the property reads), or the default's.
 *
 * @throws PlanarMirrorError naming the attribute and the value, before changing `out`
 */
export function parseLimits(out: number[], text: string | null, auto: readonly number[], attribute: string): string {
  if (text === null) {
    out.splice(0, 3, ...auto);
    return 'auto auto auto';
  }
  const words = text.trim().split(/[\s,]+/);
  if (words.length !== 3) throw new PlanarMirrorError(`${attribute} ${quoteText(text)} must be three values, azimuth elevation distance, each a number or auto`);
  const values = words.map((word, i) => (word.toLowerCase() === 'auto' ? auto[i] : parseNumberInRange(word, attribute, i === 1 ? -89 : i === 2 ? 0.01 : -Infinity, i === 1 ? 89 : i === 2 ? MAX_CAMERA_DISTANCE : Infinity)));
  out.splice(0, 3, ...values);
  return text;
}
