import { DEFAULT_SHADOW_MAP_SIZE } from '../gl/shadow-target.js';
import { DEFAULT_SUN_POSITION } from '../render/directional-light.js';
import { MASKING_MODES, MAX_RECURSION } from '../render/renderer.js';
import { defaultLighting } from '../scene/lighting.js';
import { antialiasType } from './antialias.js';
import { propertyName, type AnyAttributeSpec, type AttributeGroup, type AttributeSpec } from './attribute-spec.js';
import { backgroundType, directionType, shadowMapSizeType } from './attribute-value-types.js';
import { cameraOrbitType, cameraTargetType, FIELD_OF_VIEW_RANGE, orbitLimitsType } from './camera-value-types.js';
import { booleanType, choiceType, colorType, nameType, numberType, textType, urlType, type ValueType } from './attribute-types.js';
import { DEFAULT_FIELD_OF_VIEW, DEFAULT_ORBIT, DEFAULT_TARGET } from './camera-rig.js';
import { INTERACTION_PROMPTS } from './interaction-prompt.js';
import { angleType, lengthType } from './single-term-type.js';
import { MAX_CAMERA_DISTANCE } from '../limits.js';
import { TONE_MAPPINGS } from '../math/tone-mapping.js';
import { MAX_TIME } from './draw-frames.js';
import type { ElementParts } from './element-parts.js';
import { LOADING_MODES, REVEAL_MODES } from './loading-gate.js';
import { MIRROR_ATTRIBUTE_SPECS, PLANE_TYPE } from './mirror-attribute-table.js';
import { FLOOR_MODES, PRESETS } from './scene-stage.js';

// Every attribute of <planar-mirror>, once: its name, property, value type (parser and range),
// typed default and the part it reaches. The element applies each row the one generic way
// (attribute-element.ts: `set(parts, text === null ? default : parse(text))`) and reads it back
// with `get`; lit's observed attributes, custom-elements.json (custom-elements-manifest.config.mjs),
// the README's table and the generated property types (scripts/attribute-docs.mjs), the
// framework types and the playground's controls are made from these rows and their prose
// (attribute-docs.ts, kept apart so that the element's bundle carries no documentation).

const LIGHTING = defaultLighting();
/** `model-lights`: the `src` model's own lights used or not. */
const MODEL_LIGHTS = ['on', 'off'] as const;
/** field-of-view and its limits: an angle (30deg, 0.5rad, or degrees) or auto. */
const FIELD_OF_VIEW = angleType(FIELD_OF_VIEW_RANGE[0], FIELD_OF_VIEW_RANGE[1], true);
/** environment-rotation's bound, in degrees: a page that turns the light on and on need not wrap it. */
const MAX_ROTATION = 1e6;

/** A row whose part takes its typed value (`set` gets null only where `fallback` is null: unset). */
function row<T>(name: string, group: AttributeGroup, type: ValueType<T>, fallback: T | null, set: (parts: ElementParts, value: T) => void, get: (parts: ElementParts) => unknown): AttributeSpec<ElementParts, T> {
  return { name, property: propertyName(name), group, type, default: fallback, set: set as AttributeSpec<ElementParts, T>['set'], get };
}

/** The element's own mirror: the mirror rows, on its first mirror; `plane` also takes `none` (no mirror of its own). */
const OWN_MIRROR: readonly AnyAttributeSpec<ElementParts>[] = MIRROR_ATTRIBUTE_SPECS.map((spec): AnyAttributeSpec<ElementParts> => {
  const read = (parts: ElementParts) => spec.get(parts.mirrors.first);
  // Unset, the size is the stage's: the default, or three times a model's footprint.
  if (spec.name === 'size') return { ...spec, default: null, shownDefault: spec.type.format(spec.default), set: (parts, value) => parts.stage.setMirrorSize(value), get: read };
  if (spec.name !== 'plane') return { ...spec, set: (parts, value) => spec.set(parts.mirrors.first, value), get: read };
  const type: ValueType<number[] | 'none'> = {
    kind: 'list',
    count: 4,
    parse: (text, name) => (text.trim().toLowerCase() === 'none' ? 'none' : PLANE_TYPE.parse(text, name)),
    accept: (value, name) => (typeof value === 'string' && value.trim().toLowerCase() === 'none' ? 'none' : PLANE_TYPE.accept(value, name)),
    format: (value) => (value === 'none' ? 'none' : value.join(' ')),
  };
  return {
    ...spec,
    type,
    set: (parts, value) => parts.mirrors.setOwnPlane(value as number[] | 'none' | null, (plane) => spec.set(parts.mirrors.first, plane)),
    get: (parts) => (parts.mirrors.hasOwnMirror ? read(parts) : null),
  };
});

/** `<planar-mirror>`'s attributes beyond its mirror's, by group. */
const ELEMENT_ROWS: readonly AnyAttributeSpec<ElementParts>[] = [
  // ---- rendering ----
  row('masking', 'rendering', choiceType(MASKING_MODES), 'stencil', (p, v) => (p.options.masking = v), (p) => p.options.masking),
  row('recursion', 'rendering', numberType(1, Number.MAX_SAFE_INTEGER, true), 1, (p, v) => p.options.setRecursion(v, MAX_RECURSION), (p) => p.options.recursion),
  row('disable-shadows', 'rendering', booleanType, false, (p, v) => (p.options.disableShadows = v), (p) => p.options.disableShadows),
  row('shadow-map-size', 'rendering', shadowMapSizeType, DEFAULT_SHADOW_MAP_SIZE, (p, v) => (p.options.shadowMapSize = v), (p) => p.options.shadowMapSize),
  row('antialias', 'rendering', antialiasType, 'auto', (p, v) => (p.options.antialias = v), (p) => antialiasType.format(p.options.antialias)),
  row('preset', 'rendering', choiceType(PRESETS), 'teapot', (p, v) => p.stage.setPreset(v), (p) => p.stage.preset),
  row('src', 'rendering', urlType, null, (p, v) => p.stage.setSource(v), (p) => p.host.getAttribute('src')),
  row('floor', 'rendering', choiceType(FLOOR_MODES), 'auto', (p, v) => p.stage.setFloor(v), (p) => p.stage.floor),
  row('variant-name', 'rendering', nameType, null, (p, v) => p.variants.setName(v), (p) => p.variants.name),
  // ---- light and background ----
  row('background', 'light', backgroundType, backgroundType.parse('transparent', 'background'), (p, v) => (p.look.background = v), (p) => p.look.background.text),
  row('exposure', 'light', numberType(0, 100), LIGHTING.exposure, (p, v) => (p.look.lighting.exposure = v), (p) => p.look.lighting.exposure),
  row('environment-intensity', 'light', numberType(0, 100), LIGHTING.environmentIntensity, (p, v) => (p.look.lighting.environmentIntensity = v), (p) => p.look.lighting.environmentIntensity),
  row('environment-image', 'light', urlType, null, (p, v) => p.environment.set(v), (p) => p.environment.value),
  row('skybox-image', 'light', urlType, null, (p, v) => p.skybox.set(v), (p) => p.skybox.value),
  row('skybox-height', 'light', lengthType(0, MAX_CAMERA_DISTANCE), 0, (p, v) => (p.look.skyboxHeight = v ?? 0), (p) => p.look.skyboxHeight),
  row('environment-rotation', 'light', numberType(-MAX_ROTATION, MAX_ROTATION), LIGHTING.environmentRotation, (p, v) => (p.look.lighting.environmentRotation = v), (p) => p.look.lighting.environmentRotation),
  row('sun-intensity', 'light', numberType(0, 1000), LIGHTING.sunIntensity, (p, v) => (p.look.lighting.sunIntensity = v), (p) => p.look.lighting.sunIntensity),
  row('sun-color', 'light', colorType, { text: '#ffffff', rgba: [1, 1, 1, 1] }, (p, v) => p.look.setSunColor(v), (p) => p.look.sunColor.text),
  row('sun-direction', 'light', directionType, [...DEFAULT_SUN_POSITION], (p, v) => p.look.setSunDirection(v), (p) => [...p.look.sunDirection]),
  row('model-lights', 'light', choiceType(MODEL_LIGHTS), 'on', (p, v) => (p.look.modelLights = v), (p) => p.look.modelLights),
  row('shadow-intensity', 'light', numberType(0, 1), LIGHTING.shadowIntensity, (p, v) => (p.look.lighting.shadowIntensity = v), (p) => p.look.lighting.shadowIntensity),
  row('shadow-softness', 'light', numberType(0, 1), LIGHTING.shadowSoftness, (p, v) => (p.look.lighting.shadowSoftness = v), (p) => p.look.lighting.shadowSoftness),
  row('tone-mapping', 'light', choiceType(TONE_MAPPINGS), LIGHTING.toneMapping, (p, v) => (p.look.lighting.toneMapping = v), (p) => p.look.lighting.toneMapping),
  // ---- animation ----
  // Read back, paused is model-viewer's: true unless something plays (the clock runs, and a model's animation plays).
  row('paused', 'animation', booleanType, false, (p, v) => p.loop.setPaused(v), (p) => p.loop.paused || (p.animation.hasAnimation && !p.animation.playing)),
  row('time', 'animation', numberType(0, MAX_TIME), 0, (p, v) => (p.loop.time = v), (p) => p.loop.time),
  row('animation-name', 'animation', nameType, null, (p, v) => p.animation.setName(v), (p) => p.animation.name),
  row('autoplay', 'animation', booleanType, false, (p, v) => p.animation.setAutoplay(v), (p) => p.animation.autoplay),
  row('animation-crossfade-duration', 'animation', numberType(0, 60_000), 300, (p, v) => (p.animation.crossfadeMs = v), (p) => p.animation.crossfadeMs),
  // ---- camera ----
  { ...row('camera-orbit', 'camera', cameraOrbitType, null, (p, v) => p.rig.setOrbit(v), (p) => p.rig.orbit()), shownDefault: `${DEFAULT_ORBIT.azimuth} ${DEFAULT_ORBIT.elevation} ${DEFAULT_ORBIT.distance}` },
  { ...row('camera-target', 'camera', cameraTargetType, null, (p, v) => p.rig.setTarget(v), (p) => [...p.rig.target]), shownDefault: DEFAULT_TARGET.join(' ') },
  row('field-of-view', 'camera', FIELD_OF_VIEW, DEFAULT_FIELD_OF_VIEW, (p, v) => p.rig.setFieldOfView('fov', v), (p) => p.rig.goalFov),
  { ...row('min-field-of-view', 'camera', FIELD_OF_VIEW, null, (p, v) => p.rig.setFieldOfView('min', v), (p) => p.rig.fovLimit('min')), shownDefault: 'auto' },
  { ...row('max-field-of-view', 'camera', FIELD_OF_VIEW, null, (p, v) => p.rig.setFieldOfView('max', v), (p) => p.rig.fovLimit('max')), shownDefault: 'auto' },
  row('camera-controls', 'camera', booleanType, false, (p, v) => { p.controls.setEnabled(v); p.prompt.controlsChanged(); }, (p) => p.controls.enabled),
  row('disable-zoom', 'camera', booleanType, false, (p, v) => p.controls.setZoom(!v), (p) => !p.controls.zoom),
  row('min-camera-orbit', 'camera', orbitLimitsType, orbitLimitsType.parse('auto auto auto', 'min-camera-orbit'), (p, v) => p.rig.setLimits('min', v), (p) => p.rig.limitsText('min')),
  row('max-camera-orbit', 'camera', orbitLimitsType, orbitLimitsType.parse('auto auto auto', 'max-camera-orbit'), (p, v) => p.rig.setLimits('max', v), (p) => p.rig.limitsText('max')),
  row('interpolation-decay', 'camera', numberType(0, 10000), 50, (p, v) => (p.rig.decay = v), (p) => p.rig.decay),
  row('auto-rotate', 'camera', booleanType, false, (p, v) => (p.rig.autoRotate = v), (p) => p.rig.autoRotate),
  row('auto-rotate-delay', 'camera', numberType(0, 1e6), 3000, (p, v) => (p.rig.autoRotateDelay = v), (p) => p.rig.autoRotateDelay),
  row('rotation-per-second', 'camera', angleType(-3600, 3600, false), 32, (p, v) => (p.rig.rotationPerSecond = v ?? 32), (p) => p.rig.rotationPerSecond),
  row('orbit-sensitivity', 'camera', numberType(0, 100), 1, (p, v) => (p.rig.orbitSensitivity = v), (p) => p.rig.orbitSensitivity),
  row('interaction-prompt', 'camera', choiceType(INTERACTION_PROMPTS), 'auto', (p, v) => p.prompt.setMode(v), (p) => p.prompt.mode),
  row('interaction-prompt-threshold', 'camera', numberType(0, 1e6), 3000, (p, v) => p.prompt.setDelay(v), (p) => p.prompt.delay),
  // ---- loading ----
  row('loading', 'loading', choiceType(LOADING_MODES), 'auto', (p, v) => p.gate.setLoading(v), (p) => p.gate.loading),
  row('poster', 'loading', urlType, null, (p, v) => p.gate.setPoster(v), (p) => p.gate.poster),
  row('reveal', 'loading', choiceType(REVEAL_MODES), 'auto', (p, v) => p.gate.setReveal(v), (p) => p.gate.reveal),
  // ---- content ----
  row('alt', 'content', textType, 'A 3D scene with a mirror', (p, v) => p.description.setAlt(v), (p) => p.description.alt),
];

/** Every attribute of `<planar-mirror>`: its first mirror's, then its own. */
export const PLANAR_MIRROR_ATTRIBUTE_SPECS: readonly AnyAttributeSpec<ElementParts>[] = Object.freeze([...OWN_MIRROR, ...ELEMENT_ROWS]);

export { MIRROR_ATTRIBUTE_SPECS } from './mirror-attribute-table.js';
