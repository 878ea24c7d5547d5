import { MAX_RECURSION } from '../src/index';

// One entry per attribute of <planar-mirror>: the widget that edits it and how it reads back.
// `fallback` is the attribute's default, shown when the attribute is absent.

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

/** A checkbox. `defaultOn` switches (shadows) are written as "off" when unchecked; the others are boolean attributes. */
export interface SwitchSpec extends BaseSpec {
  kind: 'switch';
  defaultOn: boolean;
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

export const CONTROL_GROUPS: readonly { title: string; specs: readonly ControlSpec[] }[] = Object.freeze([
  {
    title: 'Mirror',
    specs: [
      { kind: 'text', attribute: 'plane', label: 'plane', hint: 'a b c d: a·x + b·y + c·z + d = 0, normal to the reflecting side; none: no floor mirror', fallback: '0 1 0 0', placeholder: 'a b c d' },
      { kind: 'select', attribute: 'shape', label: 'shape', hint: 'the outline: the size rectangle, its inscribed ellipse, or the points polygon', options: ['rectangle', 'ellipse', 'polygon'], fallback: 'rectangle' },
      { kind: 'text', attribute: 'points', label: 'points', hint: 'polygon corners x y, x y, … in the mirror’s frame (or drag them in the view)', fallback: '', placeholder: 'the size rectangle' },
      { kind: 'text', attribute: 'size', label: 'size', hint: 'width height of the mirror quad', fallback: '8 8', placeholder: 'w h' },
      { kind: 'text', attribute: 'up', label: 'up', hint: 'the quad’s up edge (empty: +Y, or −Z for floors)', fallback: '', placeholder: 'default' },
      { kind: 'text', attribute: 'center', label: 'center', hint: 'x y z the quad is centred on, projected onto the plane (empty: nearest the origin)', fallback: '', placeholder: 'default' },
      { kind: 'range', attribute: 'alpha', label: 'alpha', hint: 'surface opacity: 0 perfect mirror, 1 opaque', min: 0, max: 1, step: 0.01, fallback: 0.4 },
      { kind: 'select', attribute: 'clipping', label: 'clipping', hint: 'keeping what is behind the mirror out of it', options: ['oblique', 'discard', 'none'], fallback: 'oblique' },
      { kind: 'switch', attribute: 'fresnel', label: 'fresnel', hint: 'more opaque towards grazing angles', defaultOn: false },
    ],
  },
  {
    title: 'Rendering',
    specs: [
      { kind: 'select', attribute: 'masking', label: 'masking', hint: 'stencil keeps reflections inside their mirror', options: ['stencil', 'none'], fallback: 'stencil' },
      { kind: 'range', attribute: 'recursion', label: 'recursion', hint: 'mirrors seen in mirrors, levels deep', min: 1, max: MAX_RECURSION, step: 1, fallback: 1 },
      { kind: 'switch', attribute: 'shadows', label: 'shadows', hint: 'shadow mapping', defaultOn: true },
      { kind: 'select', attribute: 'shadow-map-size', label: 'shadow-map-size', hint: 'shadow map texels per side', options: ['128', '256', '512', '1024', '2048', '4096'], fallback: '1024' },
      { kind: 'select', attribute: 'preset', label: 'preset', hint: 'the built-in teapot, or an empty stage', options: ['teapot', 'none'], fallback: 'teapot' },
      { kind: 'select', attribute: 'src', label: 'src', hint: 'a glTF model instead of the preset (or drop your own .glb onto the scene)', options: ['', 'models/vase.glb', 'models/textured-box.glb', 'models/hierarchy.glb', 'models/vertex-colors.glb', 'models/alpha-mask.glb', 'models/textured-box-draco.glb', 'models/external/textured-box.gltf'], fallback: '' },
    ],
  },
  {
    title: 'Light and background',
    specs: [
      { kind: 'text', attribute: 'background', label: 'background', hint: 'transparent (the page shows through), environment, or a CSS colour', fallback: 'transparent', placeholder: 'transparent' },
      { kind: 'range', attribute: 'exposure', label: 'exposure', hint: 'scales the light before tone mapping', min: 0, max: 4, step: 0.05, fallback: 1 },
      { kind: 'range', attribute: 'environment-intensity', label: 'environment-intensity', hint: 'the studio’s light and reflections', min: 0, max: 4, step: 0.05, fallback: 1 },
      { kind: 'select', attribute: 'environment-image', label: 'environment-image', hint: 'an equirectangular .hdr, PNG or JPEG as the light (empty: the built-in studio); or drop your own file onto the scene', options: ['', 'environments/softbox.hdr', 'environments/sunset.hdr'], fallback: '' },
      { kind: 'range', attribute: 'sun-intensity', label: 'sun-intensity', hint: 'the sun, which casts the shadows', min: 0, max: 20, step: 0.1, fallback: 4 },
      { kind: 'text', attribute: 'sun-color', label: 'sun-color', hint: 'any CSS colour', fallback: 'white', placeholder: 'white' },
      { kind: 'text', attribute: 'sun-direction', label: 'sun-direction', hint: 'x y z towards the sun', fallback: '3 8 4', placeholder: 'x y z' },
      { kind: 'range', attribute: 'shadow-intensity', label: 'shadow-intensity', hint: '0 no shadows .. 1 full', min: 0, max: 1, step: 0.01, fallback: 1 },
    ],
  },
  {
    title: 'Animation and camera',
    specs: [
      { kind: 'switch', attribute: 'paused', label: 'paused', hint: 'stop the clock', defaultOn: false },
      { kind: 'range', attribute: 'time', label: 'time', hint: 'the clock in seconds (runs on unless paused)', min: 0, max: 60, step: 0.1, fallback: 0 },
      { kind: 'orbit', attribute: 'camera-orbit', label: 'camera-orbit', hint: 'azimuth° elevation° distance', fallback: [30, 25, 9] },
      { kind: 'text', attribute: 'camera-target', label: 'camera-target', hint: 'x y z the camera looks at', fallback: '0 0.5 0', placeholder: 'x y z' },
      { kind: 'switch', attribute: 'camera-controls', label: 'camera-controls', hint: 'drag, wheel, arrow keys, +/-', defaultOn: false },
      { kind: 'text', attribute: 'alt', label: 'alt', hint: 'text alternative for assistive technology', fallback: 'A 3D scene with a mirror', placeholder: 'describe the image' },
    ],
  },
]);
