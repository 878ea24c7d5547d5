// The one lit program every built-in object uses, in every colour pass: main, reflected at any
// depth, and the mirrors' own surfaces. Positions go model -> world (unreflected: the shadow
// lookup uses it) -> rendered (after the product of reflections: lighting and discard clipping
// use it, since the pass's discard plane is the mirror's plane in rendered space) -> clip.

export const LIT_VERTEX = /* glsl */ `#version 300 es
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;

uniform mat4 uModel;
uniform mat3 uNormalMatrix;
uniform mat4 uReflection;
uniform mat4 uViewProjection;
uniform mat4 uShadowMatrix;

out vec3 vRendered;
out vec3 vNormal;
out vec4 vShadow;

void main() {
  vec4 world = uModel * vec4(position, 1.0);
  vec4 rendered = uReflection * world;
  vRendered = rendered.xyz;
  // A reflection is orthogonal, so its linear part is its own inverse transpose.
  vNormal = mat3(uReflection) * (uNormalMatrix * normal);
  // Shadows are looked up at the unreflected position, in the original light's map.
  vShadow = uShadowMatrix * world;
  gl_Position = uViewProjection * rendered;
}
`;

export const LIT_FRAGMENT = /* glsl */ `#version 300 es
precision highp float;
precision highp sampler2DShadow;

in vec3 vRendered;
in vec3 vNormal;
in vec4 vShadow;

uniform vec4 uColor;          // linear rgb, alpha = surface opacity
uniform vec3 uSpecular;
uniform float uShininess;
uniform float uFresnel;       // 1: opacity rises towards grazing angles
uniform vec3 uCameraPosition; // rendered space
uniform vec3 uLightDirection; // towards the light, rendered space (reflected with the scene)
uniform vec3 uLightColor;
uniform vec3 uSkyColor;
uniform vec3 uGroundColor;
uniform vec3 uUp;             // rendered-space up, for the hemisphere light
uniform vec4 uClipPlane;      // rendered space; fragments with dot < 0 are discarded
uniform float uShadows;
uniform float uShadowTexel;
uniform sampler2DShadow uShadowMap;

out vec4 outColor;

float shadowFactor() {
  if (uShadows < 0.5) return 1.0;
  vec3 coord = vShadow.xyz / vShadow.w;
  if (coord.x < 0.0 || coord.x > 1.0 || coord.y < 0.0 || coord.y > 1.0 || coord.z > 1.0) return 1.0;
  // A 3x3 box of hardware-filtered comparisons (a soft, stable PCF edge) in four taps: per axis
  // the nine taps weigh texel columns base-1 .. base+2 by (1 - f, 1, 1, f), which two bilinear
  // taps reproduce, (1 - f, 1) at base - 1 + 1 / (2 - f) and (1, f) at base + 1 + f / (1 + f).
  vec2 texel = coord.xy / uShadowTexel - 0.5;
  vec2 base = floor(texel);
  vec2 f = texel - base;
  vec2 w0 = 2.0 - f;
  vec2 w1 = 1.0 + f;
  vec2 p0 = (base - 0.5 + 1.0 / w0) * uShadowTexel;
  vec2 p1 = (base + 1.5 + f / w1) * uShadowTexel;
  float z = coord.z - 0.0015;
  float sum = w0.x * w0.y * texture(uShadowMap, vec3(p0.x, p0.y, z))
    + w1.x * w0.y * texture(uShadowMap, vec3(p1.x, p0.y, z))
    + w0.x * w1.y * texture(uShadowMap, vec3(p0.x, p1.y, z))
    + w1.x * w1.y * texture(uShadowMap, vec3(p1.x, p1.y, z));
  return sum / 9.0;
}

void main() {
#ifdef CLIP_DISCARD
  if (dot(uClipPlane, vec4(vRendered, 1.0)) < 0.0) discard;
#endif
  vec3 n = normalize(vNormal);
  vec3 toEye = normalize(uCameraPosition - vRendered);
  // Two-sided: a back face seen through an opening is lit from its visible side.
  if (!gl_FrontFacing) n = -n;
  float diffuse = max(dot(n, uLightDirection), 0.0);
  vec3 halfway = normalize(uLightDirection + toEye);
  float specular = diffuse > 0.0 ? pow(max(dot(n, halfway), 0.0), uShininess) : 0.0;
  // Faces turned from the light get neither diffuse nor specular: skip the nine shadow taps.
  float lit = diffuse > 0.0 ? shadowFactor() : 1.0;
  vec3 hemisphere = mix(uGroundColor, uSkyColor, 0.5 + 0.5 * dot(n, uUp));
  vec3 color = uColor.rgb * (hemisphere + uLightColor * diffuse * lit) + uSpecular * uLightColor * specular * lit;
  float alpha = uColor.a;
  if (uFresnel > 0.5) alpha += (1.0 - alpha) * pow(1.0 - clamp(abs(dot(n, toEye)), 0.0, 1.0), 5.0);
  // Linear to sRGB with a simple tone curve, so bright highlights do not clip harshly.
  color = color / (1.0 + color * 0.15);
  outColor = vec4(pow(color, vec3(1.0 / 2.2)), alpha);
}
`;

/**
 * The lit fragment shader for passes with a discard plane (clipping="discard"). Only those use
 * it: a shader that can discard makes the rasterizer test depth and stencil after shading
 * instead of before, so every other pass uses {@link LIT_FRAGMENT}, which never discards.
 */
export const LIT_FRAGMENT_DISCARD = LIT_FRAGMENT.replace('#version 300 es\n', '#version 300 es\n#define CLIP_DISCARD\n');
