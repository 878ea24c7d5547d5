import type { Plugin } from 'vite';

// The no-build bundle's GLSL, without comments and indentation: the shaders are about 19 KB of
// source, half of it comments that explain the method. Lines are kept (preprocessor directives
// such as #version and #ifdef must start one), and `${...}` interpolations are left alone.

/** `source` (GLSL, perhaps with `${...}` holes) without `//` and `/* *\/` comments, blank lines and indentation. */
export function minifyGLSL(source: string): string {
  return source
    .replace(/\/\*[\s\S]*?\*\//g, '')
    .split('\n')
    .map((line) => line.replace(/\/\/.*$/, '').replace(/\s+/g, ' ').trim())
    .filter((line) => line.length > 0)
    .join('\n');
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
