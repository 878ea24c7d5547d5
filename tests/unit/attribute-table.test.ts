import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { defaultText, propertyName } from '../../src/element/attribute-spec';
import { ATTRIBUTE_DOCS } from '../../src/element/attribute-docs';
import { MIRROR_ATTRIBUTE_SPECS, PLANAR_MIRROR_ATTRIBUTE_SPECS } from '../../src/element/attribute-table';
import { attributeMarkdown, withAttributeTable } from '../../scripts/attribute-markdown';
import { generatedInterfaces } from '../../scripts/attribute-interfaces';

// The attribute tables are the one place an attribute's name, property, value type and default
// are written: each default is a value its own type accepts and writes back unchanged, and the
// README's table and the generated property types are current. What the element does with each
// row (its default read back, its range refused) is checked in the browser
// (tests/browser/attribute-table.spec.ts).

describe('attribute table', () => {
  it('names each property as the camelCase of its attribute, once', () => {
    const names = PLANAR_MIRROR_ATTRIBUTE_SPECS.map((spec) => spec.name);
    expect(new Set(names).size).toBe(names.length);
    for (const spec of PLANAR_MIRROR_ATTRIBUTE_SPECS) expect(spec.property, spec.name).toBe(propertyName(spec.name));
  });

  it('gives every list its count and every choice its words, its default among them', () => {
    for (const spec of PLANAR_MIRROR_ATTRIBUTE_SPECS) {
      const { type } = spec;
      if (type.kind === 'list') expect(type.count, spec.name).toBeGreaterThan(0);
      if (type.kind === 'choice') expect(type.choices, spec.name).toContain(spec.default);
      if (type.kind === 'number') expect(type.min! <= type.max!, spec.name).toBe(true);
      // A boolean attribute is off when absent (HTML).
      if (type.kind === 'boolean') expect(spec.default, spec.name).toBe(false);
    }
  });

  it('has defaults its own types accept: parsing the default written as text gives the default back', () => {
    for (const spec of PLANAR_MIRROR_ATTRIBUTE_SPECS) {
      if (spec.default === null || spec.type.kind === 'boolean') continue;
      const text = defaultText(spec)!;
      expect(spec.type.parse(text, spec.name), spec.name).toEqual(spec.default);
      // A value that is its input's type (a number, a list, a word) is taken as it is from script too.
      const plain = typeof spec.default !== 'object' || Array.isArray(spec.default);
      if (plain) expect(spec.type.accept(spec.default, spec.name), spec.name).toEqual(spec.default);
      if (spec.type.kind === 'number') expect(spec.default >= spec.type.min! && spec.default <= spec.type.max!, spec.name).toBe(true);
    }
  });

  it('shows a default for every row whose absence its part decides (the camera, the mirror size)', () => {
    for (const name of ['camera-orbit', 'camera-target', 'size']) {
      const spec = PLANAR_MIRROR_ATTRIBUTE_SPECS.find((s) => s.name === name)!;
      expect(spec.default, name).toBeNull();
      expect(defaultText(spec), name).toMatch(/^[\d. -]+$/);
    }
  });

  it('shares the mirror rows with <mirror-surface>, in the same order', () => {
    expect(PLANAR_MIRROR_ATTRIBUTE_SPECS.slice(0, MIRROR_ATTRIBUTE_SPECS.length).map((s) => s.name)).toEqual(MIRROR_ATTRIBUTE_SPECS.map((s) => s.name));
  });

  it("is the README's attribute table and the generated property types (npm run docs:attributes writes them)", () => {
    const readme = readFileSync('README.md', 'utf8');
    expect(withAttributeTable(readme, attributeMarkdown(PLANAR_MIRROR_ATTRIBUTE_SPECS, ATTRIBUTE_DOCS))).toBe(readme);
    for (const [path, text] of Object.entries(generatedInterfaces(PLANAR_MIRROR_ATTRIBUTE_SPECS, MIRROR_ATTRIBUTE_SPECS, ATTRIBUTE_DOCS))) {
      expect(readFileSync(path, 'utf8'), path).toBe(text);
    }
  });

  it('has the prose of every row, and of no other attribute', () => {
    expect(Object.keys(ATTRIBUTE_DOCS).sort()).toEqual(PLANAR_MIRROR_ATTRIBUTE_SPECS.map((s) => s.name).sort());
    for (const doc of Object.values(ATTRIBUTE_DOCS)) expect(doc.summary.length * doc.doc.length * doc.type.length).toBeGreaterThan(0);
  });
});
