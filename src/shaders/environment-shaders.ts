// The image-based light's set-up passes, each drawn once per context (and again when the
// environment changes) into one face and mip level of a cube map by a full-screen triangle:
// the built-in neutral studio or an equirectangular image, and the GGX prefilter that turns a cube into the mip chain the
// lit shader reads (mip k: roughness k / maxLod), as three.js's PMREM does.

/** A triangle covering the viewport, from gl_VertexID (no vertex buffer). */
export const FULLSCREEN_VERTEX = /* glsl */ `#version 300 es
void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
`;

/** The direction of this fragment's texel on cube face uFace (the GL cube map convention). */
const FACE_DIRECTION = /* glsl */ `
uniform int uFace;
uniform float uFaceSize;

vec3 faceDirection() {
  vec2 st = gl_FragCoord.xy / uFaceSize * 2.0 - 1.0;
  float s = st.x;
  float t = st.y;
  vec3 d;
  if (uFace == 0) d = vec3(1.0, -t, -s);
  else if (uFace == 1) d = vec3(-1.0, -t, s);
  else if (uFace == 2) d = vec3(s, 1.0, t);
  else if (uFace == 3) d = vec3(s, -1.0, -t);
  else if (uFace == 4) d = vec3(s, -t, 1.0);
  else d = vec3(-s, -t, -1.0);
  return normalize(d);
}
`;

/**
 * The neutral studio: a grey room, darker below the horizon, lit by four soft rectangular
 * panels (key, fill, top and rim), white, so it tints nothing. Metals and glossy surfaces
 * reflect the panels as highlights; the room itself is dim, so the sun (which casts the
 * shadows) models the shapes, as a key light does in a studio.
 */
export const STUDIO_FRAGMENT = /* glsl */ `#version 300 es
precision highp float;
${FACE_DIRECTION}
out vec4 outColor;

// A rectangle of radiance facing the centre, seen in direction c, half-sizes (hu, hv) on the
// plane at distance 1, edges softened over 'soft'.
vec3 panel(vec3 d, vec3 c, vec3 up, vec2 halfSize, float soft, float radiance) {
  float dc = dot(d, c);
  if (dc <= 0.0) return vec3(0.0);
  vec3 p = d / dc - c;
  vec3 u = normalize(cross(up, c));
  vec3 v = cross(c, u);
  float x = abs(dot(p, u));
  float y = abs(dot(p, v));
  float inside = smoothstep(halfSize.x, halfSize.x - soft, x) * smoothstep(halfSize.y, halfSize.y - soft, y);
  return vec3(radiance * inside);
}

void main() {
  vec3 d = faceDirection();
  vec3 up = vec3(0.0, 1.0, 0.0);
  // The room: a dim floor, walls brightening towards the ceiling.
  vec3 color = mix(vec3(0.05), vec3(0.2), smoothstep(-0.25, 0.7, d.y));
  color += panel(d, normalize(vec3(0.55, 0.55, 0.62)), up, vec2(0.45, 0.3), 0.08, 6.0);
  color += panel(d, normalize(vec3(-0.85, 0.3, 0.35)), up, vec2(0.35, 0.5), 0.1, 1.5);
  color += panel(d, vec3(0.0, 1.0, 0.0), vec3(0.0, 0.0, 1.0), vec2(0.6, 0.6), 0.15, 2.0);
  color += panel(d, normalize(vec3(0.1, 0.35, -1.0)), up, vec2(0.6, 0.15), 0.05, 3.0);
  outColor = vec4(color, 1.0);
}
`;

/**
 * An equirectangular image as the source cube, in three.js's orientation (which model-viewer and
 * most panoramas' authors assume): direction d reads the image at u = 0.5 + atan(d.z, d.x) / 2π
 * (the image's centre column lies towards +X, +Z a quarter to its right, −Z a quarter to its
 * left), v = 0.5 − asin(d.y) / π (the top row is +Y, straight up).
 */
export const EQUIRECT_FRAGMENT = /* glsl */ `#version 300 es
precision highp float;
${FACE_DIRECTION}
uniform sampler2D uImage;
out vec4 outColor;

const float PI = 3.14159265359;

void main() {
  vec3 d = faceDirection();
  vec2 uv = vec2(0.5 + atan(d.z, d.x) / (2.0 * PI), 0.5 - asin(clamp(d.y, -1.0, 1.0)) / PI);
  outColor = vec4(textureLod(uImage, uv, 0.0).rgb, 1.0);
}
`;

/**
 * One mip level of the prefiltered cube: the source (with its own mip chain) integrated over
 * the GGX lobe of uRoughness about this texel's direction (n = v = r), with SAMPLES Hammersley
 * samples read from the source mip whose texels match each sample's solid angle (filtered
 * importance sampling), so few samples give a smooth result. Roughness 0 copies the source.
 */
export const PREFILTER_FRAGMENT = /* glsl */ `#version 300 es
precision highp float;
${FACE_DIRECTION}
uniform samplerCube uSource;
uniform float uSourceSize;
uniform float uRoughness;
out vec4 outColor;

const int SAMPLES = 48;
const float PI = 3.14159265359;

vec2 hammersley(uint i) {
  uint bits = i;
  bits = (bits << 16u) | (bits >> 16u);
  bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
  bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
  bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
  bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
  return vec2(float(i) / float(SAMPLES), float(bits) * 2.3283064365386963e-10);
}

void main() {
  vec3 n = faceDirection();
  if (uRoughness <= 0.0) {
    outColor = vec4(textureLod(uSource, n, 0.0).rgb, 1.0);
    return;
  }
  float alpha = max(uRoughness * uRoughness, 0.002);
  float a2 = alpha * alpha;
  vec3 helper = abs(n.y) < 0.999 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
  vec3 tx = normalize(cross(helper, n));
  vec3 ty = cross(n, tx);
  float texelSolidAngle = 4.0 * PI / (6.0 * uSourceSize * uSourceSize);
  vec3 sum = vec3(0.0);
  float weight = 0.0;
  for (int i = 0; i < SAMPLES; i++) {
    vec2 xi = hammersley(uint(i));
    float cosTheta = sqrt((1.0 - xi.y) / (1.0 + (a2 - 1.0) * xi.y));
    float sinTheta = sqrt(max(0.0, 1.0 - cosTheta * cosTheta));
    float phi = 2.0 * PI * xi.x;
    vec3 h = tx * (sinTheta * cos(phi)) + ty * (sinTheta * sin(phi)) + n * cosTheta;
    vec3 l = 2.0 * dot(n, h) * h - n;
    float nDotL = dot(n, l);
    if (nDotL <= 0.0) continue;
    float f = cosTheta * cosTheta * (a2 - 1.0) + 1.0;
    float pdf = a2 / (PI * f * f) / 4.0;
    float lod = max(0.5 * log2(1.0 / (float(SAMPLES) * pdf + 1e-4) / texelSolidAngle), 0.0);
    sum += textureLod(uSource, l, lod).rgb * nDotL;
    weight += nDotL;
  }
  outColor = vec4(sum / max(weight, 1e-4), 1.0);
}
`;
