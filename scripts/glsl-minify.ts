import type { Plugin } from 'vite';

// The no-build bundle's GLSL, without comments, indentation or the spaces and line breaks that
// separate nothing: the shaders are about 19 KB of source, half of it comments that explain the
// method. Preprocessor directives (#version, #ifdef, #define: a space after a macro's name
// changes its meaning) stay whole, each on its own line, as do `${...}` interpolations (their
// text may hold directives). Identifiers are not shortened: uniforms are looked up by name and
// varyings matched across shaders.

/** Characters that end a token by themselves: no space is needed beside them. */
const PUNCTUATION = /[-+*/%=<>!&|^~?:;,.(){}[\]]/;
/** Operator characters that fuse into another token when they touch (`- -` is not `--`). */
const OPERATOR = /[-+*/%=<>!&|^]/;

/** `line` (code, no directive) without the spaces beside punctuation, and floats without their zeros (`1.0` is `1.`, `0.5` is `.5`). */
function squeezeLine(line: string): string {
  line = line.replace(/(?<![\w.])(\d+)\.0+(?![\d.eE])/g, '$1.').replace(/(?<![\w.])0\.(?=\d)/g, '.');
  let out = '';
  for (let i = 0; i < line.length; i++) {
    const c = line[i];
    if (c !== ' ') {
      out += c;
      continue;
    }
    const before = out[out.length - 1] ?? '';
    const after = line[i + 1] ?? '';
    const needed = !(PUNCTUATION.test(before) || PUNCTUATION.test(after)) || (OPERATOR.test(before) && OPERATOR.test(after));
    if (needed) out += ' ';
  }
  return out;
}

/** Whether a line stays on a line of its own: a directive or an interpolation. */
function standsAlone(line: string): boolean {
  return line.startsWith('#') || line.includes('${');
}

/** `source` (GLSL, perhaps with `${...}` holes) without comments, blank lines, indentation and separating whitespace. */
export function minifyGLSL(source: string): string {
  const lines = source
    .replace(/\/\*[\s\S]*?\*\//g, '')
    .split('\n')
    .map((line) => line.replace(/\/\/.*$/, '').replace(/\s+/g, ' ').trim())
    .filter((line) => line.length > 0);
  let out = '';
  let open = false;
  for (const line of lines) {
    if (standsAlone(line)) {
      out += (out.length > 0 ? '\n' : '') + line;
      open = false;
      continue;
    }
    const code = squeezeLine(line);
    if (!open) out += (out.length > 0 ? '\n' : '') + code;
    else out += (PUNCTUATION.test(out[out.length - 1]) || PUNCTUATION.test(code[0]) ? '' : ' ') + code;
    open = true;
  }
  return out;
}

/** Every template literal written as /* glsl *\/ `...` in `code`, minified (the literal's text only). */
export function minifyGLSLLiterals(code: string): string {
  return code.replace(/\/\* glsl \*\/ `([^`]*)`/g, (_, body: string) => `/* glsl */ \`${minifyGLSL(body)}\n\``);
}

/** A Vite plugin applying {@link minifyGLSLLiterals} to the shader modules. */
export function glslMinify(): Plugin {
  return {
    name: 'planar-mirror-glsl-minify',
    // Before TypeScript is compiled away: the /* glsl */ markers are comments.
    enforce: 'pre',
    transform(code, id) {
      if (!/[\\/]src[\\/]shaders[\\/][^\\/]+\.ts$/.test(id)) return null;
      return { code: minifyGLSLLiterals(code), map: null };
    },
  };
}
