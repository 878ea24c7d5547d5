/** `source` (a `#version 300 es` shader) with each of `defines` set after its version line. */
export function withDefines(source: string, ...defines: string[]): string {
  if (defines.length === 0) return source;
  return source.replace('#version 300 es\n', `#version 300 es\n${defines.map((name) => `#define ${name}\n`).join('')}`);
}

/**
 * `source` with `chunk` (functions and uniforms it declares) inserted just before its `main`,
 * after everything it may call: a chunk that only some variants compile and that need not be in
 * the source every page loads (the punctual lights', extension-code.ts).
 */
export function withChunkBeforeMain(source: string, chunk: string): string {
  const at = source.lastIndexOf('void main()');
  return `${source.slice(0, at)}\n${chunk}\n${source.slice(at)}`;
}
