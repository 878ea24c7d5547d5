import type { GLTFModel } from '../loaders/gltf/gltf-model.js';
import { messageOf } from '../errors.js';
import { reportError } from './report-error.js';

/**
 * `variant-name`: which of the `src` model's material variants (KHR_materials_variants) shows,
 * as model-viewer's attribute of that name. Applied when the name changes and when a model
 * arrives; a name the model lacks is reported (a warning and an `error` event) and the variant
 * shown stays. Switching changes materials only: the next frame shows it.
 */
export class ModelVariants {
  /** `variant-name`: null for each primitive's own material. */
  private wanted: string | null = null;
  private model: GLTFModel | null = null;

  constructor(private readonly host: HTMLElement & { requestRender(): void }) {}

  /** The attribute's value. */
  get name(): string | null {
    return this.wanted;
  }

  /** The names of the model's variants, in the file's order ([] without a model or variants). */
  get available(): string[] {
    return [...(this.model?.variants ?? [])];
  }

  setName(name: string | null): void {
    this.wanted = name;
    this.apply();
  }

  /** A new `src` model (null: none) takes the variant asked for. */
  setModel(model: GLTFModel | null): void {
    this.model = model;
    this.apply();
  }

  private apply(): void {
    const model = this.model;
    const name = this.wanted;
    if (model === null || model.variant === name) return;
    try {
      model.setVariant(name);
    } catch (error) {
      // The model's message lists its variants (gltf-model.ts, in the glTF chunk, not the entry).
      reportError(this.host, { type: 'attribute', attribute: 'variant-name', value: name ?? '', message: `${messageOf(error)}; the variant shown stays` });
      return;
    }
    this.host.requestRender();
  }
}
