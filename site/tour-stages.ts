// The technique's stages (docs/TECHNIQUE.md), for the tour and the playground: for each, the
// attributes that show it, and the attributes that switch its fix off and on. `null` removes an
// attribute (its default).

export type Attributes = Readonly<Record<string, string | null>>;

export interface TourStage {
  /** Matches the `data-stage` of the stage's article in tour.html. */
  id: string;
  title: string;
  /** One or two sentences on what the stage adds (the playground shows it beside its picker). */
  explanation: string;
  /** Applied when the stage is picked; every other attribute in MANAGED goes back to its default. */
  attributes: Attributes;
  /** The fix, off and on. */
  off: Attributes;
  on: Attributes;
  /** The toggle's label, and what the view shows in each state. */
  toggle: string;
  offCaption: string;
  onCaption: string;
  /** Scene additions: a box through the floor, or two facing walls. */
  extra?: 'piercing-box' | 'facing-walls';
}

/** Every attribute a stage may set: picking a stage resets the others. */
export const MANAGED = ['alpha', 'masking', 'clipping', 'disable-shadows', 'recursion', 'roughness', 'camera-orbit', 'camera-target', 'size', 'time'] as const;

/** Low, so that an unmasked reflection visibly leaks below the floor's far edge. */
const LOW_CAMERA = '30 5 9';
/** The teapot at its lowest (y = 1 + 0.5 sin t): its bottom is half a unit under the floor. */
const TEAPOT_LOWEST = '4.7';
const TEAPOT_HIGH = '1.4';

export const TOUR_STAGES: readonly TourStage[] = Object.freeze<TourStage[]>([
  {
    id: 'reflection',
    title: '1. The reflected object',
    explanation:
      'The scene is drawn a second time through the reflection matrix R (winding flipped); with alpha 0 and no mask you see only the mirror image, wherever it projects.',
    attributes: { clipping: 'none', 'disable-shadows': '', 'camera-orbit': LOW_CAMERA, time: TEAPOT_HIGH },
    off: { alpha: '1', masking: 'stencil' },
    on: { alpha: '0', masking: 'none' },
    toggle: 'Draw the scene again through R',
    offCaption: 'Off: an opaque floor, no reflection.',
    onCaption: 'On: the mirror image, drawn with view · R · model, wherever it projects.',
  },
  {
    id: 'blending',
    title: '2. Blending the surface over it',
    explanation:
      'The floor is drawn over the reflection with alpha blending (alpha 0.4), so the reflection shows through it, but it still spills outside the floor.',
    attributes: { masking: 'none', clipping: 'none', 'disable-shadows': '', 'camera-orbit': LOW_CAMERA, time: TEAPOT_HIGH },
    off: { alpha: '0' },
    on: { alpha: '0.4' },
    toggle: 'Blend the floor over the reflection',
    offCaption: 'Off: alpha 0, a perfect mirror; the floor itself is invisible.',
    onCaption: 'On: alpha 0.4, the floor is drawn over its reflection.',
  },
  {
    id: 'stencil',
    title: '3. The stencil mask',
    explanation:
      'The mirror’s visible pixels are tagged in the stencil buffer and the reflected pass is drawn only where the stencil is 1: nothing leaks past the floor’s edge.',
    attributes: { alpha: '0.4', clipping: 'none', 'disable-shadows': '', 'camera-orbit': LOW_CAMERA, time: TEAPOT_HIGH },
    off: { masking: 'none' },
    on: { masking: 'stencil' },
    toggle: 'Mask the reflection with the stencil',
    offCaption: 'Off: masking="none", the reflection spills past the floor’s edge.',
    onCaption: 'On: masking="stencil", the reflection stays inside the mirror.',
  },
  {
    id: 'clipping',
    title: '4. Oblique near-plane clipping',
    explanation:
      'The projection’s near plane is replaced by the mirror plane (Lengyel), so nothing below the floor can appear in the reflection: the teapot dips through the floor here; compare with clipping “none”.',
    attributes: { alpha: '0.4', masking: 'stencil', 'disable-shadows': '', 'camera-orbit': '30 22 8', time: TEAPOT_LOWEST },
    off: { clipping: 'none' },
    on: { clipping: 'oblique' },
    toggle: 'Clip at the mirror plane (Lengyel)',
    offCaption: 'Off: clipping="none", the parts under the floor show up in the reflection.',
    onCaption: 'On: clipping="oblique", nothing behind the mirror is reflected.',
    extra: 'piercing-box',
  },
  {
    id: 'shadows',
    title: '5. Shadows',
    explanation:
      'A depth pass from the light fills a shadow map; the lit pass (and the reflection, looked up at the unreflected point p) compares against it with PCF filtering.',
    attributes: { alpha: '0.4', masking: 'stencil', clipping: 'oblique', 'camera-orbit': '30 35 8', time: TEAPOT_HIGH },
    off: { 'disable-shadows': '' },
    on: { 'disable-shadows': null },
    toggle: 'Shadow mapping',
    offCaption: 'Off: disable-shadows, the teapot floats.',
    onCaption: 'On: the shadow map, in the scene and in its reflection.',
  },
  {
    id: 'glossy',
    title: '6. A polished floor',
    explanation:
      'A real floor is polished, not perfect: with roughness the reflection is blurred inside the mirror’s pixels, sharp where the teapot touches the floor and softer the farther it is from it (a cone of rough reflections).',
    attributes: { alpha: '0.2', masking: 'stencil', clipping: 'oblique', 'camera-orbit': '30 15 8', time: '0' },
    off: { roughness: null },
    on: { roughness: '0.5' },
    toggle: 'A rough mirror (roughness 0.5)',
    offCaption: 'Off: roughness 0, a perfect mirror.',
    onCaption: 'On: roughness 0.5, sharp at the contact, blurred farther from the floor.',
  },
  {
    id: 'recursion',
    title: '7. Mirrors seeing mirrors',
    explanation:
      'Two walls face each other: at depth k the stencil counts k mirrors, and the scene is drawn through the product of their reflections, clipped at the innermost mirror.',
    attributes: { alpha: '0.4', 'camera-orbit': '31 5 10.5', 'camera-target': '-3 1 0', size: '6 24', time: TEAPOT_HIGH },
    off: { recursion: '1' },
    on: { recursion: '3' },
    toggle: 'Reflections of reflections (recursion 3)',
    offCaption: 'Off: recursion 1, each wall shows the scene once; the other wall is empty in it.',
    onCaption: 'On: recursion 3, the walls see each other, three bounces deep.',
    extra: 'facing-walls',
  },
]);

/** Two walls facing each other across x = ±3, standing on the floor, as in the playground's corridor. */
export const FACING_WALLS: readonly Attributes[] = [
  { plane: '1 0 0 3', size: '24 4', center: '-3 2 0', up: '0 1 0', alpha: '0.15' },
  { plane: '-1 0 0 3', size: '24 4', center: '3 2 0', up: '0 1 0', alpha: '0.15' },
];
