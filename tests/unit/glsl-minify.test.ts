import { describe, expect, it } from 'vitest';
import { minifyGLSL, minifyGLSLLiterals } from '../../scripts/glsl-minify';

describe('GLSL minification (the no-build bundle)', () => {
  it('drops comments, blank lines and indentation, keeping one statement per line', () => {
    const source = `#version 300 es
      precision highp float; // why
      /* a block
         comment */
      uniform vec4 uColor;

      void main() {
        outColor = uColor;   // the colour
      }
    `;
    expect(minifyGLSL(source)).toBe('#version 300 es\nprecision highp float;\nuniform vec4 uColor;\nvoid main() {\noutColor = uColor;\n}');
  });

  it('keeps preprocessor lines at line starts and ${} interpolations intact', () => {
    const body = '#version 300 es\n#ifdef CLIP_DISCARD\n  if (x) discard; // drop\n#endif\n${CHUNK}\n';
    expect(minifyGLSL(body)).toBe('#version 300 es\n#ifdef CLIP_DISCARD\nif (x) discard;\n#endif\n${CHUNK}');
  });

  it('rewrites only literals marked /* glsl */', () => {
    const code = "const a = /* glsl */ `void main() {   // x\n}`;\nconst b = `  // not glsl`;";
    expect(minifyGLSLLiterals(code)).toBe("const a = /* glsl */ `void main() {\n}\n`;\nconst b = `  // not glsl`;");
  });
});
