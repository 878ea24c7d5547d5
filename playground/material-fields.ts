// The Material card's inputs for the glTF material extensions' options of a built-in object
// (MeshObjectOptions: clearcoat, sheen, ior, specular, transmission, volume), with the values a
// new object has, which leave it on the plain shader.

export interface ExtensionField {
  readonly key: string;
  readonly label: string;
  readonly kind: 'range' | 'color';
  readonly min: number;
  readonly max: number;
  readonly step: number;
  /** The object's default (what reset gives). */
  readonly initial: number | string;
}

const range = (key: string, label: string, min: number, max: number, step: number, initial: number): ExtensionField => ({ key, label, kind: 'range', min, max, step, initial });
const color = (key: string, label: string, initial: string): ExtensionField => ({ key, label, kind: 'color', min: 0, max: 0, step: 0, initial });

/** The slider's top of attenuationDistance stands for Infinity (no absorption). */
export const EXTENSION_FIELDS: readonly ExtensionField[] = [
  range('clearcoat', 'clear coat', 0, 1, 0.01, 0),
  range('clearcoatRoughness', 'coat rough.', 0, 1, 0.01, 0),
  color('sheenColor', 'sheen', '#000000'),
  range('sheenRoughness', 'sheen rough.', 0, 1, 0.01, 0),
  range('ior', 'IOR', 1, 2.5, 0.01, 1.5),
  range('specular', 'specular', 0, 1, 0.01, 1),
  range('transmission', 'transmission', 0, 1, 0.01, 0),
  range('thickness', 'thickness', 0, 2, 0.01, 0),
  color('attenuationColor', 'absorption', '#ffffff'),
  range('attenuationDistance', 'absorb dist.', 0.05, 5, 0.05, 5),
];

/** sRGB '#rrggbb' to linear 0..1 per channel (a material holds linear colours). */
export function linearOf(hex: string): [number, number, number] {
  const channel = (i: number) => {
    const c = parseInt(hex.slice(1 + 2 * i, 3 + 2 * i), 16) / 255;
    return c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4;
  };
  return [channel(0), channel(1), channel(2)];
}

/** The script line that sets `field` to `value` ('' while it is the default). */
export function extensionNote(field: ExtensionField, value: string): string {
  if (field.kind === 'color') return value === field.initial ? '' : `object.material.${field.key}.set([${linearOf(value).map((c) => Math.round(c * 1000) / 1000).join(', ')}]);`;
  if (Number(value) === field.initial) return '';
  if (field.key === 'attenuationDistance' && Number(value) >= field.max) return '';
  return `object.material.${field.key} = ${Number(value)};`;
}
