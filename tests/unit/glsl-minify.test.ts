import { describe, expect, it } from 'vitest';
import { minifyGLSL, minifyGLSLLiterals } from '../../scripts/glsl-minify';
import * as depth from '../../src/shaders/depth-shader';
import * as environment from '../../src/shaders/environment-shaders';
import * as lit from '../../src/shaders/lit-shader';
import * as panel from '../../src/shaders/panel-shader';
import * as pbr from '../../src/shaders/pbr-chunks';
import * as sky from '../../src/shaders/sky-shader';

/** Every GLSL operator, longest first (maximal munch, as the GLSL lexer reads them). */
const OPERATORS = ['<<=', '>>=', '++', '--', '<<', '>>', '<=', '>=', '==', '!=', '&&', '||', '^^', '+=', '-=', '*=', '/=', '%=', '&=', '^=', '|='];

/**
 * The tokens a GLSL compiler sees in `source`: each preprocessor line as one token (its spaces
 * collapsed), then identifiers, numbers (by value: `1.0` and `1.` are one float) and operators.
 */
function glslTokens(source: string): string[] {
  const tokens: string[] = [];
  const text = source.replace(/\/\*[\s\S]*?\*\//g, ' ').replace(/\/\/[^\n]*/g, '');
  for (const rawLine of text.split('\n')) {
    const line = rawLine.trim();
    if (line.startsWith('#')) {
      tokens.push(line.replace(/\s+/g, ' '));
      continue;
    }
    for (let i = 0; i < line.length; ) {
      const rest = line.slice(i);
      const space = /^\s+/.exec(rest);
      const word = /^[A-Za-z_]\w*/.exec(rest);
      const number = /^(\d+\.\d*|\.\d+|\d+)([eE][-+]?\d+)?[uU]?/.exec(rest);
      const operator = OPERATORS.find((op) => rest.startsWith(op)) ?? rest[0];
      if (space) i += space[0].length;
      else if (word) (tokens.push(word[0]), (i += word[0].length));
      else if (number) (tokens.push(number[0].includes('.') ? `float ${Number.parseFloat(number[0])}` : number[0]), (i += number[0].length));
      else (tokens.push(operator), (i += operator.length));
    }
  }
  return tokens;
}

const SHADERS = Object.entries({ ...depth, ...environment, ...lit, ...panel, ...pbr, ...sky }).filter(
  (entry): entry is [string, string] => typeof entry[1] === 'string',
);

describe('GLSL minification (the no-build bundle)', () => {
  it('drops comments, blank lines, indentation and the spaces and line breaks that separate nothing', () => {
    const source = `#version 300 es
      precision highp float; // why
      /* a block
         comment */
      uniform vec4 uColor;

      void main() {
        outColor = uColor * 0.5 + vec4(1.0, 2.50, 10.0, 0.0);   // the colour
      }
    `;
    expect(minifyGLSL(source)).toBe('#version 300 es\nprecision highp float;uniform vec4 uColor;void main(){outColor=uColor*.5+vec4(1.,2.50,10.,0.);}');
  });

  it('keeps preprocessor lines whole, each on its own line, and ${} interpolations intact', () => {
    const body = '#version 300 es\n#define F(x) (x + 1.0)\n#ifdef CLIP_DISCARD\n  if (x) discard; // drop\n#endif\n${CHUNK}\nfloat a = 1.0;\n';
    expect(minifyGLSL(body)).toBe('#version 300 es\n#define F(x) (x + 1.0)\n#ifdef CLIP_DISCARD\nif(x)discard;\n#endif\n${CHUNK}\nfloat a=1.;');
  });

  it('keeps a space between words and between operator characters that would fuse (a - -b is not a-- b)', () => {
    expect(minifyGLSL('float a = b - -c;\nx = y + +z;\nbool q = p < = r;\nhighp float\nvalue = 2.0;')).toBe(
      'float a=b- -c;x=y+ +z;bool q=p< =r;highp float value=2.;',
    );
  });

  it('leaves every token of every shader as the compiler sees it (numbers by value)', () => {
    expect(SHADERS.length).toBeGreaterThanOrEqual(15);
    let total = 0;
    let shrunk = 0;
    for (const [name, source] of SHADERS) {
      const minified = minifyGLSL(source);
      expect(glslTokens(minified), name).toEqual(glslTokens(source));
      expect(minified.length, name).toBeLessThan(source.length);
      total += source.length;
      shrunk += minified.length;
    }
    // Together the shaders lose over 30% of their characters (comments, then spacing).
    expect(shrunk).toBeLessThan(0.7 * total);
  });

  it('rewrites only literals marked /* glsl */', () => {
    const code = "const a = /* glsl */ `void main() {   // x\n}`;\nconst b = `  // not glsl`;";
    expect(minifyGLSLLiterals(code)).toBe("const a = /* glsl */ `void main(){}\n`;\nconst b = `  // not glsl`;");
  });
});
