import type { MeshObject } from '../src/core';
import type { PlanarMirrorElement } from '../src/index';
import { EXTENSION_FIELDS, extensionNote, linearOf, type ExtensionField } from './material-fields';

// The material of a chosen built-in object (the teapot in the default scene): base colour,
// metalness and roughness, and the glTF material extensions' options (clear coat, sheen, IOR,
// specular, transmission and volume), edited live. Materials are object options, not
// attributes, so the snippet gets a note with the script that sets them.

const DEFAULTS = { color: '#c8a060', metalness: 0, roughness: 0.35 };

export class MaterialControls {
  private color = DEFAULTS.color;
  /** The extension fields' inputs, made from EXTENSION_FIELDS into the card. */
  private readonly extensionInputs = new Map<ExtensionField, HTMLInputElement>();

  constructor(
    private readonly element: PlanarMirrorElement,
    private readonly inputs: { color: HTMLInputElement; metalness: HTMLInputElement; roughness: HTMLInputElement; object: HTMLSelectElement; extensions: HTMLElement },
    private readonly changed: () => void,
  ) {
    for (const field of EXTENSION_FIELDS) {
      const label = document.createElement('label');
      const input = document.createElement('input');
      input.id = `material-${field.key}`;
      input.type = field.kind === 'color' ? 'color' : 'range';
      if (field.kind === 'range') Object.assign(input, { min: String(field.min), max: String(field.max), step: String(field.step) });
      label.append(`${field.label} `, input);
      inputs.extensions.append(label);
      this.extensionInputs.set(field, input);
    }
    for (const input of [inputs.color, inputs.metalness, inputs.roughness, ...this.extensionInputs.values()]) input.addEventListener('input', this.apply);
    // Objects come and go with the demos: the list is made again whenever it is opened.
    inputs.object.addEventListener('focus', () => this.listObjects());
    inputs.object.addEventListener('change', () => this.apply());
    this.reset();
  }

  /** The script that gives the object this material, for the snippet (none while it is the default). */
  get notes(): string[] {
    const { metalness, roughness } = this.values();
    const extensions = EXTENSION_FIELDS.map((field) => extensionNote(field, this.extensionInputs.get(field)!.value)).filter((note) => note !== '');
    if (this.color === DEFAULTS.color && metalness === DEFAULTS.metalness && roughness === DEFAULTS.roughness && extensions.length === 0) return [];
    const index = Math.max(0, this.inputs.object.selectedIndex);
    return [
      `const object = element.scene.objects[${this.inputs.object.value || index}]; object.setColor('${this.color}');` +
        ` object.material.metalness = ${metalness}; object.material.roughness = ${roughness};${extensions.map((note) => ` ${note}`).join('')}`,
    ];
  }

  /** Puts the controls back to the teapot's own material. */
  reset(): void {
    this.inputs.color.value = DEFAULTS.color;
    this.inputs.metalness.value = String(DEFAULTS.metalness);
    this.inputs.roughness.value = String(DEFAULTS.roughness);
    for (const [field, input] of this.extensionInputs) input.value = String(field.initial);
    this.listObjects();
    this.inputs.object.selectedIndex = 0;
    this.apply();
  }

  private values(): { metalness: number; roughness: number } {
    return { metalness: Number(this.inputs.metalness.value), roughness: Number(this.inputs.roughness.value) };
  }

  private readonly apply = (): void => {
    const target = this.target();
    if (!target) return;
    this.color = this.inputs.color.value;
    const { metalness, roughness } = this.values();
    target.setColor(this.color);
    target.material.metalness = metalness;
    target.material.roughness = roughness;
    const material = target.material as unknown as Record<string, unknown>;
    for (const [field, input] of this.extensionInputs) {
      if (field.kind === 'color') (material[field.key] as Float32Array).set(linearOf(input.value));
      else material[field.key] = field.key === 'attenuationDistance' && Number(input.value) >= field.max ? Infinity : Number(input.value);
    }
    this.element.requestRender();
    this.changed();
  };

  /** The scene's built-in objects (they have a material to edit), by their index in the scene. */
  private listObjects(): void {
    const select = this.inputs.object;
    const chosen = select.value;
    select.replaceChildren();
    this.element.scene.objects.forEach((object, i) => {
      if (!('material' in object && 'setColor' in object)) return;
      select.append(new Option(`${i}: ${object.constructor.name}`, String(i)));
    });
    if ([...select.options].some((option) => option.value === chosen)) select.value = chosen;
  }

  /** The chosen built-in object, or the first one. */
  private target(): MeshObject | null {
    const objects = this.element.scene.objects;
    const chosen = objects[Number(this.inputs.object.value)];
    if (chosen && 'material' in chosen && 'setColor' in chosen) return chosen as MeshObject;
    for (const object of objects) {
      if ('material' in object && 'setColor' in object) return object as MeshObject;
    }
    return null;
  }
}
