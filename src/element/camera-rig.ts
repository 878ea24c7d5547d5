import { MAX_CAMERA_DISTANCE } from '../limits.js';
import { DEFAULT_FOV_DEGREES, type OrbitCamera } from '../render/orbit-camera.js';
import type { LengthValue } from '../text/css-units.js';
import { MAX_ELEVATION, type CameraOrbitValue, type CameraTargetValue, type OrbitLimits } from './camera-value-types.js';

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
const AUTO_MIN: readonly number[] = [-Infinity, -MAX_ELEVATION, 0.5];
const AUTO_MAX: readonly number[] = [Infinity, MAX_ELEVATION, MAX_CAMERA_DISTANCE];
/** The vertical field of view with field-of-view="auto", degrees. */
export const DEFAULT_FIELD_OF_VIEW = DEFAULT_FOV_DEGREES;
/** min-field-of-view="auto": model-viewer's 25° (or the field of view, when that is narrower). */
const AUTO_MIN_FIELD_OF_VIEW = 25;
/** Closer than this (degrees, or units of distance) the eased camera has arrived. */
const SETTLED = 1e-3;

/** What moved the camera last (camera-change's `source`, as model-viewer's). */
export type CameraChangeSource = 'user-interaction' | 'none' | 'automatic';

/**
 * The camera's orbit, target and field of view: the goal (what `camera-orbit` and the controls
 * set, and what the properties read) and what is drawn, which eases towards the goal when the
 * controls or `auto-rotate` moved it (`interpolation-decay`; at once with reduced motion). The
 * attributes jump: a page that sets `camera-orbit` gets that view in the next frame. The controls
 * stay within `min-camera-orbit` / `max-camera-orbit` and zoom by distance, then by field of view
 * (`min-field-of-view` / `max-field-of-view`) once the distance is at its limit, as model-viewer
 * does. model-viewer's `auto` and `%` are resolved against the framing (a model's, or the scene's
 * defaults) here, again whenever the framing changes.
 */
export class CameraRig {
  readonly goal: Orbit = { ...DEFAULT_ORBIT };
  readonly shown: Orbit = { ...DEFAULT_ORBIT };
  readonly target: [number, number, number] = [...DEFAULT_TARGET];
  readonly min: number[] = [...AUTO_MIN];
  readonly max: number[] = [...AUTO_MAX];
  /** The field of view the goal has (zoomed) and the one drawn, degrees. */
  goalFov = DEFAULT_FIELD_OF_VIEW;
  shownFov = DEFAULT_FIELD_OF_VIEW;
  /** interpolation-decay, in milliseconds (the attribute table gives it its default). */
  decay!: number;
  autoRotate!: boolean;
  /** auto-rotate's speed, degrees per second (rotation-per-second), and its wait after an interaction, ms. */
  rotationPerSecond!: number;
  autoRotateDelay!: number;
  /** orbit-sensitivity: how far a drag or an arrow key turns the camera, times the usual. */
  orbitSensitivity!: number;
  /** The user holds the camera (a drag): auto-rotate waits. */
  held = false;
  /** A change not yet announced with camera-change (null: none). */
  private change: CameraChangeSource | null = null;
  /** Seconds since the user last moved the camera (auto-rotate-delay counts them). */
  private idle = 0;
  /** What removing camera-orbit / camera-target restores: the defaults, or a model's framing. */
  private readonly defaultOrbit: Orbit = { ...DEFAULT_ORBIT };
  private readonly defaultTarget: [number, number, number] = [...DEFAULT_TARGET];
  /** What the page set (null: the default, or the model's framing). */
  private givenOrbit: CameraOrbitValue | null = null;
  private givenTarget: CameraTargetValue | null = null;
  private fieldOfView = DEFAULT_FIELD_OF_VIEW;
  private givenMinFov: number | null = null;
  private givenMaxFov: number | null = null;
  private readonly limits: Record<'min' | 'max', OrbitLimits | null> = { min: null, max: null };

  /** camera-orbit: jumps there (null: the default, or the model's framing). */
  setOrbit(orbit: CameraOrbitValue | null): void {
    this.givenOrbit = orbit;
    this.jump(this.resolvedOrbit());
    this.changed('none');
  }

  /** camera-target (null: the default, or the model's framing); `auto` entries are the framing's. */
  setTarget(target: CameraTargetValue | null): void {
    this.givenTarget = target;
    this.resolveTarget();
    this.changed('none');
  }

  /** field-of-view in degrees (null: auto); min/max-field-of-view bound the zoom (null: auto). */
  setFieldOfView(which: 'fov' | 'min' | 'max', degrees: number | null): void {
    if (which === 'fov') this.fieldOfView = degrees ?? DEFAULT_FIELD_OF_VIEW;
    else if (which === 'min') this.givenMinFov = degrees;
    else this.givenMaxFov = degrees;
    this.goalFov = this.shownFov = clamp(this.fieldOfView, this.minFov, this.maxFov);
    this.changed('none');
  }

  /** min-field-of-view / max-field-of-view as given, degrees (null: auto). */
  fovLimit(which: 'min' | 'max'): number | null {
    return which === 'min' ? this.givenMinFov : this.givenMaxFov;
  }

  /** The field of view the page asked for (or auto's), degrees: what a model is framed with. */
  get framingFov(): number {
    return this.fieldOfView;
  }

  private get minFov(): number {
    return Math.min(this.givenMinFov ?? AUTO_MIN_FIELD_OF_VIEW, this.fieldOfView);
  }

  private get maxFov(): number {
    return Math.max(this.givenMaxFov ?? this.fieldOfView, this.fieldOfView);
  }

  /** The goal, as camera-orbit reads: [azimuth, elevation, distance]. */
  orbit(): [number, number, number] {
    return [this.goal.azimuth, this.goal.elevation, this.goal.distance];
  }

  /** The distance the scene (or the model) is framed at: the default orbit's. */
  get framedDistance(): number {
    return this.defaultOrbit.distance;
  }

  /** min-camera-orbit / max-camera-orbit: each entry a bound or `auto`. */
  setLimits(which: 'min' | 'max', limits: OrbitLimits): void {
    this.limits[which] = limits;
    this.resolveLimits();
  }

  /** The limits as given. */
  limitsText(which: 'min' | 'max'): string {
    return this.limits[which]?.text ?? '';
  }

  /**
   * A model's framing becomes the default distance and target (null: the scene's defaults);
   * they are taken now unless the page set its own camera-orbit or camera-target (its `auto`
   * entries and percentages are resolved against the new framing).
   */
  frame(distance: number | null, target: readonly number[] | null): void {
    this.defaultOrbit.distance = distance ?? DEFAULT_ORBIT.distance;
    this.defaultTarget.splice(0, 3, ...(target ?? DEFAULT_TARGET));
    this.resolveLimits();
    const given = this.givenOrbit;
    if (!given || given.azimuth === null || given.elevation === null || given.distance === null || given.distance.relative) this.jump(this.resolvedOrbit());
    this.resolveTarget();
    this.changed('none');
  }

  /** Turns the goal by these degrees (the controls), within the limits. */
  rotate(azimuthDegrees: number, elevationDegrees: number): void {
    const goal = this.goal;
    goal.azimuth = clamp(goal.azimuth + azimuthDegrees, this.min[0], this.max[0]);
    // Unlimited azimuth wraps, so the number stays small however long one drags.
    if (this.min[0] === -Infinity && this.max[0] === Infinity) goal.azimuth = ((goal.azimuth % 360) + 360) % 360;
    goal.elevation = clamp(goal.elevation + elevationDegrees, this.min[1], this.max[1]);
  }

  /**
   * Zooms by `factor` (below 1: in): a field of view zoomed away from field-of-view comes back
   * first, then the distance moves within its limits, and what is left narrows or widens the
   * field of view within min/max-field-of-view.
   */
  zoom(factor: number): void {
    let rest = factor;
    const base = this.fieldOfView;
    if ((rest > 1 && this.goalFov < base) || (rest < 1 && this.goalFov > base)) {
      const next = rest > 1 ? Math.min(base, this.goalFov * rest) : Math.max(base, this.goalFov * rest);
      rest /= next / this.goalFov;
      this.goalFov = next;
    }
    const wanted = this.goal.distance * rest;
    this.goal.distance = clamp(wanted, this.min[2], this.max[2]);
    rest = wanted / this.goal.distance;
    if (rest !== 1) this.goalFov = clamp(this.goalFov * rest, this.minFov, this.maxFov);
  }

  /** The user moved the camera (the controls announce it themselves): auto-rotate waits again. */
  interacted(): void {
    this.idle = 0;
  }

  /** The change not yet announced, taken (null: none): the element fires camera-change with it. */
  takeChange(): CameraChangeSource | null {
    const change = this.change;
    this.change = null;
    return change;
  }

  /**
   * Advances `seconds`: auto-rotation (after auto-rotate-delay without interaction), then the
   * drawn orbit eased towards the goal. Returns true while the camera still moves or waits to
   * turn (the frame loop draws on). No allocation: frame loop.
   */
  step(seconds: number, reducedMotion: boolean): boolean {
    const rotating = this.autoRotate && !reducedMotion && !this.held;
    if (this.held) this.idle = 0;
    else this.idle += seconds;
    if (rotating && seconds > 0 && this.idle * 1000 >= this.autoRotateDelay) {
      this.rotate(this.rotationPerSecond * seconds, 0);
      this.changed('automatic');
    }
    const goal = this.goal;
    const shown = this.shown;
    // Shortest way round: from 350° to 10° is +20°, not -340°.
    const azimuth = ((((goal.azimuth - shown.azimuth) % 360) + 540) % 360) - 180;
    const elevation = goal.elevation - shown.elevation;
    const distance = goal.distance - shown.distance;
    const fov = this.goalFov - this.shownFov;
    const settled = Math.abs(azimuth) < SETTLED && Math.abs(elevation) < SETTLED && Math.abs(distance) < SETTLED * shown.distance && Math.abs(fov) < SETTLED;
    if (reducedMotion || this.decay === 0 || settled) {
      this.jump(goal);
      return rotating;
    }
    // Exponential decay: after `decay` ms about 63% of the way is covered, whatever the frame rate.
    const k = 1 - Math.exp((-seconds * 1000) / this.decay);
    shown.azimuth += azimuth * k;
    shown.elevation += elevation * k;
    shown.distance += distance * k;
    this.shownFov += fov * k;
    return true;
  }

  /** The drawn orbit, field of view and target into the renderer's camera (no allocation). */
  applyTo(camera: OrbitCamera): void {
    camera.azimuth = this.shown.azimuth;
    camera.elevation = this.shown.elevation;
    camera.distance = this.shown.distance;
    camera.fov = this.shownFov;
    camera.target[0] = this.target[0];
    camera.target[1] = this.target[1];
    camera.target[2] = this.target[2];
  }

  private changed(source: CameraChangeSource): void {
    // A user's move is announced by the controls at once; what else happens in its frame is not news.
    if (this.change !== 'user-interaction') this.change = source;
  }

  /** The given orbit with its `auto` entries and percentages taken from the default (the framing). */
  private resolvedOrbit(): Orbit {
    const given = this.givenOrbit;
    const framed = this.defaultOrbit;
    if (!given) return framed;
    const d = given.distance;
    return {
      azimuth: given.azimuth ?? framed.azimuth,
      elevation: given.elevation ?? framed.elevation,
      distance: d === null ? framed.distance : Math.min(MAX_CAMERA_DISTANCE, d.relative ? d.value * framed.distance : d.value),
    };
  }

  private resolveTarget(): void {
    const given = this.givenTarget;
    for (let i = 0; i < 3; i++) this.target[i] = given?.[i] ?? this.defaultTarget[i];
  }

  /**
   * The limits from both attributes: in model-viewer's form a minimum phi is a maximum elevation
   * (and the other way round), so each side of the elevation takes the tighter of what both say.
   */
  private resolveLimits(): void {
    const { min, max } = this.limits;
    this.min[0] = min?.azimuth ?? AUTO_MIN[0];
    this.max[0] = max?.azimuth ?? AUTO_MAX[0];
    let lower = AUTO_MIN[1];
    let upper = AUTO_MAX[1];
    for (const [limits, isMin] of [[min, true], [max, false]] as const) {
      if (!limits || limits.elevation === null) continue;
      if (isMin !== limits.polar) lower = Math.max(lower, limits.elevation);
      else upper = Math.min(upper, limits.elevation);
    }
    this.min[1] = lower;
    this.max[1] = upper;
    const framed = this.defaultOrbit.distance;
    const distance = (d: LengthValue, auto: number) => (d === null ? auto : Math.min(MAX_CAMERA_DISTANCE, d.relative ? d.value * framed : d.value));
    this.min[2] = distance(min?.distance ?? null, AUTO_MIN[2]);
    this.max[2] = distance(max?.distance ?? null, AUTO_MAX[2]);
  }

  private jump(orbit: Readonly<Orbit>): void {
    Object.assign(this.goal, orbit);
    Object.assign(this.shown, orbit);
    this.shownFov = this.goalFov;
  }
}

function clamp(value: number, min: number, max: number): number {
  return Math.max(min, Math.min(max, value));
}
