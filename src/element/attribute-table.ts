import { MIRROR_DEFAULTS } from '../render/mirror-options.js';
import type { AttributeSpec } from './attribute-spec.js';

// Every attribute of <planar-mirror> and <mirror-surface>, once: its name, property, kind and
// default. The element's lit properties and converters, custom-elements.json
// (custom-elements-manifest.config.mjs), the README's table (scripts/attribute-docs.mjs), the
// framework types and the playground's controls are made from these rows and their prose
// (attribute-docs.ts, kept apart so that the element's bundle carries no documentation). This
// module imports only constants: the manifest's build loads it in Node.

/** The attributes that describe a mirror: `<planar-mirror>`'s own first mirror and every `<mirror-surface>`. */
export const MIRROR_ATTRIBUTE_SPECS: readonly AttributeSpec[] = Object.freeze([
  { name: 'plane', property: 'plane', kind: 'list', count: 4, default: MIRROR_DEFAULTS.plane, group: 'mirror' },
  { name: 'size', property: 'size', kind: 'list', count: 2, default: MIRROR_DEFAULTS.size, group: 'mirror' },
  { name: 'alpha', property: 'alpha', kind: 'number', default: MIRROR_DEFAULTS.alpha, group: 'mirror' },
  { name: 'clipping', property: 'clipping', kind: 'choice', choices: ['oblique', 'discard', 'none'], default: MIRROR_DEFAULTS.clipping, group: 'mirror' },
  { name: 'up', property: 'up', kind: 'list', count: 3, default: MIRROR_DEFAULTS.up, group: 'mirror' },
  { name: 'center', property: 'center', kind: 'list', count: 3, default: MIRROR_DEFAULTS.center, group: 'mirror' },
  { name: 'fresnel', property: 'fresnel', kind: 'boolean', default: null, group: 'mirror' },
  { name: 'roughness', property: 'roughness', kind: 'number', default: MIRROR_DEFAULTS.roughness, group: 'mirror' },
  { name: 'shape', property: 'shape', kind: 'choice', choices: ['rectangle', 'ellipse', 'polygon'], default: MIRROR_DEFAULTS.shape, group: 'mirror' },
  { name: 'points', property: 'points', kind: 'points', default: MIRROR_DEFAULTS.points, group: 'mirror' },
]);

/** `<planar-mirror>`'s attributes beyond its mirror's, by group. */
const ELEMENT_ATTRIBUTE_SPECS: readonly AttributeSpec[] = [
  // ---- rendering ----
  { name: 'masking', property: 'masking', kind: 'choice', choices: ['stencil', 'none'], default: 'stencil', group: 'rendering' },
  { name: 'recursion', property: 'recursion', kind: 'number', default: '1', group: 'rendering' },
  { name: 'disable-shadows', property: 'disableShadows', kind: 'boolean', default: null, group: 'rendering' },
  { name: 'shadow-map-size', property: 'shadowMapSize', kind: 'number', default: '1024', group: 'rendering' },
  { name: 'antialias', property: 'antialias', kind: 'text', default: 'auto', group: 'rendering' },
  { name: 'preset', property: 'preset', kind: 'choice', choices: ['teapot', 'none'], default: 'teapot', group: 'rendering' },
  { name: 'src', property: 'src', kind: 'text', default: null, group: 'rendering' },
  // ---- light and background ----
  { name: 'background', property: 'background', kind: 'text', default: 'transparent', group: 'light' },
  { name: 'exposure', property: 'exposure', kind: 'number', default: '1', group: 'light' },
  { name: 'environment-intensity', property: 'environmentIntensity', kind: 'number', default: '1', group: 'light' },
  { name: 'environment-image', property: 'environmentImage', kind: 'text', default: null, group: 'light' },
  { name: 'sun-intensity', property: 'sunIntensity', kind: 'number', default: '4', group: 'light' },
  { name: 'sun-color', property: 'sunColor', kind: 'text', default: 'white', group: 'light' },
  { name: 'sun-direction', property: 'sunDirection', kind: 'list', count: 3, default: '3 8 4', group: 'light' },
  { name: 'shadow-intensity', property: 'shadowIntensity', kind: 'number', default: '1', group: 'light' },
  // ---- animation ----
  { name: 'paused', property: 'paused', kind: 'boolean', default: null, group: 'animation' },
  { name: 'time', property: 'time', kind: 'number', default: '0', group: 'animation' },
  // ---- camera ----
  { name: 'camera-orbit', property: 'cameraOrbit', kind: 'list', count: 3, default: '30 25 9', group: 'camera' },
  { name: 'camera-target', property: 'cameraTarget', kind: 'list', count: 3, default: '0 0.5 0', group: 'camera' },
  { name: 'camera-controls', property: 'cameraControls', kind: 'boolean', default: null, group: 'camera' },
  { name: 'disable-zoom', property: 'disableZoom', kind: 'boolean', default: null, group: 'camera' },
  { name: 'min-camera-orbit', property: 'minCameraOrbit', kind: 'text', default: 'auto auto auto', group: 'camera' },
  { name: 'max-camera-orbit', property: 'maxCameraOrbit', kind: 'text', default: 'auto auto auto', group: 'camera' },
  { name: 'interpolation-decay', property: 'interpolationDecay', kind: 'number', default: '50', group: 'camera' },
  { name: 'auto-rotate', property: 'autoRotate', kind: 'boolean', default: null, group: 'camera' },
  // ---- loading ----
  { name: 'loading', property: 'loading', kind: 'choice', choices: ['auto', 'lazy', 'eager'], default: 'auto', group: 'loading' },
  { name: 'poster', property: 'poster', kind: 'text', default: null, group: 'loading' },
  { name: 'reveal', property: 'reveal', kind: 'choice', choices: ['auto', 'manual'], default: 'auto', group: 'loading' },
  // ---- content ----
  { name: 'alt', property: 'alt', kind: 'text', default: 'A 3D scene with a mirror', group: 'content' },
];

/** Every attribute of `<planar-mirror>`: its first mirror's, then its own. */
export const PLANAR_MIRROR_ATTRIBUTE_SPECS: readonly AttributeSpec[] = Object.freeze([...MIRROR_ATTRIBUTE_SPECS, ...ELEMENT_ATTRIBUTE_SPECS]);
