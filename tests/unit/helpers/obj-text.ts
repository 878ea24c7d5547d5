/**
 * Big, valid OBJ text made on the spot (never committed): an n × n grid of vertices on a wavy
 * sheet, each with a `v` and a `vn`, and one quad face `f a//a b//b c//c d//d` per grid cell,
 * written as an exporter writes it (six decimals). About 118 bytes per vertex.
 */
export function gridOBJ(targetBytes: number): { text: string; vertices: number; triangles: number } {
  const n = Math.max(2, Math.round(Math.sqrt(targetBytes / 118)));
  const parts: string[] = ['# grid made by tests/unit/helpers/obj-text.ts\n'];
  for (let j = 0; j < n; j++) {
    for (let i = 0; i < n; i++) {
      const x = i / (n - 1) - 0.5;
      const z = j / (n - 1) - 0.5;
      const y = 0.05 * Math.sin(i * 0.37) * Math.cos(j * 0.29);
      parts.push(`v ${x.toFixed(6)} ${y.toFixed(6)} ${z.toFixed(6)}\n`);
      parts.push(`vn ${(-y).toFixed(6)} 1.000000 ${(y * 0.5).toFixed(6)}\n`);
    }
  }
  for (let j = 0; j + 1 < n; j++) {
    for (let i = 0; i + 1 < n; i++) {
      const a = j * n + i + 1;
      const b = a + n;
      parts.push(`f ${a}//${a} ${b}//${b} ${b + 1}//${b + 1} ${a + 1}//${a + 1}\n`);
    }
  }
  return { text: parts.join(''), vertices: n * n, triangles: 2 * (n - 1) * (n - 1) };
}
