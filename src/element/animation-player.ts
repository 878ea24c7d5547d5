import type { AnimationClip } from '../animation/animation-clip.js';
import { Playback } from '../animation/playback.js';
import { PlanarMirrorError } from '../errors.js';
import type { GLTFModel } from '../loaders/gltf/gltf-model.js';
import { quoteText } from '../text/quote-text.js';
import { describeValue } from '../text/value-text.js';
import type { FrameLoop } from './frame-loop.js';
import { reportError } from './report-error.js';

/** How `play()` plays the animation (model-viewer's options). */
export interface PlayAnimationOptions {
  /** How many times it plays before `finished` (a whole number from 1; Infinity, the default: for ever). */
  repetitions?: number;
  /** Every second repetition runs backwards. Default false. */
  pingpong?: boolean;
}

/** What a `loop` event carries in its `detail`. */
export interface PlanarMirrorLoopDetail {
  /** How many repetitions have begun anew since `play()` (1 at the first loop). */
  count: number;
}

/** What the player needs of its element. */
export interface AnimationHost extends HTMLElement {
  requestRender(): void;
}

/** An animation fading out as the next one comes in (animation-crossfade-duration). */
interface Fade {
  readonly from: AnimationClip;
  readonly playback: Playback;
  /** Clock seconds it has been fading, and how long it fades. */
  done: number;
  readonly length: number;
}

/**
 * The `src` model's animation, as model-viewer plays one: `animation-name` (default the first),
 * `autoplay`, `animation-crossfade-duration`; `play()`, `pause()`, `currentTime`, `timeScale`,
 * `duration`, `availableAnimations`. Its time advances with the element's clock (the `time`
 * attribute, `drawFrames`), never with the wall clock, so a time gives one pose however it was
 * reached. Until it first plays or is scrubbed, the model stands in its rest pose.
 */
export class AnimationPlayer {
  /** `animation-name`: null for the model's first animation. */
  name: string | null = null;
  autoplay = false;
  /** `animation-crossfade-duration` in milliseconds. */
  crossfadeMs = 300;
  playing = false;
  private scale = 1;
  private model: GLTFModel | null = null;
  private clip: AnimationClip | null = null;
  private playback = new Playback(0);
  private fade: Fade | null = null;
  /** The model shows the clip's pose (it played or was scrubbed); false: its rest pose. */
  private posing = false;
  /** The clock at the last update, or when play began (null: the next update starts from its clock). */
  private lastClock: number | null = null;
  /** What the model was last posed at, so a frame that changes nothing poses nothing. */
  private posedTime = NaN;
  private posedFade = NaN;
  private posedClip: AnimationClip | null = null;
  private loopCount = 0;

  constructor(
    private readonly host: AnimationHost,
    private readonly loop: FrameLoop,
  ) {}

  /** The names of the model's animations, in the file's order ([] without a model). */
  get availableAnimations(): string[] {
    return this.model ? this.model.animations.map((clip) => clip.name) : [];
  }

  /** The chosen animation's length in seconds (0 without one). */
  get duration(): number {
    return this.clip?.duration ?? 0;
  }

  /** Whether the model has an animation to play. */
  get hasAnimation(): boolean {
    return this.clip !== null;
  }

  /** The time in the chosen animation the model shows, in seconds. */
  get currentTime(): number {
    return this.clip ? this.playback.localTime() : 0;
  }

  /**
   * Scrubs: shows the animation at `seconds` (clamped to its duration), playing on from there if it plays.
   *
   * @throws PlanarMirrorError for a value that is not a finite number of 0 or more
   */
  set currentTime(seconds: number) {
    if (typeof seconds !== 'number' || !Number.isFinite(seconds) || seconds < 0) {
      throw new PlanarMirrorError(`currentTime ${describeValue(seconds)} must be a finite number of seconds, 0 or more`);
    }
    if (!this.clip) return;
    this.playback.seek(seconds);
    this.loopCount = 0;
    this.fade = null;
    this.posing = true;
    this.host.requestRender();
  }

  get timeScale(): number {
    return this.scale;
  }

  /**
   * The animation's speed against the clock (negative: backwards; 0 holds it).
   *
   * @throws PlanarMirrorError for a value that is not a finite number
   */
  set timeScale(scale: number) {
    if (typeof scale !== 'number' || !Number.isFinite(scale)) throw new PlanarMirrorError(`timeScale ${describeValue(scale)} must be a finite number`);
    this.scale = scale;
  }

  /**
   * Plays the chosen animation: from where it stands, or, with options or once finished, from
   * its start. Starts the element's clock (clears `paused`). Fires `play`.
   *
   * @throws PlanarMirrorError for options that are not a whole number of repetitions from 1 (or Infinity) and a boolean pingpong
   */
  play(options?: PlayAnimationOptions): void {
    const repetitions = options?.repetitions ?? Infinity;
    const pingpong = options?.pingpong ?? false;
    if (typeof repetitions !== 'number' || !(repetitions === Infinity || (Number.isInteger(repetitions) && repetitions >= 1))) {
      throw new PlanarMirrorError(`play: repetitions ${describeValue(repetitions)} must be a whole number from 1, or Infinity`);
    }
    if (typeof pingpong !== 'boolean') throw new PlanarMirrorError(`play: pingpong ${describeValue(pingpong)} must be true or false`);
    if (options !== undefined || this.playback.finished) this.restart(repetitions, pingpong);
    this.playing = this.clip !== null;
    this.posing ||= this.playing;
    // It plays from the clock as it stands now: the next frame advances it by the clock's step.
    this.lastClock = this.loop.time;
    this.loop.setPaused(false);
    this.host.dispatchEvent(new Event('play'));
    this.host.requestRender();
  }

  /** Stops the animation where it stands and the element's clock (sets `paused`). Fires `pause`. */
  pause(): void {
    this.playing = false;
    this.loop.setPaused(true);
    this.host.dispatchEvent(new Event('pause'));
  }

  /** `autoplay`: turned on, the animation plays (the clock as it is); turned off, nothing stops. */
  setAutoplay(autoplay: boolean): void {
    this.autoplay = autoplay;
    if (autoplay && this.clip && !this.playing) this.startPlaying();
  }

  /**
   * `animation-name` (null: the first). A name the model lacks is reported and the animation
   * shown stays; while playing, the new one fades in over `animation-crossfade-duration`.
   */
  setName(name: string | null): void {
    this.name = name;
    if (!this.model) return;
    const clip = this.find(name);
    if (clip === null || clip === this.clip) return;
    const length = this.crossfadeMs / 1000;
    this.fade = this.playing && this.clip && length > 0 ? { from: this.clip, playback: this.playback, done: 0, length } : null;
    this.clip = clip;
    this.playback = new Playback(clip.duration, this.playback.repetitions, this.playback.pingpong);
    this.loopCount = 0;
    this.host.requestRender();
  }

  /** A model is shown (null: none): its animation chosen by name, played if `autoplay`, else its rest pose. */
  setModel(model: GLTFModel | null): void {
    this.model = model;
    this.playing = false;
    this.posing = false;
    this.fade = null;
    this.posedClip = null;
    this.posedTime = NaN;
    this.clip = model && model.animations.length > 0 ? (this.find(this.name) ?? model.animations[0]) : null;
    this.playback = new Playback(this.clip?.duration ?? 0);
    this.loopCount = 0;
    if (this.autoplay && this.clip) this.startPlaying();
  }

  /**
   * Advances to the element's clock `clock` (seconds) and poses the model; called before each
   * frame is drawn. Fires `loop` and `finished` as the repetitions pass.
   */
  update(clock: number): void {
    const model = this.model;
    const clip = this.clip;
    if (!model || !clip) return;
    const seconds = this.lastClock === null ? 0 : clock - this.lastClock;
    this.lastClock = clock;
    if (this.playing && seconds !== 0) {
      const step = this.playback.advance(seconds * this.scale);
      const { loops, finished } = step;
      if (this.fade) this.fade.playback.advance(seconds * this.scale);
      for (let i = 0; i < loops; i++) this.host.dispatchEvent(new CustomEvent<PlanarMirrorLoopDetail>('loop', { detail: { count: ++this.loopCount } }));
      if (finished) {
        this.playing = false;
        this.host.dispatchEvent(new Event('finished'));
      }
    }
    const fade = this.fade;
    if (fade) {
      fade.done += Math.abs(seconds);
      if (fade.done >= fade.length) this.fade = null;
    }
    if (!this.posing) {
      if (this.posedClip !== null || Number.isNaN(this.posedTime)) model.pose(null);
      this.posedClip = null;
      this.posedTime = 0;
      return;
    }
    const time = this.playback.localTime();
    const amount = this.fade ? this.fade.done / this.fade.length : 1;
    if (clip === this.posedClip && time === this.posedTime && amount === this.posedFade) return;
    if (this.fade) model.crossfade(this.fade.from, this.fade.playback.localTime(), clip, time, amount);
    else model.pose(clip, time);
    this.posedClip = clip;
    this.posedTime = time;
    this.posedFade = amount;
  }

  private startPlaying(): void {
    this.playing = true;
    this.posing = true;
    this.lastClock = this.loop.time;
    this.host.dispatchEvent(new Event('play'));
    this.host.requestRender();
  }

  private restart(repetitions: number, pingpong: boolean): void {
    this.playback = new Playback(this.clip?.duration ?? 0, repetitions, pingpong);
    this.loopCount = 0;
    this.fade = null;
  }

  /** The clip named `name` (null: the first); a name the model lacks is reported, and null returned. */
  private find(name: string | null): AnimationClip | null {
    const model = this.model!;
    if (name === null) return model.animations[0] ?? null;
    const clip = model.animation(name);
    if (clip === null) {
      const names = model.animations.map((a) => quoteText(a.name)).join(', ');
      reportError(this.host, {
        type: 'attribute',
        attribute: 'animation-name',
        value: name,
        message: `the model has no animation of that name (${model.animations.length ? `it has ${names}` : 'it has none'}); the animation shown stays`,
      });
    }
    return clip;
  }
}
