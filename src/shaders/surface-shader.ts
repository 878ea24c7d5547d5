// A mirror's own surface, blended over its reflection (see src/programs/surface-program.ts):
// what the lit shader computes for it (uMirrorSurface = 1: a diffuse film, no specular of its
// own), with what is constant across a plane worked out once on the CPU. The sun's Lambert
// term and the environment's diffuse light (in the one direction of the plane's normal) are
// constant: the environment's is looked up once a vertex (flat: the same value at every vertex,
// so exactly the per-pixel one), not once a pixel. What varies per pixel is the shadow (the lit
// shader's four-tap PCF box, so the edge is the same) and, with fresnel, the opacity. The lit
// shader also evaluates GGX, the BRDF table and a specular environment lookup there, all weighed
// by 0; this one does not. It never discards, so early depth and stencil tests stay on.

import { ENVIRONMENT_CHUNK, OUTPUT_CHUNK, SHADOW_PCF_CHUNK } from './pbr-chunks.js';

export const SURFACE_VERTEX = /* glsl */ `#version 300 es
layout(location = 0) in vec3 position;

uniform mat4 uReflection;
uniform mat4 uViewProjection;
uniform mat4 uShadowMatrix;
uniform vec3 uNormal;        // the plane's normal, rendered space, on the eye's side
uniform vec3 uDiffuseColor;  // linear, for the environment's diffuse light
uniform vec3 uEmissive;      // linear, times the emissive intensity
${ENVIRONMENT_CHUNK}
out vec3 vRendered;
out vec4 vShadow;
// What lights the plane whatever the pixel: its emission and the environment's diffuse light.
flat out vec3 vAmbient;

void main() {
  vAmbient = uEmissive + environmentIrradiance(uNormal) * uDiffuseColor;
  // Mirror surfaces are in world space (the lit shader's model matrix is the identity for them).
  vec4 world = vec4(position, 1.0);
  vec4 rendered = uReflection * world;
  vRendered = rendered.xyz;
  vShadow = uShadowMatrix * world;
  gl_Position = uViewProjection * rendered;
}
`;

export const SURFACE_FRAGMENT = /* glsl */ `#version 300 es
precision highp float;
precision highp sampler2DShadow;

in vec3 vRendered;
in vec4 vShadow;
flat in vec3 vAmbient;

uniform vec3 uDirect;        // linear: diffuse colour x sun radiance x n.l / pi
uniform float uSunLit;       // 1 when the plane faces the sun (n.l > 0): only then the shadow taps
uniform vec3 uNormal;        // the plane's normal, rendered space, on the eye's side
uniform vec3 uCameraPosition;
uniform float uOpacity;
uniform float uFresnel;      // 1: opacity rises towards grazing angles (Schlick)
uniform float uShadows;
uniform float uShadowIntensity;
uniform float uShadowTexel;
uniform sampler2DShadow uShadowMap;
${OUTPUT_CHUNK}
out vec4 outColor;

${SHADOW_PCF_CHUNK}
void main() {
  vec3 color = vAmbient;
  if (uSunLit > 0.5) color += uDirect * mix(1.0, shadowFactor(), uShadowIntensity);
#ifdef PUNCTUAL_LIGHTS
  color += punctualDiffuse(vRendered, uNormal) * uDiffuseColor;
#endif
  float opacity = uOpacity;
  if (uFresnel > 0.5) {
    float nDotV = clamp(abs(dot(uNormal, normalize(uCameraPosition - vRendered))), 1e-4, 1.0);
    opacity += (1.0 - opacity) * pow(1.0 - nDotV, 5.0);
  }
  outColor = vec4(outputColor(color), opacity);
}
`;
