// The shadow map's depth pass and the mirrors' stencil passes: position only, one flat colour.
// The stencil passes of a mirror seen in a clipping="discard" reflection use the variants that
// drop fragments behind the pass's discard plane, as every other draw of that pass does.

export const DEPTH_VERTEX = /* glsl */ `#version 300 es
layout(location = 0) in vec3 position;
uniform mat4 uModel;
uniform mat4 uViewProjection;
#ifdef CLIP_DISCARD
out vec3 vRendered;
#endif
void main() {
  vec4 rendered = uModel * vec4(position, 1.0);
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
out vec4 outColor;
void main() {
#ifdef CLIP_DISCARD
  if (dot(uClipPlane, vec4(vRendered, 1.0)) < 0.0) discard;
#endif
  // The shadow pass has no colour attachment; the mirror's depth reset paints the background.
  outColor = uColor;
}
`;

const DEFINE_DISCARD = '#version 300 es\n#define CLIP_DISCARD\n';

/** {@link DEPTH_VERTEX} passing the rendered position on, for {@link DEPTH_FRAGMENT_DISCARD}. */
export const DEPTH_VERTEX_DISCARD = DEPTH_VERTEX.replace('#version 300 es\n', DEFINE_DISCARD);

/**
 * {@link DEPTH_FRAGMENT} for the stencil passes of a pass with a discard plane. Only those use
 * it: a shader that can discard makes the rasterizer test depth and stencil after shading.
 */
export const DEPTH_FRAGMENT_DISCARD = DEPTH_FRAGMENT.replace('#version 300 es\n', DEFINE_DISCARD);
