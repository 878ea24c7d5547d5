import { MAX_CAMERA_DISTANCE } from '../limits.js';
import type { OrbitCamera } from '../render/orbit-camera.js';
import type { OrbitLimits } from './attribute-value-types.js';

/** The orbit the camera takes: degrees, degrees, units. */
export interface Orbit {
  azimuth: number;
  elevation: number;
  distance: number;
}

/** Where the camera is with no `camera-orbit` and no model framed. */
export const DEFAULT_ORBIT: Readonly<Orbit> = Object.freeze({ azimuth: 30, elevation: 25, distance: 9 });
/** What it looks at with no `camera-target` and no model framed. */
export const DEFAULT_TARGET: readonly [number, number, number] = Object.freeze([0, 0.5, 0]);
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
  /** interpolation-decay, in milliseconds (the attribute table gives it its default). */
  decay!: number;
  autoRotate!: boolean;
  /** The user holds the camera (a drag): auto-rotate waits. */
  held = false;
  /** What removing camera-orbit / camera-target restores: the defaults, or a model's framing. */
  private readonly defaultOrbit: Orbit = { ...DEFAULT_ORBIT };
  private readonly defaultTarget: [number, number, number] = [...DEFAULT_TARGET];
  /** The orbit the page set (null: the default), and whether it set the target. */
  private orbitGiven = false;
  private targetGiven = false;
  private readonly limitTexts: Record<'min' | 'max', string> = { min: '', max: '' };

  /** camera-orbit: jumps there (null: the default, or the model's framing). */
  setOrbit(orbit: readonly [number, number, number] | null): void {
    this.orbitGiven = orbit !== null;
    this.jump(orbit === null ? this.defaultOrbit : { azimuth: orbit[0], elevation: orbit[1], distance: orbit[2] });
  }

  /** camera-target (null: the default, or the model's framing). */
  setTarget(target: readonly number[] | null): void {
    this.targetGiven = target !== null;
    this.target.splice(0, 3, ...(target ?? this.defaultTarget));
  }

  /** The goal, as camera-orbit reads: [azimuth, elevation, distance]. */
  orbit(): [number, number, number] {
    return [this.goal.azimuth, this.goal.elevation, this.goal.distance];
  }

  /** min-camera-orbit / max-camera-orbit: each entry a number or `auto` (null). */
  setLimits(which: 'min' | 'max', limits: OrbitLimits): void {
    const auto = which === 'min' ? AUTO_MIN : AUTO_MAX;
    const out = which === 'min' ? this.min : this.max;
    for (let i = 0; i < 3; i++) out[i] = limits.values[i] ?? auto[i];
    this.limitTexts[which] = limits.text;
  }

  /** The limits as given. */
  limitsText(which: 'min' | 'max'): string {
    return this.limitTexts[which];
  }

  /**
   * A model's framing becomes the default distance and target (null: the scene's defaults);
   * they are taken now unless the page set its own camera-orbit or camera-target.
   */
  frame(distance: number | null, target: readonly number[] | null): void {
    this.defaultOrbit.distance = distance ?? DEFAULT_ORBIT.distance;
    this.defaultTarget.splice(0, 3, ...(target ?? DEFAULT_TARGET));
    if (!this.orbitGiven) this.jump(this.defaultOrbit);
    if (!this.targetGiven) this.target.splice(0, 3, ...this.defaultTarget);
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

  private jump(orbit: Readonly<Orbit>): void {
    Object.assign(this.goal, orbit);
    Object.assign(this.shown, orbit);
  }
}

function clamp(value: number, min: number, max: number): number {
  return Math.max(min, Math.min(max, value));
}
