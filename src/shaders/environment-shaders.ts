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
 * left), v = 0.5 − asin(d.y) / π (the top row is +Y, straight up). Four bilinear taps a quarter
 * of a cube texel about its centre, from the image's first mip whose pixels are at least half the
 * texel's angle: the taps then fall at most a pixel apart, and their tents sum to the same
 * everywhere (a small bright source, a sun, keeps its energy in the cube wherever it lies).
 */
export const EQUIRECT_FRAGMENT = /* glsl */ `#version 300 es
precision highp float;
${FACE_DIRECTION}
uniform sampler2D uImage;
uniform float uImageHeight;
out vec4 outColor;

const float PI = 3.14159265359;

vec3 panorama(vec3 d, float lod) {
  d = normalize(d);
  vec2 uv = vec2(0.5 + atan(d.z, d.x) / (2.0 * PI), 0.5 - asin(clamp(d.y, -1.0, 1.0)) / PI);
  return textureLod(uImage, uv, lod).rgb;
}

void main() {
  vec3 d = faceDirection();
  vec3 dx = dFdx(d);
  vec3 dy = dFdy(d);
  // The texel's angle over a pixel's (pi / height): the taps, half a texel apart, read a whole mip
  // whose pixels are at least that wide (trilinear between two would undersample the finer one).
  float lod = max(ceil(log2(max(length(dx), length(dy)) * uImageHeight / PI) - 1.0), 0.0);
  dx *= 0.25;
  dy *= 0.25;
  vec3 color = panorama(d - dx - dy, lod) + panorama(d + dx - dy, lod) + panorama(d - dx + dy, lod) + panorama(d + dx + dy, lod);
  outColor = vec4(color * 0.25, 1.0);
}
`;

/**
 * The sharper levels of the prefiltered cube: the source (with its own mip chain) integrated over
 * the GGX lobe of uRoughness about this texel's direction (n = v = r), with uSamples Hammersley
 * samples read from the source mip whose texels match each sample's solid angle, half a level
 * blurrier (filtered importance sampling, as three.js's PMREM), so few samples give a smooth
 * result. Roughness 0 copies the source.
 */
export const PREFILTER_FRAGMENT = /* glsl */ `#version 300 es
precision highp float;
${FACE_DIRECTION}
uniform samplerCube uSource;
uniform float uSourceSize;
uniform float uRoughness;
uniform int uSamples;
out vec4 outColor;

const float PI = 3.14159265359;

vec2 hammersley(uint i) {
  uint bits = i;
  bits = (bits << 16u) | (bits >> 16u);
  bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
  bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
  bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
  bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
  return vec2(float(i) / float(uSamples), float(bits) * 2.3283064365386963e-10);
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
  for (int i = 0; i < uSamples; i++) {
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
    float lod = max(0.5 * log2(1.0 / (float(uSamples) * pdf + 1e-4) / texelSolidAngle) + 0.5, 0.0);
    sum += textureLod(uSource, l, lod).rgb * nDotL;
    weight += nDotL;
  }
  outColor = vec4(sum / max(weight, 1e-4), 1.0);
}
`;

/**
 * The roughest levels of the prefiltered cube (as three.js's PMREM makes them): every texel of
 * the source's small mip uSourceLod (uSourceTexels a side) weighed by the GGX lobe of uRoughness
 * about this texel's direction, its n·l and its solid angle: no samples, so a sun gives neither
 * fireflies nor bands. At roughness 1 the lobe (D = 1/π, n = v) is the cosine: this level is then
 * the irradiance over π, exactly Lambert's, which the diffuse light reads. Opposite texels are
 * paired: only the one in n's hemisphere counts.
 */
export const INTEGRATE_FRAGMENT = /* glsl */ `#version 300 es
precision highp float;
${FACE_DIRECTION}
uniform samplerCube uSource;
uniform float uSourceLod;
uniform int uSourceTexels;    // a uniform, so the loops are not unrolled
uniform float uRoughness;
out vec4 outColor;

void main() {
  vec3 n = faceDirection();
  float alpha = uRoughness * uRoughness;
  float a2 = alpha * alpha;
  float texel = 2.0 / float(uSourceTexels);
  vec3 sum = vec3(0.0);
  float total = 0.0;
  for (int face = 0; face < 3; face++) {
    for (int y = 0; y < uSourceTexels; y++) {
      for (int x = 0; x < uSourceTexels; x++) {
        vec2 st = (vec2(x, y) + 0.5) * texel - 1.0;
        vec3 l = face == 0 ? vec3(1.0, st) : (face == 1 ? vec3(st.x, 1.0, st.y) : vec3(st, 1.0));
        float inverseDistance = inversesqrt(1.0 + dot(st, st));
        float nDotL = dot(n, l);
        l *= nDotL < 0.0 ? -1.0 : 1.0;
        nDotL = abs(nDotL) * inverseDistance;
        // With n = v, (n.h)^2 = (1 + n.l) / 2: D's denominator; the texel's solid angle is
        // inverseDistance^3 times a constant that cancels in the normalisation.
        float d = 1.0 + a2 + (a2 - 1.0) * nDotL;
        float w = nDotL * inverseDistance * inverseDistance * inverseDistance / (d * d);
        sum += textureLod(uSource, l, uSourceLod).rgb * w;
        total += w;
      }
    }
  }
  outColor = vec4(sum / total, 1.0);
}
`;
