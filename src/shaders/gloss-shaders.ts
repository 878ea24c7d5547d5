// Glossy mirrors (src/render/glossy-pass.ts): the mirror's reflected pixels, copied to a gloss
// target, become a Gaussian pyramid, and the composite reads from it per pixel with the blur
// radius of the reflected point there (src/math/glossy-blur.ts has the model and its tests).
// Every pass is one full-screen triangle: the viewport and the stencil choose its pixels.

export const GLOSS_VERTEX = /* glsl */ `#version 300 es
void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)) * 2.0 - 1.0;
  gl_Position = vec4(p, 0.0, 1.0);
}
`;

/** The copy's pixels outside the mirror (stencil not equal to its level): colour and weight 0. */
export const GLOSS_CUT_FRAGMENT = /* glsl */ `#version 300 es
precision mediump float;
layout(location = 0) out vec4 outColor;
layout(location = 1) out vec4 outWeight;
void main() {
  outColor = vec4(0.0);
  outWeight = vec4(0.0);
}
`;

/** The taps of one pyramid step, as glossy-blur.ts's gaussianPairs folds them (GLOSS_KERNEL_PAIRS + 1). */
export const GLOSS_TAPS = 4;

/**
 * One half of a pyramid step: a 1-D Gaussian along uDirection, reading colour and weight at
 * uLod and writing them at the output's resolution (uScale source texels per output texel).
 * Taps are clamped to the valid region of the source, so nothing from beyond the mirror's
 * rectangle (another mirror's, an older frame's) is read.
 */
export const GLOSS_BLUR_FRAGMENT = /* glsl */ `#version 300 es
precision highp float;
uniform sampler2D uColor;
uniform sampler2D uWeight;
uniform float uLod;
uniform vec2 uSourceSize;   // the source level's size in texels
uniform vec2 uScale;        // source texels per output texel: (2, 1) or (1, 2)
uniform vec2 uDirection;    // (1, 0) or (0, 1)
uniform vec2 uLow;          // the valid region of the source, in its texels
uniform vec2 uHigh;
uniform float uOffsets[${GLOSS_TAPS}];
uniform float uWeights[${GLOSS_TAPS}];
layout(location = 0) out vec4 outColor;
layout(location = 1) out vec4 outWeight;

void tap(vec2 at, float weight, inout vec4 color, inout float mask) {
  vec2 uv = clamp(at, uLow + 0.5, uHigh - 0.5) / uSourceSize;
  color += textureLod(uColor, uv, uLod) * weight;
  mask += textureLod(uWeight, uv, uLod).r * weight;
}

void main() {
  vec2 center = gl_FragCoord.xy * uScale;
  vec4 color = vec4(0.0);
  float mask = 0.0;
  tap(center, uWeights[0], color, mask);
  for (int i = 1; i < ${GLOSS_TAPS}; i++) {
    vec2 offset = uDirection * uOffsets[i];
    tap(center + offset, uWeights[i], color, mask);
    tap(center - offset, uWeights[i], color, mask);
  }
  outColor = color;
  outWeight = vec4(mask, 0.0, 0.0, 1.0);
}
`;

/**
 * The composite, drawn over the mirror's pixels (stencil equal to its level): each pixel's
 * blur σ from its reflected point's distance to the mirror plane (glossBlurRadius ·
 * GLOSS_SIGMA_PER_RADIUS), read from the pyramid between the two levels around σ
 * (glossLevel), each level's colour divided by its weight.
 */
export const GLOSS_COMPOSITE_FRAGMENT = /* glsl */ `#version 300 es
precision highp float;
uniform sampler2D uColor;
uniform sampler2D uWeight;
uniform highp sampler2D uDepth;
uniform vec2 uSize;               // the target's level-0 size
uniform vec2 uViewport;           // the view's size in pixels
uniform vec2 uLow;                // the mirror's rectangle, in pixels
uniform vec2 uHigh;
uniform mat4 uRenderedFromClip;   // inverse of the reflected level's view-projection
uniform vec4 uPlane;              // the mirror in rendered space, normal towards the eye
uniform vec3 uEye;
uniform vec3 uForward;
uniform float uEyeHeight;         // uPlane at the eye, > 0
uniform float uSigmaScale;        // tan θ · f · GLOSS_SIGMA_PER_RADIUS
uniform float uLevels;            // the highest level made
out vec4 outColor;

vec3 unproject(vec2 ndc, float z) {
  vec4 p = uRenderedFromClip * vec4(ndc, z, 1.0);
  return p.xyz / p.w;
}

vec4 level(float k, vec4 sharp) {
  float scale = exp2(-k);
  vec2 low = floor(uLow * scale) + 0.5;
  vec2 high = ceil(uHigh * scale) - 0.5;
  vec2 uv = clamp(gl_FragCoord.xy * scale, low, high) / (uSize * scale);
  vec4 color = textureLod(uColor, uv, k);
  float weight = textureLod(uWeight, uv, k).r;
  // Almost nothing of the mirror under the kernel (a sliver at its edge): the sharp pixel.
  return weight > 0.02 ? color / weight : sharp;
}

void main() {
  ivec2 texel = ivec2(gl_FragCoord.xy);
  vec4 sharp = texelFetch(uColor, texel, 0);
  float depth = texelFetch(uDepth, texel, 0).r;
  vec2 ndc = gl_FragCoord.xy / uViewport * 2.0 - 1.0;
  // The pixel's ray: from the eye through the point the pass clips at (on the mirror plane,
  // for an oblique projection; on the near plane otherwise), in front of the eye either way.
  vec3 ray = normalize(unproject(ndc, -1.0) - uEye);
  float cosOffAxis = max(dot(ray, uForward), 1e-3);
  float share = 1.0;
  if (depth < 1.0) {
    vec3 p = unproject(ndc, depth * 2.0 - 1.0);
    float h = max(-(dot(uPlane.xyz, p) + uPlane.w), 0.0);
    share = h / (h + uEyeHeight);
  }
  float sigma = uSigmaScale * share / cosOffAxis;
  float lod = min(sigma <= 2.0 ? sigma * 0.5 : log2(sigma), uLevels);
  float k = floor(lod);
  float t = lod - k;
  vec4 lower = k < 0.5 ? sharp : level(k, sharp);
  vec4 upper = t > 0.0 ? level(min(k + 1.0, uLevels), sharp) : lower;
  outColor = mix(lower, upper, t);
}
`;
