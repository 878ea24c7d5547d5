import { html, type ReactiveController, type ReactiveControllerHost, type TemplateResult } from 'lit';

/** interaction-prompt's values (model-viewer's): shown after the delay, only once focused, or never. */
export type InteractionPromptMode = 'auto' | 'when-focused' | 'none';
export const INTERACTION_PROMPTS: readonly InteractionPromptMode[] = ['auto', 'when-focused', 'none'];

/**
 * `interaction-prompt` and `interaction-prompt-threshold`: with `camera-controls`, a prompt
 * (the `interaction-prompt` slot, or a hand that sways from side to side; it stands still under
 * reduced motion) appears over the scene once the delay has passed since the element joined the page
 * (`auto`) or was focused (`when-focused`) without the user moving the camera; the first move
 * (a `camera-change` from the user) hides it for good. `none` never shows it. Unlike
 * model-viewer's, the camera itself does not sway with the prompt.
 */
export class InteractionPrompt implements ReactiveController {
  mode: InteractionPromptMode = 'auto';
  /** interaction-prompt-threshold, ms (the attribute table gives the default). */
  delay = 3000;
  /** The prompt is on screen now. */
  shown = false;
  private interacted = false;
  private timer: ReturnType<typeof setTimeout> | 0 = 0;

  constructor(
    private readonly host: ReactiveControllerHost & HTMLElement,
    /** Whether the controls are on (camera-controls). */
    private readonly controlsOn: () => boolean,
  ) {
    host.addController(this);
  }

  setMode(mode: InteractionPromptMode): void {
    this.mode = mode;
    this.restart();
  }

  setDelay(delay: number): void {
    this.delay = delay;
    this.restart();
  }

  /** camera-controls turned on or off. */
  controlsChanged(): void {
    this.restart();
  }

  hostConnected(): void {
    this.host.addEventListener('camera-change', this.onCameraChange);
    this.host.addEventListener('focus', this.onFocus);
    this.restart();
  }

  hostDisconnected(): void {
    this.host.removeEventListener('camera-change', this.onCameraChange);
    this.host.removeEventListener('focus', this.onFocus);
    this.hide();
  }

  /** The prompt's markup: the page's own in the slot, else a hand. */
  template(): TemplateResult {
    return html`<div class="interaction-prompt" part="interaction-prompt" aria-hidden="true" ?hidden=${!this.shown}>
      <slot name="interaction-prompt"><svg viewBox="0 0 24 24" width="48" height="48"><path fill="currentColor" d="M9 11.2V6.5a1.5 1.5 0 0 1 3 0v4.2l4.3.9c1 .2 1.7 1.1 1.7 2.1V18a4 4 0 0 1-4 4h-2.3a4 4 0 0 1-3.2-1.6l-3-4a1.5 1.5 0 0 1 2.3-1.9L9 16z"/></svg></slot>
    </div>`;
  }

  /** Starts waiting again (a changed setting): shown after the delay unless the user moved the camera. */
  private restart(): void {
    this.hide();
    if (this.mode === 'auto' && this.host.isConnected) this.wait();
  }

  private wait(): void {
    if (this.interacted || !this.controlsOn() || this.mode === 'none') return;
    this.timer = setTimeout(this.show, this.delay);
  }

  private readonly show = (): void => {
    this.timer = 0;
    if (this.interacted || !this.controlsOn()) return;
    this.shown = true;
    this.host.requestUpdate();
  };

  private hide(): void {
    clearTimeout(this.timer);
    this.timer = 0;
    if (!this.shown) return;
    this.shown = false;
    this.host.requestUpdate();
  }

  private readonly onFocus = (): void => {
    if (this.mode === 'when-focused' && !this.shown && this.timer === 0) this.wait();
  };

  private readonly onCameraChange = (event: Event): void => {
    if ((event as CustomEvent<{ source: string }>).detail?.source !== 'user-interaction') return;
    this.interacted = true;
    this.hide();
  };
}
