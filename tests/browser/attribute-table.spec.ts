import { expect, test } from '@playwright/test';
import { defaultText } from '../../src/element/attribute-spec';
import { PLANAR_MIRROR_ATTRIBUTE_SPECS } from '../../src/element/attribute-table';
import { mountElement, openBlankPage } from './helpers/element-page';

// The attribute table is the runtime (issue #25): for every row, what the element reads with
// the attribute absent is the row's default; the default written as text reads back the same
// with no error; a number's range is the row's: both ends are taken, and just past them is
// refused (a warning, `error`, the value before kept); removing the attribute restores the
// default. A row whose range or default disagreed with its part fails here.

interface Row {
  name: string;
  property: string;
  kind: string;
  text: string | null;
  min?: number;
  max?: number;
}

const ROWS: Row[] = PLANAR_MIRROR_ATTRIBUTE_SPECS.map((spec) => ({
  name: spec.name,
  property: spec.property,
  kind: spec.type.kind,
  text: defaultText(spec),
  min: spec.type.min,
  max: spec.type.max,
}));

test('every row: its default is what the element reads, its text reads back the same, its range is what the element takes', async ({ page }) => {
  test.setTimeout(120_000);
  const problems = await openBlankPage(page);
  await mountElement(page, 'paused preset="none" disable-shadows');
  const outcome = await page.evaluate((rows) => {
    const element = document.querySelector('planar-mirror')!;
    const read = (property: string) => JSON.parse(JSON.stringify((element as unknown as Record<string, unknown>)[property]));
    const errors: string[] = [];
    element.addEventListener('error', (event) => errors.push(`${event.detail.attribute}=${event.detail.value}`));
    const originalWarn = console.warn;
    console.warn = () => {};
    const out: Record<string, unknown> = {};
    for (const row of rows) {
      // disable-shadows and preset are on the mounted element: start from their absence.
      element.removeAttribute(row.name);
      const absent = read(row.property);
      let written: unknown = 'no text';
      if (row.text !== null) {
        element.setAttribute(row.name, row.text);
        written = read(row.property);
      }
      const range: unknown[] = [];
      if (row.kind === 'number') {
        for (const [edge, past] of [[row.min!, row.min! - 0.5], [row.max!, row.max! + 0.5]]) {
          // recursion's upper end is the largest whole number: nothing lies past it.
          if (!Number.isFinite(edge) || Math.abs(edge) >= Number.MAX_SAFE_INTEGER) continue;
          errors.length = 0;
          element.setAttribute(row.name, String(edge));
          const atEdge = read(row.property);
          const accepted = errors.length === 0;
          element.setAttribute(row.name, String(past));
          range.push({ edge, atEdge, accepted, refused: errors.length === 1 && errors[0] === `${row.name}=${past}`, kept: read(row.property) });
        }
      }
      errors.length = 0;
      element.removeAttribute(row.name);
      out[row.name] = { absent, written, range, restored: read(row.property), errorsAfterRemoval: errors.length };
    }
    console.warn = originalWarn;
    return out;
  }, ROWS);

  for (const spec of PLANAR_MIRROR_ATTRIBUTE_SPECS) {
    const result = outcome[spec.name] as { absent: unknown; written: unknown; range: { edge: number; atEdge: number; accepted: boolean; refused: boolean; kept: number }[]; restored: unknown; errorsAfterRemoval: number };
    const text = defaultText(spec);
    // What the element reads with the attribute absent: the default, as the property gives it.
    const expected = spec.type.kind === 'boolean'
      ? false
      : text === null
        ? null
        : spec.type.kind === 'text' ? text : JSON.parse(JSON.stringify(spec.name === 'sun-direction' ? unit(spec.default as number[]) : readBack(spec, text)));
    expect(result.absent, `${spec.name}: read with the attribute absent`).toEqual(expected);
    if (text !== null) expect(result.written, `${spec.name}="${text}" reads the default`).toEqual(expected);
    expect(result.restored, `${spec.name}: removed again`).toEqual(expected);
    expect(result.errorsAfterRemoval, spec.name).toBe(0);
    for (const edge of result.range) {
      expect(edge.accepted, `${spec.name}=${edge.edge} is taken`).toBe(true);
      expect(edge.atEdge, `${spec.name}=${edge.edge} reads back`).toBeCloseTo(edge.edge, 9);
      expect(edge.refused, `${spec.name}: just past ${edge.edge} is refused with an error naming it`).toBe(true);
      expect(edge.kept, `${spec.name}: the value before is kept`).toBe(edge.atEdge);
    }
  }
  expect(problems).toEqual([]);
});

/**
 * What the property reads for the attribute text: the parsed value, and for the camera's lists
 * (whose typed values also carry model-viewer's `auto` and `%`) its numbers, as written back.
 */
function readBack(spec: (typeof PLANAR_MIRROR_ATTRIBUTE_SPECS)[number], text: string): unknown {
  const value = spec.type.parse(text, spec.name);
  return spec.name === 'camera-orbit' || spec.name === 'camera-target' ? spec.type.format(value).split(' ').map(Number) : value;
}

function unit(v: readonly number[]): number[] {
  const length = Math.hypot(v[0], v[1], v[2]);
  return v.map((x) => x / length);
}
