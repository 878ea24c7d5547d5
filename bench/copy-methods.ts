// npm run bench:copy (bench/copy-methods.mjs), issue #14: the cheapest way to get frames from ONE
// WebGL2 context onto several on-screen canvases. Method and figures: bench/COPY-METHODS.md.
// ?rounds=3&warm=5&frames=30&heavyWarm=2&heavyFrames=8&paced=30
// Each round runs every method on every layout and workload, the methods' order turned by one
// each round (this machine drifts). A timed frame: every element's GL draw and copy, then a
// one-pixel read-back of every destination, in one task. A paced frame: the same without the
// read-back, one per requestAnimationFrame, so the compositor's share shows as well.
import { createWebGL2Context } from '../src/gl/context.js';

type Size = readonly [width: number, height: number];

interface Layout {
  readonly id: string;
  readonly label: string;
  readonly sizes: readonly Size[];
  /** Grid cell and columns the destinations are laid out in (CSS px = canvas px). */
  readonly cell: Size;
  readonly columns: number;
}

const repeat = (n: number, size: (i: number) => Size): Size[] => Array.from({ length: n }, (_, i) => size(i));

const LAYOUTS: readonly Layout[] = [
  { id: '8x320x240', label: '8 elements of 320x240', sizes: repeat(8, () => [320, 240]), cell: [320, 240], columns: 4 },
  {
    id: '8mixed',
    label: '8 elements, 320x240 and 240x320 in turn (the same pixels; each size differs from the last)',
    sizes: repeat(8, (i) => (i % 2 === 0 ? [320, 240] : [240, 320])),
    cell: [320, 320],
    columns: 4,
  },
  { id: '1x960x540', label: '1 element of 960x540', sizes: [[960, 540]], cell: [960, 540], columns: 1 },
];

const WORKLOADS = [
  { id: 'light', label: 'clear + 1 full-screen triangle, flat colour', layers: 1 },
  { id: 'heavy', label: 'clear + 50 full-screen triangles, flat colour', layers: 50 },
] as const;

/** The shared canvas of A+: larger than every element, as on a page that also holds a bigger one. */
const BIG: Size = [1280, 720];

const VERTEX = /* glsl */ `#version 300 es
void main() {
  // One triangle over the viewport, from the vertex id alone: (-1,-1), (3,-1), (-1,3).
  gl_Position = vec4(float((gl_VertexID & 1) << 2) - 1.0, float((gl_VertexID & 2) << 1) - 1.0, 0.0, 1.0);
}`;
const FRAGMENT = /* glsl */ `#version 300 es
precision mediump float;
uniform vec4 u_color;
out vec4 color;
void main() { color = u_color; }`;

// Element i's colour in frame f (bytes): the last layer draws it, the read-back checks it, so a
// copy of the wrong frame or the wrong corner counts as a mismatch.
const red = (i: number): number => 40 + 24 * i;
const green = (f: number): number => f & 255;
const blue = (i: number, f: number): number => (37 * i + 11 * f) & 255;
const matches = (d: Uint8ClampedArray, i: number, f: number): boolean =>
  Math.abs(d[0]! - red(i)) <= 1 && Math.abs(d[1]! - green(f)) <= 1 && Math.abs(d[2]! - blue(i, f)) <= 1 && d[3] === 255;

/** A WebGL2 context with the shared context's attributes (src/gl/shared-context.ts) and the test workload. */
class GlSource<C extends HTMLCanvasElement | OffscreenCanvas> {
  private readonly gl: WebGL2RenderingContext;
  private readonly color: WebGLUniformLocation;

  constructor(readonly canvas: C) {
    const gl = createWebGL2Context(canvas, { antialias: false });
    const program = gl.createProgram();
    for (const [type, source] of [[gl.VERTEX_SHADER, VERTEX], [gl.FRAGMENT_SHADER, FRAGMENT]] as const) {
      const shader = gl.createShader(type)!;
      gl.shaderSource(shader, source);
      gl.compileShader(shader);
      gl.attachShader(program, shader);
    }
    gl.linkProgram(program);
    if (!gl.getProgramParameter(program, gl.LINK_STATUS)) throw new Error(`copy-methods: ${gl.getProgramInfoLog(program)}`);
    gl.useProgram(program);
    this.color = gl.getUniformLocation(program, 'u_color')!;
    gl.bindVertexArray(gl.createVertexArray());
    // Each frame lies in the bottom-left w x h (GL's origin), as the element's does.
    gl.enable(gl.SCISSOR_TEST);
    gl.clearColor(1, 0, 1, 1);
    this.gl = gl;
  }

  /** Resizes the drawing buffer where it differs (setting a canvas's size reallocates it). */
  fit(width: number, height: number): void {
    if (this.canvas.width !== width) this.canvas.width = width;
    if (this.canvas.height !== height) this.canvas.height = height;
  }

  /** Element `i`'s frame `f` in the bottom-left `w` x `h`: `layers` full-screen triangles. */
  draw(w: number, h: number, layers: number, i: number, f: number): void {
    const gl = this.gl;
    gl.viewport(0, 0, w, h);
    gl.scissor(0, 0, w, h);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT | gl.STENCIL_BUFFER_BIT);
    for (let k = 1; k < layers; k++) {
      gl.uniform4f(this.color, k / layers, 0.5, 0.5, 1);
      gl.drawArrays(gl.TRIANGLES, 0, 3);
    }
    gl.uniform4f(this.color, red(i) / 255, green(f) / 255, blue(i, f) / 255, 1);
    gl.drawArrays(gl.TRIANGLES, 0, 3);
  }
}

/** One layout's on-screen canvases: a 2D set (drawImage) above a 'bitmaprenderer' set (ImageBitmap). */
class Destinations {
  readonly root = document.createElement('div');
  readonly flat: CanvasRenderingContext2D[] = [];
  readonly bitmap: ImageBitmapRenderingContext[] = [];
  readonly bitmapCanvases: HTMLCanvasElement[] = [];
  /** The shared canvas's size in A: grown to the largest element (src/gl/shared-context.ts). */
  readonly grown: Size;
  /** D's bitmaps in flight, reused. */
  readonly pending: Promise<ImageBitmap>[] = [];

  constructor(readonly layout: Layout) {
    const { sizes, cell, columns } = layout;
    const rows = Math.ceil(sizes.length / columns);
    sizes.forEach(([w, h], i) => {
      for (const set of [0, 1]) {
        const canvas = document.createElement('canvas');
        canvas.width = w;
        canvas.height = h;
        canvas.style.left = `${(i % columns) * cell[0]}px`;
        canvas.style.top = `${(set * rows + Math.floor(i / columns)) * cell[1]}px`;
        this.root.append(canvas);
        if (set === 0) {
          const context = canvas.getContext('2d')!;
          // As the element does: the frame replaces the previous one, alpha included.
          context.globalCompositeOperation = 'copy';
          this.flat.push(context);
        } else {
          this.bitmap.push(canvas.getContext('bitmaprenderer')!);
          this.bitmapCanvases.push(canvas);
        }
      }
    });
    this.grown = [Math.max(...sizes.map((s) => s[0])), Math.max(...sizes.map((s) => s[1]))];
    this.root.hidden = true;
    document.body.append(this.root);
  }
}

const sameSizes = (l: Layout): boolean => l.sizes.every(([w, h]) => w === l.sizes[0]![0] && h === l.sizes[0]![1]);

const grown = new GlSource(document.createElement('canvas'));
const big = new GlSource(document.createElement('canvas'));
big.fit(...BIG);
const exact = new GlSource(document.createElement('canvas'));
const offscreen = new GlSource(new OffscreenCanvas(1, 1));
// A bitmaprenderer canvas has no getImageData: its pixel is drawn into this 1 x 1 2D canvas.
const probe = (() => {
  const canvas = document.createElement('canvas');
  canvas.width = 1;
  canvas.height = 1;
  const context = canvas.getContext('2d', { willReadFrequently: true })!;
  context.globalCompositeOperation = 'copy';
  return context;
})();

function readFlat(d: Destinations, f: number): number {
  let bad = 0;
  for (let i = 0; i < d.flat.length; i++) if (!matches(d.flat[i]!.getImageData(0, 0, 1, 1).data, i, f)) bad++;
  return bad;
}

function readBitmaps(d: Destinations, f: number): number {
  let bad = 0;
  for (let i = 0; i < d.bitmapCanvases.length; i++) {
    probe.drawImage(d.bitmapCanvases[i]!, 0, 0, 1, 1, 0, 0, 1, 1);
    if (!matches(probe.getImageData(0, 0, 1, 1).data, i, f)) bad++;
  }
  return bad;
}

/** A, A+, A=: each element drawn in the source's bottom-left corner and drawImage'd into its 2D canvas. */
function drawImageAll(src: GlSource<HTMLCanvasElement>, d: Destinations, layers: number, f: number, read: boolean, fit: boolean): number {
  const sizes = d.layout.sizes;
  for (let i = 0; i < sizes.length; i++) {
    const [w, h] = sizes[i]!;
    if (fit) src.fit(w, h);
    src.draw(w, h, layers, i, f);
    d.flat[i]!.drawImage(src.canvas, 0, src.canvas.height - h, w, h, 0, 0, w, h);
  }
  return read ? readFlat(d, f) : 0;
}

/** B, C: each element drawn on the OffscreenCanvas, its drawing buffer handed over as an ImageBitmap. */
function transferAll(d: Destinations, layers: number, f: number, read: boolean, resize: boolean): number {
  const sizes = d.layout.sizes;
  const canvas = offscreen.canvas;
  if (!resize) offscreen.fit(...sizes[0]!);
  for (let i = 0; i < sizes.length; i++) {
    const [w, h] = sizes[i]!;
    if (resize) {
      // What code that sizes the canvas to each element does: assigned every time.
      canvas.width = w;
      canvas.height = h;
    }
    offscreen.draw(w, h, layers, i, f);
    d.bitmap[i]!.transferFromImageBitmap(canvas.transferToImageBitmap());
  }
  return read ? readBitmaps(d, f) : 0;
}

/** D: createImageBitmap of each element's corner of A's canvas, shown when all have resolved. */
async function createBitmapsAll(d: Destinations, layers: number, f: number, read: boolean): Promise<number> {
  const sizes = d.layout.sizes;
  grown.fit(...d.grown);
  const height = grown.canvas.height;
  for (let i = 0; i < sizes.length; i++) {
    const [w, h] = sizes[i]!;
    grown.draw(w, h, layers, i, f);
    d.pending[i] = createImageBitmap(grown.canvas, 0, height - h, w, h);
  }
  const bitmaps = await Promise.all(d.pending);
  for (let i = 0; i < bitmaps.length; i++) d.bitmap[i]!.transferFromImageBitmap(bitmaps[i]!);
  return read ? readBitmaps(d, f) : 0;
}

interface Method {
  readonly id: string;
  readonly label: string;
  applies(layout: Layout): boolean;
  /** Draws and shows frame `f` of every element; the number of destinations that show the wrong pixel (0 unless `read`). */
  frame(d: Destinations, layers: number, f: number, read: boolean): number | Promise<number>;
}

const METHODS: readonly Method[] = [
  {
    id: 'A',
    label: 'HTMLCanvasElement context grown to the largest element, bottom-left corner drawImage into each 2D canvas (now)',
    applies: () => true,
    frame: (d, layers, f, read) => {
      grown.fit(...d.grown);
      return drawImageAll(grown, d, layers, f, read, false);
    },
  },
  {
    id: 'A+',
    label: `A from a ${BIG[0]}x${BIG[1]} shared canvas (a larger element elsewhere on the page)`,
    applies: () => true,
    frame: (d, layers, f, read) => drawImageAll(big, d, layers, f, read, false),
  },
  {
    id: 'A=',
    label: 'A with the shared canvas resized to each element (no sub-rectangle)',
    applies: (l) => !sameSizes(l),
    frame: (d, layers, f, read) => drawImageAll(exact, d, layers, f, read, true),
  },
  {
    id: 'B',
    label: "OffscreenCanvas context, width and height set to each element's, transferToImageBitmap -> bitmaprenderer",
    applies: () => true,
    frame: (d, layers, f, read) => transferAll(d, layers, f, read, true),
  },
  {
    id: 'C',
    label: 'B never resized (all elements of one size: B at its best)',
    applies: sameSizes,
    frame: (d, layers, f, read) => transferAll(d, layers, f, read, false),
  },
  {
    id: 'D',
    label: "createImageBitmap(A's canvas, corner) -> bitmaprenderer, all awaited (latency)",
    applies: () => true,
    frame: createBitmapsAll,
  },
];

interface CaseResult {
  layout: string;
  workload: string;
  method: string;
  /** Timed frames, ms, one list per round. */
  times: number[][];
  /** Paced frames: ms per requestAnimationFrame interval, one figure per round. */
  paced: number[];
  /** Destinations that showed the wrong pixel, over all timed frames. */
  mismatches: number;
}

interface CopyBench {
  params: Record<string, number>;
  layouts: Record<string, string>;
  workloads: Record<string, string>;
  methods: Record<string, string>;
  cases: CaseResult[];
  error?: string;
}

declare global {
  interface Window {
    __copyBench?: CopyBench;
  }
}

const query = new URLSearchParams(location.search);
const param = (name: string, fallback: number): number => Number(query.get(name) ?? fallback);
const params = {
  rounds: param('rounds', 3),
  warm: param('warm', 5),
  frames: param('frames', 30),
  heavyWarm: param('heavyWarm', 2),
  heavyFrames: param('heavyFrames', 8),
  paced: param('paced', 30),
};

const nextFrame = (): Promise<number> => new Promise((resolve) => requestAnimationFrame(resolve));
/** Lets the page composite and release what the last case showed before the next is timed. */
const settle = async (): Promise<void> => {
  await nextFrame();
  await nextFrame();
};

let frameNumber = 0;

async function timed(method: Method, d: Destinations, layers: number, warm: number, count: number, out: CaseResult): Promise<number[]> {
  const times: number[] = [];
  for (let k = 0; k < warm + count; k++) {
    const f = ++frameNumber;
    const start = performance.now();
    const shown = method.frame(d, layers, f, true);
    const bad = typeof shown === 'number' ? shown : await shown;
    const ms = performance.now() - start;
    if (k >= warm) times.push(ms);
    out.mismatches += bad;
  }
  return times;
}

async function paced(method: Method, d: Destinations, layers: number, count: number): Promise<number> {
  const start = await nextFrame();
  let last = start;
  for (let k = 0; k < count; k++) {
    const shown = method.frame(d, layers, ++frameNumber, false);
    if (typeof shown !== 'number') await shown;
    last = await nextFrame();
  }
  return (last - start) / count;
}

async function main(): Promise<CopyBench> {
  const groups = LAYOUTS.flatMap((layout) => {
    const d = new Destinations(layout);
    return WORKLOADS.map((workload) => ({
      d,
      workload,
      cases: METHODS.filter((m) => m.applies(layout)).map((method) => ({
        method,
        result: { layout: layout.id, workload: workload.id, method: method.id, times: [], paced: [], mismatches: 0 } as CaseResult,
      })),
    }));
  });
  for (let round = 0; round < params.rounds; round++) {
    for (const { d, workload, cases } of groups) {
      for (const other of groups) other.d.root.hidden = other.d !== d;
      const heavy = workload.layers > 1;
      for (let k = 0; k < cases.length; k++) {
        const { method, result } = cases[(k + round) % cases.length]!;
        await settle();
        result.times.push(await timed(method, d, workload.layers, heavy ? params.heavyWarm : params.warm, heavy ? params.heavyFrames : params.frames, result));
        await settle();
        result.paced.push(await paced(method, d, workload.layers, heavy ? params.heavyFrames : params.paced));
      }
    }
  }
  // Left on screen for a look: the first layout, A's frame in the 2D set above C's in the bitmaprenderer set.
  const first = groups[0]!.d;
  for (const other of groups) other.d.root.hidden = other.d !== first;
  const f = ++frameNumber;
  const bad = (await METHODS[0]!.frame(first, 1, f, true)) + (await METHODS.find((m) => m.id === 'C')!.frame(first, 1, f, true));
  if (bad > 0) throw new Error(`copy-methods: ${bad} destinations of the last frame show the wrong pixel`);
  await settle();
  return {
    params,
    layouts: Object.fromEntries(LAYOUTS.map((l) => [l.id, l.label])),
    workloads: Object.fromEntries(WORKLOADS.map((w) => [w.id, w.label])),
    methods: Object.fromEntries(METHODS.map((m) => [m.id, m.label])),
    cases: groups.flatMap((g) => g.cases.map((c) => c.result)),
  };
}

main().then(
  (result) => (window.__copyBench = result),
  (error: unknown) => {
    window.__copyBench = { params, layouts: {}, workloads: {}, methods: {}, cases: [], error: String(error instanceof Error ? error.stack : error) };
  },
);
