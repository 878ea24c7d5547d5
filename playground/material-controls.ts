import type { MeshObject } from '../src/core';
import type { PlanarMirrorElement } from '../src/index';

// The material of the scene's first built-in object (the teapot in the default scene): base
// colour, metalness and roughness, edited live. Materials are object options, not attributes,
// so the snippet gets a note with the script that sets them.

const DEFAULTS = { color: '#c8a060', metalness: 0, roughness: 0.35 };

export class MaterialControls {
  private color = DEFAULTS.color;

  constructor(
    private readonly element: PlanarMirrorElement,
    private readonly inputs: { color: HTMLInputElement; metalness: HTMLInputElement; roughness: HTMLInputElement },
    private readonly changed: () => void,
  ) {
    for (const input of Object.values(inputs)) input.addEventListener('input', this.apply);
    this.reset();
  }

  /** The script that gives the object this material, for the snippet (none while it is the default). */
  get notes(): string[] {
    const { metalness, roughness } = this.values();
    if (this.color === DEFAULTS.color && metalness === DEFAULTS.metalness && roughness === DEFAULTS.roughness) return [];
    return [
      `const teapot = element.scene.objects[0]; teapot.setColor('${this.color}');` +
        ` teapot.material.metalness = ${metalness}; teapot.material.roughness = ${roughness};`,
    ];
  }

  /** Puts the controls back to the teapot's own material. */
  reset(): void {
    this.inputs.color.value = DEFAULTS.color;
    this.inputs.metalness.value = String(DEFAULTS.metalness);
    this.inputs.roughness.value = String(DEFAULTS.roughness);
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
    this.element.requestRender();
    this.changed();
  };

  /** The first built-in object in the scene (it has a material to edit). */
  private target(): MeshObject | null {
    for (const object of this.element.scene.objects) {
      if ('material' in object && 'setColor' in object) return object as MeshObject;
    }
    return null;
  }
}
