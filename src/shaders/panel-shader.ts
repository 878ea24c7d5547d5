// A mirror past the recursion limit, drawn as a plain panel inside a reflection (see
// src/render/panel-program.ts). A plane's diffuse and hemisphere light are constant across it,
// so the CPU works them out once (panelLighting) and the shader adds only the shadow, from one
// hardware-filtered tap where the lit shader takes four, and the lit shader's tone curve and
// gamma. It never discards, so early depth and stencil tests stay on.

export const PANEL_VERTEX = /* glsl */ `#version 300 es
layout(location = 0) in vec3 position;

uniform mat4 uReflection;
uniform mat4 uViewProjection;
uniform mat4 uShadowMatrix;

out vec4 vShadow;

void main() {
  // Mirror corners are in world space: no model matrix.
  vShadow = uShadowMatrix * vec4(position, 1.0);
  gl_Position = uViewProjection * (uReflection * vec4(position, 1.0));
}
`;

export const PANEL_FRAGMENT = /* glsl */ `#version 300 es
precision highp float;
precision highp sampler2DShadow;

in vec4 vShadow;

uniform vec3 uAmbient;  // linear: colour x hemisphere light
uniform vec3 uDirect;   // linear: colour x directional light x N.L (0 when turned away)
uniform float uShadows;
uniform sampler2DShadow uShadowMap;

out vec4 outColor;

void main() {
  float lit = 1.0;
  vec3 coord = vShadow.xyz / vShadow.w;
  bool inMap = coord.x >= 0.0 && coord.x <= 1.0 && coord.y >= 0.0 && coord.y <= 1.0 && coord.z <= 1.0;
  if (uShadows > 0.5 && inMap) lit = texture(uShadowMap, vec3(coord.xy, coord.z - 0.0015));
  vec3 color = uAmbient + uDirect * lit;
  // The lit shader's tone curve and gamma (LIT_FRAGMENT).
  color = color / (1.0 + color * 0.15);
  outColor = vec4(pow(color, vec3(1.0 / 2.2)), 1.0);
}
`;
