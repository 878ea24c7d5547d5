// background="environment": the environment drawn behind everything, in every pass (the main
// view and each reflection, where the mirror shows the sky it faces). A full-screen triangle at
// the far plane; each pixel looks the environment up along its view ray, unprojected into
// rendered space and taken back to the world through the pass's reflection.

import { OUTPUT_CHUNK } from './pbr-chunks.js';

export const SKY_VERTEX = /* glsl */ `#version 300 es
out vec2 vNdc;
void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)) * 2.0 - 1.0;
  vNdc = p;
  gl_Position = vec4(p, 1.0, 1.0);
}
`;

export const SKY_FRAGMENT = /* glsl */ `#version 300 es
precision highp float;
in vec2 vNdc;
uniform mat4 uRenderedFromClip;  // inverse of the pass's view-projection
uniform vec3 uCameraPosition;    // rendered space
uniform mat3 uEnvironmentFrame;
uniform samplerCube uEnvironment;
uniform float uEnvironmentIntensity;
uniform float uBlur;             // the prefiltered level shown: 0 sharp
${OUTPUT_CHUNK}
out vec4 outColor;
void main() {
  // Any point on the pixel's ray will do: the one on the near plane (z = -1 in clip space).
  vec4 point = uRenderedFromClip * vec4(vNdc, -1.0, 1.0);
  vec3 direction = uEnvironmentFrame * normalize(point.xyz / point.w - uCameraPosition);
  vec3 radiance = textureLod(uEnvironment, direction, uBlur).rgb * uEnvironmentIntensity;
  outColor = vec4(outputColor(radiance), 1.0);
}
`;
