// A minimal Radiance .hdr (RGBE, new-style run-length scanlines) encoder, and the direction each
// pixel of an equirectangular panorama stands for, as the renderer reads it (three.js's
// orientation, src/shaders/environment-shaders.ts): u = 0.5 + atan(d.z, d.x) / 2π (the centre
// column towards +X, +Z a quarter to its right), v = 0.5 - asin(d.y) / π (the top row up).

/** The unit direction of the centre of pixel (x, y) of a width x height panorama. */
export function pixelDirection(x, y, width, height) {
  const azimuth = ((x + 0.5) / width - 0.5) * 2 * Math.PI;
  const elevation = (0.5 - (y + 0.5) / height) * Math.PI;
  return [Math.cos(elevation) * Math.cos(azimuth), Math.sin(elevation), Math.cos(elevation) * Math.sin(azimuth)];
}

/** The solid angle of a pixel of row y: (2π / width)(π / height) cos(elevation). */
export function pixelSolidAngle(y, width, height) {
  const elevation = (0.5 - (y + 0.5) / height) * Math.PI;
  return ((2 * Math.PI) / width) * (Math.PI / height) * Math.cos(elevation);
}

function rgbe([r, g, b]) {
  const m = Math.max(r, g, b);
  if (m < 1e-32) return [0, 0, 0, 0];
  // m = f * 2^exponent with f in [0.5, 1): the largest channel keeps 8 bits.
  const exponent = Math.floor(Math.log2(m)) + 1;
  const scale = 2 ** (8 - exponent);
  return [Math.min(255, Math.floor(r * scale)), Math.min(255, Math.floor(g * scale)), Math.min(255, Math.floor(b * scale)), exponent + 128];
}

/** What an RGBE pixel decodes to (as src/loaders/hdr-decoder.ts reads it). */
export function decodedRGBE(rgb) {
  const [r, g, b, e] = rgbe(rgb);
  const scale = e === 0 ? 0 : 2 ** (e - 136);
  return [r * scale, g * scale, b * scale];
}

/** One channel of a scanline as new-style runs: repeats of 3 or more as runs, the rest literal. */
function encodeChannel(values, out) {
  let x = 0;
  while (x < values.length) {
    let run = 1;
    while (x + run < values.length && run < 127 && values[x + run] === values[x]) run++;
    if (run >= 3) {
      out.push(128 + run, values[x]);
      x += run;
      continue;
    }
    const start = x;
    while (x < values.length && x - start < 128) {
      if (x + 2 < values.length && values[x] === values[x + 1] && values[x] === values[x + 2]) break;
      x++;
    }
    out.push(x - start, ...values.slice(start, x));
  }
}

/** A width x height .hdr whose pixel (x, y) is `radianceOf(direction, x, y)` (linear RGB). */
export function encodeHDR(title, width, height, radianceOf) {
  const out = [...Buffer.from(`#?RADIANCE\n# planar-mirror: ${title}\nFORMAT=32-bit_rle_rgbe\n\n-Y ${height} +X ${width}\n`, 'ascii')];
  for (let y = 0; y < height; y++) {
    const pixels = [];
    for (let x = 0; x < width; x++) pixels.push(rgbe(radianceOf(pixelDirection(x, y, width, height), x, y)));
    out.push(2, 2, width >> 8, width & 255);
    for (let channel = 0; channel < 4; channel++) encodeChannel(pixels.map((p) => p[channel]), out);
  }
  return Uint8Array.from(out);
}
