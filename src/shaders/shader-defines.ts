/** `source` (a `#version 300 es` shader) with each of `defines` set after its version line. */
export function withDefines(source: string, ...defines: string[]): string {
  if (defines.length === 0) return source;
  return source.replace('#version 300 es\n', `#version 300 es\n${defines.map((name) => `#define ${name}\n`).join('')}`);
}
