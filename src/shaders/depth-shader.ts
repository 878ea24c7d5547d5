// The shadow map's depth pass and the mirrors' stencil passes: position only, one flat colour.
// The stencil passes of a mirror seen in a clipping="discard" reflection use the variants that
// drop fragments behind the pass's discard plane, as every other draw of that pass does.

import { DEFORM_CHUNK } from './deform-chunk.js';
import { INSTANCE_CHUNK } from './instance-chunk.js';
import { withDefines } from './shader-defines.js';

export const DEPTH_VERTEX = /* glsl */ `#version 300 es
layout(location = 0) in vec3 position;
uniform mat4 uModel;
uniform mat4 uViewProjection;
#ifdef CLIP_DISCARD
out vec3 vRendered;
#endif
#ifdef ALPHA_MASK
layout(location = 2) in vec2 uv;
layout(location = 3) in vec4 color;
layout(location = 5) in vec2 uv1;
uniform int uUvSet;
uniform mat3 uUvTransform;
out vec2 vUv;
out vec4 vColor;
#endif
#ifdef DEFORM
layout(location = 1) in vec3 normal;
layout(location = 4) in vec4 tangent;
#endif
${DEFORM_CHUNK}
${INSTANCE_CHUNK}
void main() {
  loadCopy();
#ifdef ALPHA_MASK
  vUv = (uUvTransform * vec3(uUvSet == 1 ? uv1 : uv, 1.0)).xy;
  vColor = color;
#endif
  vec3 meshPosition = position;
#ifdef DEFORM
  // Only the position is used: the compiler drops the normal's and tangent's share.
  vec3 meshNormal = normal;
  vec3 meshTangent = tangent.xyz;
  deform(meshPosition, meshNormal, meshTangent);
#endif
  vec4 rendered = modelPoint(meshPosition);
#ifdef CLIP_DISCARD
  vRendered = rendered.xyz;
#endif
  gl_Position = uViewProjection * rendered;
}
`;

export const DEPTH_FRAGMENT = /* glsl */ `#version 300 es
precision highp float;
uniform vec4 uColor;
#ifdef CLIP_DISCARD
uniform vec4 uClipPlane; // rendered space; fragments with dot < 0 are discarded
in vec3 vRendered;
#endif
#ifdef ALPHA_MASK
// An alpha-masked material's cut-outs, so its shadow has the same holes.
uniform float uOpacity;
uniform float uAlphaCutoff;
uniform sampler2D uBaseColorMap;
uniform float uHasBaseColorMap;
uniform float uHasVertexColors;
in vec2 vUv;
in vec4 vColor;
#endif
out vec4 outColor;
void main() {
#ifdef CLIP_DISCARD
  if (dot(uClipPlane, vec4(vRendered, 1.0)) < 0.0) discard;
#endif
#ifdef ALPHA_MASK
  float alpha = uOpacity;
  if (uHasBaseColorMap > 0.5) alpha *= texture(uBaseColorMap, vUv).a;
  if (uHasVertexColors > 0.5) alpha *= vColor.a;
  if (alpha < uAlphaCutoff) discard;
#endif
  // The shadow pass has no colour attachment; the mirror's depth reset paints the background.
  outColor = uColor;
}
`;

/** {@link DEPTH_VERTEX} passing the rendered position on, for {@link DEPTH_FRAGMENT_DISCARD}. */
export const DEPTH_VERTEX_DISCARD = withDefines(DEPTH_VERTEX, 'CLIP_DISCARD');

/**
 * {@link DEPTH_FRAGMENT} for the stencil passes of a pass with a discard plane. Only those use
 * it: a shader that can discard makes the rasterizer test depth and stencil after shading.
 */
export const DEPTH_FRAGMENT_DISCARD = withDefines(DEPTH_FRAGMENT, 'CLIP_DISCARD');

/** {@link DEPTH_VERTEX} for the shadow map of an alpha-masked material (texture coordinates on). */
export const DEPTH_VERTEX_MASK = withDefines(DEPTH_VERTEX, 'ALPHA_MASK');

/** {@link DEPTH_FRAGMENT} discarding where an alpha-masked material is cut away. */
export const DEPTH_FRAGMENT_MASK = withDefines(DEPTH_FRAGMENT, 'ALPHA_MASK');
