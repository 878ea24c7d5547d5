import type { PlanarMirrorElement } from '../src/index';

// The Production glTF card (#28): three buttons load the KTX2 box, the lights scene and the
// variants box; a picker chooses the `src` model's material variant (variant-name, listed by
// element.availableVariants). Everything goes through the element's public API.

/** The card's inputs (index.html). */
export interface ProductionInputs {
  ktx2: HTMLButtonElement;
  lights: HTMLButtonElement;
  variants: HTMLButtonElement;
  variant: HTMLSelectElement;
}

/** Loads the samples and keeps the variant picker in step with the model shown. */
export function productionControls(
  element: PlanarMirrorElement,
  inputs: ProductionInputs,
  /** Sets attributes as the attribute controls do (so they and the snippet follow). */
  setAttributes: (attributes: Record<string, string | null>) => void,
  status: (text: string) => void,
): void {
  const load = (src: string, extra: Record<string, string | null> = {}) =>
    setAttributes({ src, preset: null, 'variant-name': null, 'model-lights': null, ...extra });
  inputs.ktx2.addEventListener('click', () => load('models/textured-box-ktx2.glb'));
  // The model's lights show best with the sun and the studio turned down.
  inputs.lights.addEventListener('click', () => load('models/lights.glb', { 'sun-intensity': '0', 'environment-intensity': '0.15', size: '7 7' }));
  inputs.variants.addEventListener('click', () => load('models/variants-box.glb'));
  inputs.variant.addEventListener('change', () => setAttributes({ 'variant-name': inputs.variant.value || null }));
  element.addEventListener('load', () => {
    const names = element.availableVariants;
    inputs.variant.replaceChildren(new Option('its own materials', ''), ...names.map((name) => new Option(name, name)));
    inputs.variant.value = element.getAttribute('variant-name') ?? '';
    inputs.variant.disabled = names.length === 0;
    const model = element.model;
    if (model && (names.length > 0 || model.lights.length > 0)) {
      status(`Model shown: ${names.length} variant(s), ${model.lights.length} light(s); textures take ${element.stats?.textureBytes ?? 0} bytes on the GPU.`);
    }
  });
}
