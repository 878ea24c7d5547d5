import { describe, expect, it } from 'vitest';
import { antialiasType, AUTO_SAMPLES, samplesFor } from '../../src/element/antialias';
import { isSoftwareRenderer } from '../../src/gl/software-rasterizer';

const parseAntialias = (text: string) => antialiasType.parse(text, 'antialias');

describe('antialias', () => {
  it('reads auto, off and sample counts', () => {
    expect(parseAntialias('auto')).toBe('auto');
    expect(parseAntialias(' AUTO ')).toBe('auto');
    expect(parseAntialias('off')).toBe(0);
    expect(parseAntialias('0')).toBe(0);
    expect(parseAntialias('4')).toBe(4);
    expect(parseAntialias('16')).toBe(16);
  });

  it('rejects anything else, naming the attribute and the value', () => {
    for (const bad of ['', 'on', 'fast', '-1', '2.5', '17', '4x', 'Infinity', '1e1']) {
      expect(() => parseAntialias(bad), bad).toThrow(/antialias/);
    }
    expect(() => parseAntialias('fast')).toThrow(/"fast"/);
  });

  it('takes a number of samples from script, and reads back auto, off or the count', () => {
    expect(antialiasType.accept(4, 'antialias')).toBe(4);
    expect(antialiasType.accept('off', 'antialias')).toBe(0);
    expect(() => antialiasType.accept(2.5, 'antialias')).toThrow(/antialias 2.5 must be a whole number/);
    expect(() => antialiasType.accept(true, 'antialias')).toThrow(/antialias must be a finite number, got true/);
    expect([antialiasType.format('auto'), antialiasType.format(0), antialiasType.format(8)]).toEqual(['auto', 'off', '8']);
  });
});

describe('samplesFor', () => {
  it('auto: 4 on a GPU, none on a software rasterizer', () => {
    expect(samplesFor('auto', false, 8)).toBe(AUTO_SAMPLES);
    expect(samplesFor('auto', true, 8)).toBe(0);
  });

  it('a count is clamped to the device, and under 2 is off', () => {
    expect(samplesFor(8, false, 4)).toBe(4);
    expect(samplesFor(16, true, 16)).toBe(16);
    expect(samplesFor(2, true, 4)).toBe(2);
    expect(samplesFor(1, false, 4)).toBe(0);
    expect(samplesFor(0, false, 4)).toBe(0);
    // A device without multisampling.
    expect(samplesFor('auto', false, 0)).toBe(0);
  });
});

describe('isSoftwareRenderer', () => {
  it('knows the CPU rasterizers by the names browsers give them', () => {
    for (const name of [
      'ANGLE (Google, Vulkan 1.3.0 (SwiftShader Device (Subzero) (0x0000C0DE)), SwiftShader driver)',
      'Google SwiftShader',
      'llvmpipe (LLVM 15.0.6, 256 bits)',
      'ANGLE (Mesa, softpipe, OpenGL 4.5)',
      'ANGLE (Microsoft, Microsoft Basic Render Driver Direct3D11 vs_5_0 ps_5_0, D3D11)',
      'Apple Software Renderer',
    ]) {
      expect(isSoftwareRenderer(name), name).toBe(true);
    }
  });

  it('takes GPUs, and names it cannot tell, for hardware', () => {
    for (const name of [
      'ANGLE (NVIDIA, NVIDIA GeForce RTX 3060 Direct3D11 vs_5_0 ps_5_0, D3D11)',
      'ANGLE (Apple, ANGLE Metal Renderer: Apple M2, Unspecified Version)',
      'Mali-G78',
      'Adreno (TM) 650',
      'Intel(R) UHD Graphics 620',
      'WebKit WebGL',
      '',
    ]) {
      expect(isSoftwareRenderer(name), name).toBe(false);
    }
  });
});
