import { describe, expect, it } from 'vitest';
import { formatShaderError } from '../../src/gl/shader-source-error';

describe('formatShaderError', () => {
  const source = ['#version 300 es', 'precision highp float;', 'out vec4 color;', 'void main() { color = vec4(colour, 1.0); }'].join('\n');
  const log = "ERROR: 0:4: 'colour' : undeclared identifier\nERROR: 0:4: 'constructor' : not enough data provided";

  it('numbers every line and marks the failing one', () => {
    const text = formatShaderError('lit fragment', source, log);
    const lines = text.split('\n');
    expect(lines[0]).toBe('lit fragment shader failed to compile:');
    expect(text).toContain("'colour' : undeclared identifier");
    expect(lines).toContain('  1 | #version 300 es');
    expect(lines).toContain('> 4 | void main() { color = vec4(colour, 1.0); }');
    const marker = lines[lines.indexOf('> 4 | void main() { color = vec4(colour, 1.0); }') + 1];
    expect(marker).toMatch(/^ {4}\| \^+$/);
    // Only line 4 is marked, once, although the log names it twice.
    expect(lines.filter((line) => line.startsWith('>'))).toHaveLength(1);
  });

  it('pads numbers to the widest line number', () => {
    const long = Array.from({ length: 12 }, (_, i) => `// line ${i + 1}`).join('\n');
    const lines = formatShaderError('x', long, 'ERROR: 0:10: oops').split('\n');
    expect(lines).toContain('   1 | // line 1');
    expect(lines).toContain('> 10 | // line 10');
  });

  it('keeps the source readable when the log names no line', () => {
    const text = formatShaderError('depth vertex', 'void main() {}', 'internal error');
    expect(text).toContain('internal error');
    expect(text).toContain('  1 | void main() {}');
    expect(text).not.toContain('^');
  });
});
