// background="environment": the environment drawn behind everything, in every pass (the main
// view and each reflection, where the mirror shows the sky it faces). A full-screen triangle at
// the far plane; each pixel looks the environment up along its view ray, unprojected into
// rendered space and taken back to the world through the pass's reflection. With skybox-height
// the ray is followed, in the world, to the ground-projected sky's floor or dome
// (scene/ground-projection.ts, whose groundProjectedDirection is this function in TypeScript).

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
uniform mat4 uWorldFromRendered; // inverse of the pass's reflection
uniform mat3 uEnvironmentFromWorld;
uniform vec4 uGroundCenter;      // xyz: the projection's centre (world), w: the dome's radius
uniform float uGroundHeight;     // the centre's height above the ground; 0: no projection
${OUTPUT_CHUNK}
out vec4 outColor;

// Where the world ray leaves the sphere cut by the ground (entering through the ground, as a
// floor mirror's mirrored rays do, is not leaving), as a direction from the centre.
vec3 groundProjected(vec3 origin, vec3 direction) {
  vec3 o = origin - uGroundCenter.xyz;
  float b = dot(o, direction);
  float discriminant = b * b - (dot(o, o) - uGroundCenter.w * uGroundCenter.w);
  if (discriminant < 0.0) return direction;
  float t = -b + sqrt(discriminant);
  if (t <= 0.0) return direction;
  if (direction.y < 0.0) {
    float ground = (-uGroundHeight - o.y) / direction.y;
    if (ground > 0.0) t = min(t, ground);
  }
  return normalize(o + t * direction);
}

void main() {
  // Any point on the pixel's ray will do: the one on the near plane (z = -1 in clip space).
  vec4 point = uRenderedFromClip * vec4(vNdc, -1.0, 1.0);
  vec3 rendered = normalize(point.xyz / point.w - uCameraPosition);
  vec3 direction;
  if (uGroundHeight > 0.0) {
    vec3 origin = (uWorldFromRendered * vec4(uCameraPosition, 1.0)).xyz;
    vec3 world = normalize(mat3(uWorldFromRendered) * rendered);
    direction = uEnvironmentFromWorld * groundProjected(origin, world);
  } else {
    direction = uEnvironmentFrame * rendered;
  }
  vec3 radiance = textureLod(uEnvironment, direction, uBlur).rgb * uEnvironmentIntensity;
  outColor = vec4(outputColor(radiance), 1.0);
}
`;
