// Writes the playground's sample environment-images (256 x 128 equirectangular Radiance RGBE,
// run-length encoded), also used by the browser tests:
// - public/environments/sunset.hdr, an outdoor sunset (below);
// - public/environments/softbox.hdr, a photo studio: a dim neutral room, a large softbox above
//   and in front of the default camera's view, a narrow strip light to the left, a warm bounce
//   card to the right (product-shot lighting, the kind the built-in studio approximates).
// A deep blue zenith fading to an orange horizon, a dark warm ground, and a sun disc about
// 3° across, 11° up, behind and to the right of the default camera (radiance ~60: it shows as a
// highlight on metals). Direction d <-> pixel as the renderer reads it (three.js's orientation,
// scripts/rgbe.mjs): u = 0.5 + atan(d.z, d.x) / 2π, v = 0.5 - asin(d.y) / π. The scenes are
// described by world direction, so they look as they did before the orientation changed (#31).
// Run: node scripts/make-sample-hdr.mjs
import { writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { encodeHDR } from './rgbe.mjs';

const WIDTH = 256;
const HEIGHT = 128;
const SUN = normalize([0.5, 0.2, 0.85]);

function normalize([x, y, z]) {
  const length = Math.hypot(x, y, z);
  return [x / length, y / length, z / length];
}

const mix = (a, b, t) => a.map((v, i) => v + (b[i] - v) * t);
const smoothstep = (a, b, x) => {
  const t = Math.min(1, Math.max(0, (x - a) / (b - a)));
  return t * t * (3 - 2 * t);
};

/** Linear radiance seen in direction d. */
function radiance(d) {
  const horizon = [1.6, 0.6, 0.2];
  const zenith = [0.08, 0.12, 0.35];
  const ground = [0.12, 0.07, 0.05];
  let color = d[1] >= 0 ? mix(horizon, zenith, smoothstep(0, 0.6, d[1]) ** 0.7) : mix(horizon, ground, smoothstep(0, 0.08, -d[1]));
  const cosine = d[0] * SUN[0] + d[1] * SUN[1] + d[2] * SUN[2];
  const angle = Math.acos(Math.min(1, cosine));
  const disc = smoothstep(0.03, 0.024, angle);
  const glow = Math.exp(-angle * 6) * 0.8;
  color = color.map((v, i) => v + [60, 42, 20][i] * disc + [1.2, 0.6, 0.2][i] * glow);
  return color;
}

/** Linear radiance of the studio: rectangles of light on a dim neutral room. */
function softboxRadiance(d) {
  let color = mix([0.05, 0.05, 0.055], [0.2, 0.2, 0.21], smoothstep(-0.4, 0.6, d[1]));
  // Angles about the default camera's view (towards -Z), as the studio was designed.
  const azimuth = Math.atan2(d[0], -d[2]);
  const elevation = Math.asin(Math.max(-1, Math.min(1, d[1])));
  // Soft-edged rectangles in (azimuth, elevation), radiance per channel.
  const box = (a0, a1, e0, e1, rgb) => {
    const inside = smoothstep(a0 - 0.03, a0 + 0.03, azimuth) * smoothstep(a1 + 0.03, a1 - 0.03, azimuth)
      * smoothstep(e0 - 0.03, e0 + 0.03, elevation) * smoothstep(e1 + 0.03, e1 - 0.03, elevation);
    color = color.map((v, i) => v + rgb[i] * inside);
  };
  box(-0.6, 0.6, 0.7, 1.2, [9, 9, 9]);
  box(-2.2, -1.9, -0.2, 0.9, [6, 6.3, 7]);
  box(1.5, 2.3, -0.3, 0.5, [1.4, 1.1, 0.8]);
  return color;
}

for (const [name, title, radianceOf] of [['sunset', 'a sunset', radiance], ['softbox', 'a softbox studio', softboxRadiance]]) {
  const target = fileURLToPath(new URL(`../public/environments/${name}.hdr`, import.meta.url));
  const bytes = encodeHDR(`sample: ${title}`, WIDTH, HEIGHT, radianceOf);
  writeFileSync(target, bytes);
  console.log(`wrote ${target}: ${bytes.length} bytes`);
}
