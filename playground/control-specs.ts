import { MAX_RECURSION } from '../src/core';
import { defaultText, specOf } from '../src/element/attribute-spec';
import { ATTRIBUTE_DOCS } from '../src/element/attribute-docs';
import { PLANAR_MIRROR_ATTRIBUTE_SPECS } from '../src/element/attribute-table';

// One widget per attribute of <planar-mirror>. The name, the hint, the default (`fallback`,
// shown when the attribute is absent), the words of a choice and whether it is a boolean come
// from the element's attribute table (src/element/attribute-table.ts); only what a widget
// needs beyond it is written here: a slider's range, a picker's sample files, a placeholder.

interface BaseSpec {
  attribute: string;
  label: string;
  /** One short line under the label. */
  hint: string;
}

export interface RangeSpec extends BaseSpec {
  kind: 'range';
  min: number;
  max: number;
  step: number;
  fallback: number;
}

export interface SelectSpec extends BaseSpec {
  kind: 'select';
  options: readonly string[];
  fallback: string;
}

/** A checkbox for an HTML boolean attribute: checked is present. */
export interface SwitchSpec extends BaseSpec {
  kind: 'switch';
}

export interface TextSpec extends BaseSpec {
  kind: 'text';
  /** Shown in the field when the attribute is absent ('' leaves the field empty). */
  fallback: string;
  /** Shown in an empty field. */
  placeholder: string;
}

/** camera-orbit: three sliders written as one attribute, "azimuth elevation distance". */
export interface OrbitSpec extends BaseSpec {
  kind: 'orbit';
  fallback: readonly [number, number, number];
}

export type ControlSpec = RangeSpec | SelectSpec | SwitchSpec | TextSpec | OrbitSpec;

export const ORBIT_RANGES = Object.freeze([
  { label: 'azimuth°', min: 0, max: 360, step: 1 },
  { label: 'elevation°', min: -89, max: 89, step: 1 },
  { label: 'distance', min: 1, max: 40, step: 0.1 },
] as const);

/** What a widget adds to its attribute's row: a slider's range, a picker's files, a placeholder, a hint of its own. */
interface Extra {
  range?: readonly [min: number, max: number, step: number];
  options?: readonly string[];
  placeholder?: string;
  hint?: string;
}

/** The widget for `attribute`, made from its row of the table and `extra`. */
function control(attribute: string, extra: Extra = {}): ControlSpec {
  const spec = specOf(PLANAR_MIRROR_ATTRIBUTE_SPECS, attribute);
  const base = { attribute, label: attribute, hint: extra.hint ?? ATTRIBUTE_DOCS[attribute].summary };
  const fallback = defaultText(spec) ?? '';
  if (extra.range) return { ...base, kind: 'range', min: extra.range[0], max: extra.range[1], step: extra.range[2], fallback: parseFloat(fallback) };
  if (extra.options || spec.type.kind === 'choice') return { ...base, kind: 'select', options: extra.options ?? spec.type.choices ?? [], fallback };
  if (spec.type.kind === 'boolean') return { ...base, kind: 'switch' };
  if (attribute === 'camera-orbit') {
    const [azimuth, elevation, distance] = fallback.split(' ').map(Number);
    return { ...base, kind: 'orbit', fallback: [azimuth, elevation, distance] };
  }
  return { ...base, kind: 'text', fallback, placeholder: extra.placeholder ?? (fallback || 'default') };
}

const MODELS = ['', 'models/vase.glb', 'models/materials.glb', 'models/walker.glb', 'models/morph-shape.glb', 'models/textured-box.glb', 'models/hierarchy.glb', 'models/box-grid-instanced.glb', 'models/vertex-colors.glb', 'models/alpha-mask.glb', 'models/textured-box-draco.glb', 'models/textured-box-ktx2.glb', 'models/textured-box-etc1s.glb', 'models/textured-box-webp.glb', 'models/variants-box.glb', 'models/lights.glb', 'models/external/textured-box.gltf'];

export const CONTROL_GROUPS: readonly { title: string; specs: readonly ControlSpec[] }[] = Object.freeze([
  {
    title: 'Mirror',
    specs: [
      control('plane', { placeholder: 'a b c d' }),
      control('shape'),
      control('points', { placeholder: 'the size rectangle', hint: 'polygon corners x y, x y, … in the mirror’s frame (or drag them in the view)' }),
      control('size', { placeholder: 'w h' }),
      control('up'),
      control('center'),
      control('alpha', { range: [0, 1, 0.01] }),
      control('clipping'),
      control('fresnel'),
      control('roughness', { range: [0, 1, 0.01] }),
    ],
  },
  {
    title: 'Rendering',
    specs: [
      control('masking'),
      control('recursion', { range: [1, MAX_RECURSION, 1] }),
      control('disable-shadows'),
      control('shadow-map-size', { options: ['128', '256', '512', '1024', '2048', '4096'] }),
      control('antialias', { options: ['auto', 'off', '2', '4', '8'], hint: 'multisampling: auto is 4 samples on a GPU, none on a software rasterizer' }),
      control('preset'),
      control('src', { options: MODELS, hint: 'a glTF model on the floor mirror (the playground opens on the vase); empty: the preset, the teapot (or drop your own .glb onto the scene)' }),
      control('floor'),
      control('variant-name', { placeholder: 'its own materials', hint: "one of the src model's material variants (KHR_materials_variants)" }),
    ],
  },
  {
    title: 'Light and background',
    specs: [
      control('background'),
      control('exposure', { range: [0, 4, 0.05] }),
      control('environment-intensity', { range: [0, 4, 0.05] }),
      control('environment-rotation', { range: [-180, 180, 1] }),
      control('environment-image', { options: ['', 'neutral', 'environments/softbox.hdr', 'environments/sunset.hdr'], hint: 'an equirectangular .hdr, PNG or JPEG as the light (empty or neutral: the built-in studio); or drop your own file onto the scene' }),
      control('skybox-image', { options: ['', 'environments/sunset.hdr', 'environments/softbox.hdr'], hint: 'an equirectangular image as the sky behind the scene (empty: the light\'s, with background="environment")' }),
      control('skybox-height', { range: [0, 5, 0.05], hint: 'projects the sky onto the ground from this height, metres (0: the sky at infinity); try it with skybox-image' }),
      control('sun-intensity', { range: [0, 20, 0.1] }),
      control('sun-color'),
      control('sun-direction', { placeholder: 'x y z' }),
      control('shadow-intensity', { range: [0, 1, 0.01] }),
      control('model-lights'),
      control('shadow-softness', { range: [0, 1, 0.01] }),
      control('tone-mapping'),
    ],
  },
  {
    title: 'Animation and camera',
    specs: [
      control('paused'),
      control('time', { range: [0, 60, 0.1] }),
      control('autoplay'),
      control('animation-name', { placeholder: 'the first' }),
      control('animation-crossfade-duration', { range: [0, 2000, 50] }),
      control('camera-orbit'),
      control('camera-target', { placeholder: 'x y z' }),
      control('field-of-view', { range: [10, 90, 1] }),
      control('camera-controls'),
      control('disable-zoom'),
      control('auto-rotate'),
      control('auto-rotate-delay', { range: [0, 5000, 100] }),
      control('rotation-per-second', { range: [-180, 180, 1] }),
      control('orbit-sensitivity', { range: [0, 4, 0.1] }),
      control('interaction-prompt'),
      control('interpolation-decay', { range: [0, 500, 10] }),
      control('alt', { placeholder: 'describe the image' }),
    ],
  },
]);
