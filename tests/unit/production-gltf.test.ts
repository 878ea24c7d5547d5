import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import createBasisModule from '../../src/loaders/ktx2/basis-transcoder.js';
import type { BasisModule } from '../../src/loaders/ktx2/basis-transcoder.js';
import { KTX2Image } from '../../src/loaders/ktx2/ktx2-image';
import { readImageHeader } from '../../src/loaders/image-size';
import { imageFallbacks } from '../../src/loaders/gltf/gltf-images';
import { loadGLTF } from '../../src/loaders/gltf/load-gltf';
import { restrictTranscodeTargets, transcodeTarget } from '../../src/gl/compressed-formats';
import { MAX_PUNCTUAL_LIGHTS, PunctualLightSet, type PunctualLight } from '../../src/scene/punctual-lights';
import { addPunctualLight } from '../../src/scene/punctual-light-packing';
import { readKTX2Header } from '../../src/loaders/ktx2/ktx2-header';
import type { TextureImage } from '../../src/scene/texture';
import { uastcKTX2 } from '../../scripts/uastc-solid.mjs';
import { expectNear } from './helpers/near';
import { minifyGLSL } from '../../scripts/glsl-minify';
import { PUNCTUAL_SHADING } from '../../src/programs/punctual-uniforms';
import { LIT_FRAGMENT } from '../../src/shaders/lit-shader';
import { PANEL_FRAGMENT } from '../../src/shaders/panel-shader';

// #28 in Node: the real Basis transcoder (the vendored module, its wasm given as bytes) on the
// UASTC files scripts/uastc-solid.mjs writes and the committed ETC1S fixture (basisu's); the committed variants and lights fixtures through
// loadGLTF; the light set's packing and the choice of transcode target.

const root = new URL('../../', import.meta.url);
const read = (path: string): Uint8Array => new Uint8Array(readFileSync(new URL(path, root)));
const wasm = readFileSync(new URL('node_modules/three/examples/jsm/libs/basis/basis_transcoder.wasm', root));
let basis: Promise<BasisModule> | null = null;
const transcoder = async () => {
  basis ??= createBasisModule({ wasmBinary: wasm }).then((module) => {
    module.initializeBasis();
    return module;
  });
  return basis;
};

const QUADRANTS = [[230, 20, 20, 255], [20, 200, 40, 255], [30, 40, 230, 255], [240, 240, 240, 255]];
const quadrant = (x: number, y: number) => QUADRANTS[(y < 4 ? 0 : 2) + (x < 4 ? 0 : 1)];
const quadrantsKTX2 = () => uastcKTX2(8, 8, (level: number, x: number, y: number) => (level === 0 ? quadrant(x, y) : [130, 125, 133, 255]));

/** The bytes of a GLB's image 0 (its bufferView in the BIN chunk). */
function glbImage(glb: Uint8Array): Uint8Array {
  const view = new DataView(glb.buffer, glb.byteOffset, glb.byteLength);
  const jsonLength = view.getUint32(12, true);
  const json = JSON.parse(new TextDecoder().decode(glb.subarray(20, 20 + jsonLength))) as { images: { bufferView: number }[]; bufferViews: { byteOffset?: number; byteLength: number }[] };
  const bufferView = json.bufferViews[json.images[0].bufferView];
  const bin = 20 + jsonLength + 8;
  return glb.slice(bin + (bufferView.byteOffset ?? 0), bin + (bufferView.byteOffset ?? 0) + bufferView.byteLength);
}

describe('KTX2Image (the Basis transcoder in Node)', () => {
  it('reads the UASTC quadrants: 8 x 8, four levels, and transcodes level 0 to RGBA8 exactly', async () => {
    const image = new KTX2Image(await transcoder(), quadrantsKTX2(), 'test');
    expect([image.width, image.height, image.levels, image.codec]).toEqual([8, 8, 4, 'uastc']);
    const levels = image.transcode('rgba8');
    expect(levels.map((l) => `${l.width}x${l.height}:${l.data.byteLength}`)).toEqual(['8x8:256', '4x4:64', '2x2:16', '1x1:4']);
    for (let y = 0; y < 8; y++) for (let x = 0; x < 8; x++) expect([...levels[0].data.subarray((y * 8 + x) * 4, (y * 8 + x) * 4 + 4)]).toEqual(quadrant(x, y));
  });

  it('block targets take 16 bytes a 4 x 4 block at every level', async () => {
    const image = new KTX2Image(await transcoder(), quadrantsKTX2(), 'test');
    for (const target of ['astc', 'bc7', 'etc2'] as const) {
      expect(image.transcode(target).map((l) => l.data.byteLength), target).toEqual([64, 16, 16, 16]);
    }
  });

  it("reads the committed ETC1S fixture (basisu's): 8 x 8, four levels, level 0 within 8 levels of the quadrants as RGBA8", async () => {
    const image = new KTX2Image(await transcoder(), glbImage(read('public/models/textured-box-etc1s.glb')), 'test');
    expect([image.width, image.height, image.levels, image.codec]).toEqual([8, 8, 4, 'etc1s']);
    const levels = image.transcode('rgba8');
    expect(levels.map((l) => `${l.width}x${l.height}`)).toEqual(['8x8', '4x4', '2x2', '1x1']);
    let worst = 0;
    for (let y = 0; y < 8; y++) {
      for (let x = 0; x < 8; x++) {
        const texel = levels[0].data.subarray((y * 8 + x) * 4, (y * 8 + x) * 4 + 4);
        for (let c = 0; c < 4; c++) worst = Math.max(worst, Math.abs(texel[c] - quadrant(x, y)[c]));
      }
    }
    expect(worst).toBeLessThanOrEqual(8);
    // Block targets: 16 bytes a 4 x 4 block at every level, as for UASTC.
    for (const target of ['etc2', 'bc7', 'astc'] as const) expect(image.transcode(target).map((l) => l.data.byteLength), target).toEqual([64, 16, 16, 16]);
  });

  it('refuses a file cut short (the transcoder itself opens it as valid) and one that is not KTX2, naming the image', async () => {
    const module = await transcoder();
    const bytes = quadrantsKTX2();
    expect(() => new KTX2Image(module, bytes.slice(0, bytes.byteLength - 40), 'glTF "a.glb": image 0')).toThrow(/glTF "a.glb": image 0 \(KTX2, \d+ bytes\) is not a KTX2 file .*level 0 runs past the end/);
    expect(() => new KTX2Image(module, new Uint8Array(200).fill(7), 'image 1')).toThrow(/image 1 \(KTX2, 200 bytes\) is not a KTX2 file the Basis Universal transcoder can read/);
  });

  it("the KTX2 header reader gives its size (the glTF chunk's; the other loaders' reader does not know KTX2)", () => {
    expect(readKTX2Header(quadrantsKTX2())).toEqual({ format: 'ktx2', width: 8, height: 8 });
    expect(readKTX2Header(quadrantsKTX2().subarray(0, 27))).toBeNull();
    expect(readImageHeader(quadrantsKTX2())).toBeNull();
  });
});

describe('the transcode target', () => {
  const gl = (extensions: string[]) => ({ getExtension: (name: string) => (extensions.includes(name) ? {} : null) }) as unknown as WebGL2RenderingContext;
  const ALL = ['WEBGL_compressed_texture_astc', 'EXT_texture_compression_bptc', 'WEBGL_compressed_texture_etc'];

  it('UASTC prefers ASTC, then BC7, then ETC2; ETC1S prefers ETC2; without any, RGBA8', () => {
    expect(transcodeTarget(gl(ALL), 'uastc')).toBe('astc');
    expect(transcodeTarget(gl(ALL.slice(1)), 'uastc')).toBe('bc7');
    expect(transcodeTarget(gl(ALL.slice(2)), 'uastc')).toBe('etc2');
    expect(transcodeTarget(gl(ALL), 'etc1s')).toBe('etc2');
    expect(transcodeTarget(gl(ALL.slice(0, 2)), 'etc1s')).toBe('bc7');
    expect(transcodeTarget(gl([]), 'uastc')).toBe('rgba8');
  });

  it('restrictTranscodeTargets limits the choice until lifted', () => {
    restrictTranscodeTargets(['bc7']);
    expect(transcodeTarget(gl(ALL), 'uastc')).toBe('bc7');
    expect(transcodeTarget(gl(['WEBGL_compressed_texture_astc']), 'uastc')).toBe('rgba8');
    restrictTranscodeTargets(null);
    expect(transcodeTarget(gl(ALL), 'uastc')).toBe('astc');
  });
});

describe('image fallbacks', () => {
  it('maps an extension image to the texture\'s plain source, only where both are given', () => {
    const json = {
      asset: { version: '2.0' },
      textures: [
        { source: 1, extensions: { EXT_texture_webp: { source: 0 } } },
        { extensions: { KHR_texture_basisu: { source: 2 } } },
        { source: 3 },
      ],
    };
    expect([...imageFallbacks(json as never)]).toEqual([[0, 1]]);
  });
});

describe('PunctualLightSet', () => {
  const light = (type: PunctualLight['type'], extra: Partial<PunctualLight> = {}): PunctualLight => ({
    name: '', type, color: [1, 0.5, 0.25], intensity: 4, range: null, innerConeAngle: 0, outerConeAngle: Math.PI / 4, node: 0, ...extra,
  });

  it("packs colour times intensity, the range (0: none), the type, and the spot's cone scale and offset", () => {
    const set = new PunctualLightSet();
    addPunctualLight(set, light('spot', { innerConeAngle: 0.2, outerConeAngle: 0.35, range: 5 }), [1, 2, 3], [0, -1, 0]);
    addPunctualLight(set, light('point'), [4, 5, 6], [0, 0, -1]);
    expect(set.count).toBe(2);
    expect([...set.colors.subarray(0, 3)]).toEqual([4, 2, 1]);
    expect([...set.positions.subarray(0, 8)]).toEqual([1, 2, 3, 2, 4, 5, 6, 1]);
    expect(set.directions[3]).toBe(5);
    expect(set.directions[7]).toBe(0);
    const scale = 1 / (Math.cos(0.2) - Math.cos(0.35));
    expectNear(set.cones[0], scale, 1e-3);
    expectNear(set.cones[1], -Math.cos(0.35) * scale, 1e-3);
    // The cone's smooth step: 1 on the inner edge, 0 on the outer.
    expectNear(Math.cos(0.2) * set.cones[0] + set.cones[1], 1, 1e-4);
    expectNear(Math.cos(0.35) * set.cones[0] + set.cones[1], 0, 1e-4);
    // A point light's cone term is always 1.
    expect([set.cones[2], set.cones[3]]).toEqual([0, 1]);
  });

  it(`keeps at most ${MAX_PUNCTUAL_LIGHTS}, and bumps its version on each change only`, () => {
    const set = new PunctualLightSet();
    for (let i = 0; i < MAX_PUNCTUAL_LIGHTS + 3; i++) addPunctualLight(set, light('point'), [i, 0, 0], [0, 0, -1]);
    expect(set.count).toBe(MAX_PUNCTUAL_LIGHTS);
    const version = set.version;
    set.clear();
    set.clear();
    expect(set.version).toBe(version + 1);
  });
});

describe('the committed fixtures (scripts/make-production-fixtures.mjs) through loadGLTF', () => {
  const decodeImage = async (): Promise<TextureImage> => ({ width: 8, height: 8 }) as unknown as TextureImage;
  const load = (path: string) => loadGLTF(new File([read(path) as BlobPart], path.split('/').pop()!), { decodeImage });

  it('the variants box: three variants, setVariant swaps the material and back, an unknown name throws', async () => {
    const model = await load('public/models/variants-box.glb');
    expect(model.variants).toEqual(['crimson', 'emerald', 'sapphire']);
    const part = model.parts[0];
    expect(part.material.color).toEqual([0.5, 0.5, 0.5]);
    model.setVariant('emerald');
    expect(model.variant).toBe('emerald');
    expectNear(part.material.color[1], 0.6, 1e-6);
    model.setVariant(null);
    expect(part.material.color).toEqual([0.5, 0.5, 0.5]);
    expect(() => model.setVariant('gold')).toThrow(/the model has no variant "gold" \(it has 3: "crimson", "emerald", "sapphire"\)/);
    expect(model.variant).toBeNull();
  });

  it("the lights scene: a point and a spot light, placed by their nodes, the spot shining down", async () => {
    const model = await load('public/models/lights.glb');
    expect(model.lights.map((l) => [l.type, l.intensity, l.range])).toEqual([['point', 3, 2], ['spot', 8, 5]]);
    const set = new PunctualLightSet();
    model.addLightsTo(set);
    expect(set.count).toBe(2);
    [-1.2, 0.4, 0].forEach((v, k) => expectNear(set.positions[k], v, 1e-6));
    [1.2, 1.5, 0].forEach((v, k) => expectNear(set.positions[4 + k], v, 1e-6));
    [0, -1, 0].forEach((v, k) => expectNear(set.directions[4 + k], v, 1e-6));
    // They move with the model.
    model.position[0] = 2;
    set.clear();
    model.addLightsTo(set);
    expectNear(set.positions[0], 0.8, 1e-6);
  });
});

describe('the punctual lights\' shader code, inserted from the glTF chunk', () => {
  it('goes after the version line (its defines) and just before main, in the source and as the bundle minifies it', () => {
    for (const [name, fragment, insert] of [['lit', LIT_FRAGMENT, PUNCTUAL_SHADING.lit], ['panel', PANEL_FRAGMENT, PUNCTUAL_SHADING.diffuse]] as const) {
      for (const source of [fragment, minifyGLSL(fragment)]) {
        const out = insert(source);
        expect(out.startsWith('#version 300 es\n#define PUNCTUAL_LIGHTS\n#define MAX_PUNCTUAL_LIGHTS 8\n'), name).toBe(true);
        const chunk = out.indexOf('vec3 punctualRadiance(');
        expect(chunk, name).toBeGreaterThan(0);
        expect(out.indexOf('void main()'), name).toBeGreaterThan(chunk);
        expect(out.split('void main()'), name).toHaveLength(2);
      }
    }
  });
});
