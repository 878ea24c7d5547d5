/**
 * Formats a shader compiler log with the numbered source and a marker under each failing line,
 * as regl does, so a broken shader reads like a compiler error in an editor.
 * Pure: tested in Node. Logs look like "ERROR: 0:12: 'foo' : undeclared identifier".
 */
export function formatShaderError(label: string, source: string, log: string): string {
  const failing = new Set<number>();
  const linePattern = /(?:ERROR|WARNING):\s*\d+:(\d+)/g;
  for (let match = linePattern.exec(log); match; match = linePattern.exec(log)) failing.add(Number(match[1]));
  const lines = source.split('\n');
  const width = String(lines.length).length;
  const out: string[] = [`${label} shader failed to compile:`, log.trim(), ''];
  for (let i = 0; i < lines.length; i++) {
    const number = i + 1;
    const marked = failing.has(number);
    out.push(`${marked ? '>' : ' '} ${String(number).padStart(width)} | ${lines[i]}`);
    if (marked) out.push(`  ${' '.repeat(width)} | ${'^'.repeat(Math.max(1, lines[i].trim().length))}`);
  }
  return out.join('\n');
}
