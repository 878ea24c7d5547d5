// The source file of a generated position, from a source map's `mappings` (version 3: base64
// VLQ segments, lines split by ';'): what profile-phases.mjs needs of a map, and no more.

const DIGITS = new Map([...'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/'].map((c, i) => [c, i]));

/** The VLQ numbers of one segment. */
function decodeSegment(text) {
  const values = [];
  let value = 0;
  let shift = 0;
  for (const c of text) {
    const digit = DIGITS.get(c);
    value += (digit & 31) << shift;
    if (digit & 32) {
      shift += 5;
      continue;
    }
    values.push(value & 1 ? -(value >>> 1) : value >>> 1);
    value = 0;
    shift = 0;
  }
  return values;
}

/** A map's lookup: `sourceAt(line, column)` (both 0-based) is the source file there, or null. */
export function sourceMapLookup(map) {
  const lines = [];
  let source = 0;
  for (const line of map.mappings.split(';')) {
    const columns = [];
    const sources = [];
    let column = 0;
    for (const segment of line ? line.split(',') : []) {
      const [dc, ds] = decodeSegment(segment);
      column += dc;
      // A segment without a source ends the one before it: nothing is mapped there.
      if (ds !== undefined) source += ds;
      columns.push(column);
      sources.push(ds === undefined ? -1 : source);
    }
    lines.push({ columns, sources });
  }
  return (line, column) => {
    const entry = lines[line];
    if (!entry || entry.columns.length === 0) return null;
    // The last segment starting at or before the column.
    let lo = 0;
    let hi = entry.columns.length - 1;
    if (entry.columns[0] > column) return null;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (entry.columns[mid] <= column) lo = mid;
      else hi = mid - 1;
    }
    return map.sources[entry.sources[lo]] ?? null;
  };
}
