import type { AttributeDoc } from './attribute-spec.js';

// The prose of the table's light and background attributes (attribute-docs.ts holds the rest,
// and spreads these in, in the table's order).

export const LIGHT_DOCS: Readonly<Record<string, AttributeDoc>> = Object.freeze({
  'background': {
    type: 'string',
    summary: 'transparent (the page shows through), environment, or a CSS colour',
    doc: '`transparent` (the page shows through, also through a mirror\'s blended surface: the canvas holds premultiplied alpha), `environment` (the studio drawn behind everything, in the main view and in every reflection; not with `masking="none"`) or any CSS colour (`#f4f1ea`, `rgb(0 0 0 / 50%)`, `oklch(…)`). Transparent is the default because it suits a light page and a dark one alike: the page\'s own colour is the scene\'s',
  },
  'exposure': {
    type: 'number',
    summary: 'scales the light before tone mapping',
    doc: 'scales the light before tone mapping (Khronos PBR Neutral), 0..100',
  },
  'environment-intensity': {
    type: 'number',
    summary: 'the environment’s light and reflections',
    doc: "scales the image-based light (the built-in neutral studio's or `environment-image`'s: diffuse light and reflections), 0..100",
  },
  'environment-rotation': {
    type: 'number',
    summary: 'turns the environment about +Y, degrees',
    doc: "turns the environment (its light, its reflections and the `background=\"environment\"` sky, in the view and in every mirror) about +Y by this many degrees, −1e6..1e6, counter-clockwise seen from above (+X towards −Z), as three.js's `scene.environmentRotation.y`. At 0 an `environment-image`'s centre column lies towards +X (+Z a quarter of the image to its right), as in three.js and model-viewer: a camera looking towards −Z sees the column a quarter of the way in from the image's left edge",
  },
  'environment-image': {
    type: 'string | null',
    summary: 'an equirectangular .hdr, PNG or JPEG as the light (empty, neutral or legacy: the built-in studio)',
    doc: 'the URL of an equirectangular image lighting the scene instead of the studio: Radiance `.hdr` (RGBE), PNG or JPEG (or another format the browser decodes whose header tells its size: WebP, AVIF, GIF, BMP), at most 4096 x 2048, checked from its header before it is decoded. `neutral` and `legacy` (model-viewer\'s built-in lights) are the built-in studio. Each element has its own light; elements with the same URL share one download and one prefiltered copy on the GPU. A failed load fires `error` (type `environment`) and keeps the light before',
  },
  'skybox-image': {
    type: 'string | null',
    summary: 'an equirectangular image as the background (and the light, without environment-image)',
    doc: "the URL of an equirectangular image (as `environment-image` takes) shown as the sky behind the scene, in the view and in every mirror, whatever `background` says; it also lights the scene unless `environment-image` is given, as model-viewer's does. A failed load fires `error` (type `environment`) and keeps the sky before",
  },
  'skybox-height': {
    type: 'number',
    summary: "projects the sky onto the ground: the height its image was taken from",
    doc: "model-viewer's ground-projected sky: how far above the ground the sky's image was taken, a length (`1.5m`, `150cm`, `1500mm` or metres, 0..1000); the image's lower half is then projected onto the floor mirror's plane (centred under the camera's target) and a dome round it, so the model stands on the image's ground. 0 (the default) keeps the sky at infinity. It changes the sky wherever the sky is drawn (`skybox-image`, `background=\"environment\"`), not the light. The floor mirror, lying on that ground, reflects the dome above it, never the projected ground (docs/MODEL-VIEWER.md)",
  },
  'sun-intensity': {
    type: 'number',
    summary: 'the sun, which casts the shadows',
    doc: "the sun's irradiance, 0..1000; a white matte surface facing it shows intensity / π of its colour from the sun",
  },
  'sun-color': {
    type: 'string',
    summary: 'any CSS colour',
    doc: "the sun's colour, any CSS colour (alpha ignored)",
  },
  'sun-direction': {
    type: '[number, number, number]',
    summary: 'x y z towards the sun',
    doc: 'the direction `x y z` towards the sun (not zero); it casts the shadow map. The property reads the unit vector',
  },
  'model-lights': {
    type: "'on' | 'off'",
    summary: "whether the `src` model's own lights shade the scene",
    doc: "`on`: the `src` model's KHR_lights_punctual lights (directional, point and spot, with their range and cone; at most 8, a model with more is reported and its first 8 used) shade every pass besides the sun and the environment, and its mirror images are lit by the mirrored lights. They cast no shadows (only the sun does). `off`: the model's lights are ignored",
  },
  'shadow-intensity': {
    type: 'number',
    summary: '0 no shadows .. 1 full',
    doc: "how dark the sun's shadows are, 0 (none) to 1",
  },
  'shadow-softness': {
    type: 'number',
    summary: "0 hard .. 1 soft shadow edges (the shadow lookup's filter)",
    doc: "how soft the sun's shadow edges are, 0..1 (model-viewer's name and default): the shadow lookup's filter spans (1 + 2 × softness) / 3 of its 3 × 3 texel box, one texel at 0, the whole box at 1",
  },
  'tone-mapping': {
    type: "'neutral' | 'aces' | 'agx' | 'linear'",
    summary: 'the curve from scene light to the screen',
    doc: "how light beyond the screen's range is shown (model-viewer's names): `neutral` (Khronos PBR Neutral: colours below 0.76 as authored, brighter ones rolled off to white), `aces` (Hill's ACES filmic fit, as three.js's), `agx` (Sobotka's AgX base look, as three.js's), `linear` (clamped at 1). After `exposure`, before the sRGB encoding; the same curve in the view, every mirror and the sky",
  },
});
