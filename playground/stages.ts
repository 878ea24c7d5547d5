// TECHNIQUE.md's stages, each as the attributes that show it. `null` removes an attribute
// (its default). The camera sits low so that the unmasked reflection visibly leaks past the floor.

export interface Stage {
  title: string;
  explanation: string;
  attributes: Readonly<Record<string, string | null>>;
}

const LOW_CAMERA = '30 5 9';

export const STAGES: readonly Stage[] = Object.freeze([
  {
    title: '1. The reflected teapot',
    explanation:
      'The scene is drawn a second time through the reflection matrix R (winding flipped); with alpha 0 and no mask you see only the mirror image, wherever it projects.',
    attributes: { alpha: '0', masking: 'none', clipping: 'none', shadows: 'off', 'camera-orbit': LOW_CAMERA },
  },
  {
    title: '2. Blended with the floor',
    explanation:
      'The floor is drawn over the reflection with alpha blending (alpha 0.4), so the reflection shows through it, but it still spills outside the floor.',
    attributes: { alpha: '0.4', masking: 'none', clipping: 'none', shadows: 'off', 'camera-orbit': LOW_CAMERA },
  },
  {
    title: '3. Masked by the stencil',
    explanation:
      'The mirror’s visible pixels are tagged in the stencil buffer and the reflected pass is drawn only where the stencil is 1: nothing leaks past the floor’s edge.',
    attributes: { alpha: '0.4', masking: 'stencil', clipping: 'none', shadows: 'off', 'camera-orbit': LOW_CAMERA },
  },
  {
    title: '4. Clipped by the oblique plane',
    explanation:
      'The projection’s near plane is replaced by the mirror plane (Lengyel), so nothing below the floor can appear in the reflection: add the tilted box of “Custom object”, which pierces the floor, and compare with clipping “none”.',
    attributes: { alpha: '0.4', masking: 'stencil', clipping: 'oblique', shadows: 'off', 'camera-orbit': LOW_CAMERA },
  },
  {
    title: '5. With shadows',
    explanation:
      'A depth pass from the light fills a shadow map; the lit pass (and the reflection, looked up at R·p) compares against it with PCF filtering.',
    attributes: { alpha: '0.4', masking: 'stencil', clipping: 'oblique', shadows: null, 'camera-orbit': LOW_CAMERA },
  },
]);

export const FREE_EXPLANATION = 'Your own settings: pick a stage to walk through the technique one step at a time.';
