import type { PlanarMirrorElement } from '../src/index';

// The Animation card: the `src` model's animations (animation-name), a Play / Pause button and a
// time slider that scrubs (element.currentTime) and follows the clip while it plays. Two buttons
// load the animated samples with autoplay. Everything goes through the element's public API.

/** The card's inputs (index.html). */
export interface AnimationInputs {
  name: HTMLSelectElement;
  play: HTMLButtonElement;
  time: HTMLInputElement;
  clock: HTMLOutputElement;
}

export class AnimationControls {
  private frame = 0;

  constructor(
    private readonly element: PlanarMirrorElement,
    private readonly inputs: AnimationInputs,
    /** Sets attributes as the attribute controls do (so they and the snippet follow). */
    private readonly setAttributes: (attributes: Record<string, string | null>) => void,
  ) {
    element.addEventListener('load', () => this.refresh());
    element.addEventListener('play', () => this.follow());
    element.addEventListener('pause', () => this.show());
    element.addEventListener('finished', () => this.show());
    inputs.play.addEventListener('click', () => (this.playing ? element.pause() : element.play()));
    inputs.name.addEventListener('change', () => {
      this.setAttributes({ 'animation-name': inputs.name.value });
      this.show();
    });
    // Scrubbing holds the animation where the slider is.
    inputs.time.addEventListener('input', () => {
      if (this.playing) element.pause();
      element.currentTime = Number(inputs.time.value);
      this.show();
    });
    this.refresh();
  }

  /** Loads `src` with autoplay (the sample buttons). */
  load(src: string): void {
    this.setAttributes({ src, autoplay: '', paused: null, 'animation-name': null, preset: null });
  }

  private get playing(): boolean {
    return !this.element.paused;
  }

  /** A model arrived (or went): its animations in the picker. */
  private refresh(): void {
    const names = this.element.availableAnimations;
    const { name, play, time } = this.inputs;
    name.replaceChildren(...names.map((animation) => new Option(animation, animation)));
    const chosen = this.element.getAttribute('animation-name');
    if (chosen !== null && names.includes(chosen)) name.value = chosen;
    for (const input of [name, play, time]) input.disabled = names.length === 0;
    if (this.playing) this.follow();
    else this.show();
  }

  /** The button, the slider and the clock as the element stands. */
  private show(): void {
    const { play, time, clock } = this.inputs;
    const duration = this.element.duration;
    play.textContent = this.playing ? 'Pause' : 'Play';
    time.max = String(duration || 1);
    time.value = String(this.element.currentTime);
    clock.value = `${this.element.currentTime.toFixed(2)} s of ${duration.toFixed(2)} s`;
  }

  /** While it plays, the slider follows the clip (one update an animation frame). */
  private follow(): void {
    cancelAnimationFrame(this.frame);
    const step = () => {
      this.show();
      if (this.playing) this.frame = requestAnimationFrame(step);
    };
    step();
  }
}
