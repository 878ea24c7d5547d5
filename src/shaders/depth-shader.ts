// The shadow map's depth pass and the mirrors' stencil passes: position only, one flat colour.

export const DEPTH_VERTEX = /* glsl */ `#version 300 es
layout(location = 0) in vec3 position;
uniform mat4 uModel;
uniform mat4 uViewProjection;
void main() {
  gl_Position = uViewProjection * (uModel * vec4(position, 1.0));
}
`;

export const DEPTH_FRAGMENT = /* glsl */ `#version 300 es
precision mediump float;
uniform vec4 uColor;
out vec4 outColor;
void main() {
  // The shadow pass has no colour attachment; the mirror's depth reset paints the background.
  outColor = uColor;
}
`;
