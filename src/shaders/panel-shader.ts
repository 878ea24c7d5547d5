// A mirror past the recursion limit, drawn as a plain panel inside a reflection (see
// src/programs/panel-program.ts). A plane's diffuse light is constant across it, so the CPU
// works the sun's out once (panelLighting) and the shader adds the shadow, from one
// hardware-filtered tap where the lit shader takes four, and the environment's diffuse light in
// the one direction of its normal (looked up once a vertex, flat: the same at every vertex, so
// the per-pixel value, for a vertex's cost); specular is left out. A frame with a model's
// punctual lights adds their diffuse light per pixel (PUNCTUAL_LIGHTS: the surface shader's
// chunk, inserted before main), so a mirror's deepest level shows the floor they light. Then
// the lit shader's output transform.
// It never discards, so early depth and stencil tests stay on.

import { ENVIRONMENT_CHUNK, OUTPUT_CHUNK } from './pbr-chunks.js';

export const PANEL_VERTEX = /* glsl */ `#version 300 es
layout(location = 0) in vec3 position;

uniform mat4 uReflection;
uniform mat4 uViewProjection;
uniform mat4 uShadowMatrix;
uniform vec3 uDiffuseColor;  // linear, for the environment's diffuse light
uniform vec3 uNormal;        // the panel's normal, rendered space, towards the eye
${ENVIRONMENT_CHUNK}
out vec4 vShadow;
out vec3 vRendered;          // read by the variant with punctual lights only
flat out vec3 vAmbient;

void main() {
  vAmbient = environmentIrradiance(uNormal) * uDiffuseColor;
  // Mirror corners are in world space: no model matrix.
  vShadow = uShadowMatrix * vec4(position, 1.0);
  vec4 rendered = uReflection * vec4(position, 1.0);
  vRendered = rendered.xyz;
  gl_Position = uViewProjection * rendered;
}
`;

export const PANEL_FRAGMENT = /* glsl */ `#version 300 es
precision highp float;
precision highp sampler2DShadow;

in vec4 vShadow;
flat in vec3 vAmbient;
#ifdef PUNCTUAL_LIGHTS
in vec3 vRendered;
uniform vec3 uNormal;
#endif

uniform vec3 uDirect;        // linear: diffuse colour x sun radiance x n.l / pi (0 when turned away)
uniform float uShadows;
uniform float uShadowIntensity;
uniform sampler2DShadow uShadowMap;
${OUTPUT_CHUNK}
out vec4 outColor;

void main() {
  float lit = 1.0;
  vec3 coord = vShadow.xyz / vShadow.w;
  bool inMap = coord.x >= 0.0 && coord.x <= 1.0 && coord.y >= 0.0 && coord.y <= 1.0 && coord.z <= 1.0;
  if (uShadows > 0.5 && inMap) lit = mix(1.0, texture(uShadowMap, vec3(coord.xy, coord.z - 0.0015)), uShadowIntensity);
  vec3 color = uDirect * lit + vAmbient;
#ifdef PUNCTUAL_LIGHTS
  color += punctualDiffuse(vRendered, uNormal) * uDiffuseColor;
#endif
  outColor = vec4(outputColor(color), 1.0);
}
`;
