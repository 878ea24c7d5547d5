// model-viewer's attributes that <planar-mirror> does not support, each with the reason: a
// page moved over from <model-viewer> keeps them in its markup, and each warns once per element
// when set, naming it, instead of being silently ignored (the README's migration guide lists them).

const AR = 'augmented reality is not supported: the element draws its mirrors on the page, and an AR session would show the camera feed with no floor to reflect in';

/** Each attribute, and why it is not supported. */
export const UNSUPPORTED_ATTRIBUTES: Readonly<Record<string, string>> = Object.freeze({
  'ar': AR,
  'ar-modes': AR,
  'ar-scale': AR,
  'ar-placement': AR,
  'ar-usdz-max-texture-size': AR,
  'ios-src': AR,
  'xr-environment': AR,
  'orientation': 'the model is stood on the floor mirror as it is authored; turn it from script (element.model.rotation) instead',
  'scale': 'the model is framed at its own size; scale it from script (element.model.scale) instead',
  'interaction-prompt-style': 'there is one prompt style (a hand that sways; your own in the interaction-prompt slot)',
  'with-credentials': 'models and images are fetched without credentials (same-origin or CORS)',
});

/** The attributes of {@link UNSUPPORTED_ATTRIBUTES}, for observedAttributes. */
export const UNSUPPORTED_NAMES: readonly string[] = Object.freeze(Object.keys(UNSUPPORTED_ATTRIBUTES));

/** Warns once per element for each unsupported attribute set on it. */
export class UnsupportedAttributes {
  private readonly warned = new Set<string>();

  constructor(private readonly tag: string) {}

  /** Whether `name` is one of them (then it was warned of, the first time it is set). */
  changed(name: string, value: string | null): boolean {
    const reason = UNSUPPORTED_ATTRIBUTES[name];
    if (reason === undefined) return false;
    if (value !== null && !this.warned.has(name)) {
      this.warned.add(name);
      console.warn(`<${this.tag}> ${name}: not supported (a model-viewer attribute): ${reason}`);
    }
    return true;
  }
}
