import { GL_ALWAYS, GL_DECR, GL_EQUAL, GL_INCR, GL_LEQUAL, GL_NOTEQUAL } from '../gl/gl-constants.js';
import { renderState } from '../gl/render-state.js';

// The render state of every pass, as data (TECHNIQUE.md, stage 3). Colour passes test the
// stencil against the current recursion level, which each draw passes as the reference.

/** The light's depth pass: slope-scaled offset against acne. */
export const SHADOW_PASS = renderState({ polygonOffset: true });

/** Before a clear (GLState.clearAll, clearDepth): every buffer writable (clears obey the write masks). */
export const CLEAR_PASS = renderState({});

/** Opaque objects at a recursion level: only where the stencil equals that level. */
export const OPAQUE_PASS = renderState({ stencilTest: true, stencilFunc: GL_EQUAL });

/** Opaque objects when masking is off: no stencil, the reflection lands wherever it projects. */
export const OPAQUE_UNMASKED_PASS = renderState({});

/** A mirror seen from behind, or past the recursion limit: drawn as a plain two-sided panel. */
export const PANEL_PASS = renderState({ stencilTest: true, stencilFunc: GL_EQUAL, cullBackFaces: false });

/** Step 2: tag the mirror's visible pixels (stencil level -> level + 1), colour and depth untouched. */
export const MASK_PASS = renderState({
  colorWrite: false,
  depthWrite: false,
  stencilTest: true,
  stencilFunc: GL_EQUAL,
  stencilPass: GL_INCR,
});

/**
 * Step 3: depth forced to far in exactly the tagged pixels, so the reflection can draw there.
 * Colour is reset to the background too: a mirror is not a window, and without this whatever
 * the main pass drew behind the mirror would show wherever the reflection has no geometry.
 */
export const DEPTH_RESET_PASS = renderState({
  depthFunc: GL_ALWAYS,
  depthAtFar: true,
  stencilTest: true,
  stencilFunc: GL_EQUAL,
});

/**
 * Step 5: the surface blended over the reflection. Depth ALWAYS: the tagged pixels are exactly
 * the mirror's visible ones, and the reflection's depths came from another (oblique)
 * projection, so comparing with them would be meaningless. The surface writes its own depth
 * back and decrements the stencil so the next mirror at this level starts clean.
 */
export const SURFACE_PASS = renderState({
  blend: true,
  depthFunc: GL_ALWAYS,
  stencilTest: true,
  stencilFunc: GL_EQUAL,
  stencilPass: GL_DECR,
});

/** The surface when masking is off: blended over whatever is there, depth-tested. */
export const SURFACE_UNMASKED_PASS = renderState({ blend: true, cullBackFaces: false });


/**
 * background="environment": the sky at the far plane of each level, after its objects, only on
 * pixels still at far depth (nothing drawn there) and inside the level's mirror.
 */
export const SKY_PASS = renderState({
  depthFunc: GL_LEQUAL,
  depthWrite: false,
  depthAtFar: true,
  cullBackFaces: false,
  stencilTest: true,
  stencilFunc: GL_EQUAL,
});

/**
 * See-through objects (alphaMode 'blend') at a recursion level, after its opaque ones, back to
 * front: blended, depth-tested but not written (the ones behind still show), in the stencil.
 */
export const BLENDED_PASS = renderState({ blend: true, depthWrite: false, stencilTest: true, stencilFunc: GL_EQUAL });

/** See-through objects when masking is off. */
export const BLENDED_UNMASKED_PASS = renderState({ blend: true, depthWrite: false });

// Glossy mirrors (glossy-pass.ts): full-screen triangles over a gloss target or the mirror's
// pixels; no depth test (and so no depth written), no culling (a triangle has no back here).

/** The copy's pixels outside the mirror (stencil not its level) cleared: they must not bleed into the blur. */
export const GLOSS_CUT_PASS = renderState({
  depthTest: false,
  depthWrite: false,
  cullBackFaces: false,
  stencilTest: true,
  stencilFunc: GL_NOTEQUAL,
});

/** A pyramid step: every pixel of the viewport. */
export const GLOSS_BLUR_PASS = renderState({ depthTest: false, depthWrite: false, cullBackFaces: false });

/**
 * The blurred reflection back over exactly the mirror's pixels (the stencil of its level),
 * before its surface is blended; depth is left alone (the surface pass writes its own).
 */
export const GLOSS_COMPOSITE_PASS = renderState({
  depthTest: false,
  depthWrite: false,
  cullBackFaces: false,
  stencilTest: true,
  stencilFunc: GL_EQUAL,
});
