import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { BlendedList } from '../../src/render/blended-list';
import type { SceneObject } from '../../src/scene/scene-object';

/** Stand-ins: the list only keeps and reorders them. */
function objects(n: number): SceneObject[] {
  return Array.from({ length: n }, (_, i) => ({ name: `o${i}` }) as unknown as SceneObject);
}

function contents(list: BlendedList): { objects: SceneObject[]; radii: number[] } {
  const out = { objects: [] as SceneObject[], radii: [] as number[] };
  for (let i = 0; i < list.length; i++) {
    out.objects.push(list.object(i));
    out.radii.push(list.pixelRadius(i));
  }
  return out;
}

describe('BlendedList', () => {
  it('sorts far to near, each radius carried with its object', () => {
    const list = new BlendedList();
    const [a, b, c] = objects(3);
    list.add(a, 1, 10);
    list.add(b, 9, 90);
    list.add(c, 4, 40);
    list.sortFarthestFirst();
    expect(contents(list)).toEqual({ objects: [b, c, a], radii: [90, 40, 10] });
  });

  it('keeps the scene order of objects at one distance (stable)', () => {
    const list = new BlendedList();
    const [a, b, c, d] = objects(4);
    list.add(a, 2, 1);
    list.add(b, 5, 2);
    list.add(c, 2, 3);
    list.add(d, 5, 4);
    list.sortFarthestFirst();
    expect(contents(list).objects).toEqual([b, d, a, c]);
  });

  it('grows past its first storage, keeping what it held; clear() empties it for reuse', () => {
    const list = new BlendedList();
    const many = objects(40);
    for (let i = 0; i < many.length; i++) list.add(many[i], i, i * 10);
    expect(list.length).toBe(40);
    list.sortFarthestFirst();
    const { objects: sorted, radii } = contents(list);
    expect(sorted).toEqual([...many].reverse());
    expect(radii).toEqual(many.map((_, i) => i * 10).reverse());
    list.clear();
    expect(list.length).toBe(0);
    list.add(many[0], 1, 1);
    expect(contents(list)).toEqual({ objects: [many[0]], radii: [1] });
  });

  it('property: the order is that of a stable sort by distance, largest first', () => {
    fc.assert(
      fc.property(fc.array(fc.integer({ min: 0, max: 8 }), { maxLength: 50 }), (distances) => {
        const list = new BlendedList();
        const items = objects(distances.length);
        distances.forEach((d, i) => list.add(items[i], d, i));
        list.sortFarthestFirst();
        const expected = distances.map((d, i) => ({ d, i })).sort((x, y) => y.d - x.d || x.i - y.i);
        expect(contents(list).radii).toEqual(expected.map((e) => e.i));
      }),
    );
  });
});
