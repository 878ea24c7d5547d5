import { readFileSync } from 'node:fs';
import ts from 'typescript';
import { describe, expect, it } from 'vitest';
import { propertyName } from '../../src/element/attribute-spec';
import { ATTRIBUTE_DOCS } from '../../src/element/attribute-docs';
import { MIRROR_ATTRIBUTE_SPECS, PLANAR_MIRROR_ATTRIBUTE_SPECS } from '../../src/element/attribute-table';
import { attributeMarkdown, withAttributeTable } from '../../scripts/attribute-markdown';

// The attribute table is the one place an attribute's name, property, type and default are
// written: the README's copy must be current, and the typed property interfaces must name
// exactly its properties.

/** The get accessors declared in the interfaces of a source file. */
function interfaceGetters(path: string): string[] {
  const source = ts.createSourceFile(path, readFileSync(path, 'utf8'), ts.ScriptTarget.Latest);
  const names: string[] = [];
  source.forEachChild((node) => {
    if (!ts.isInterfaceDeclaration(node)) return;
    for (const member of node.members) if (ts.isGetAccessor(member) && ts.isIdentifier(member.name)) names.push(member.name.text);
  });
  return names;
}

describe('attribute table', () => {
  it('names each property as the camelCase of its attribute, once', () => {
    const names = PLANAR_MIRROR_ATTRIBUTE_SPECS.map((spec) => spec.name);
    expect(new Set(names).size).toBe(names.length);
    for (const spec of PLANAR_MIRROR_ATTRIBUTE_SPECS) expect(spec.property, spec.name).toBe(propertyName(spec.name));
  });

  it('gives every list its count and every choice its words, its default among them', () => {
    for (const spec of PLANAR_MIRROR_ATTRIBUTE_SPECS) {
      if (spec.kind === 'list') expect(spec.count, spec.name).toBeGreaterThan(0);
      if (spec.kind === 'choice') expect(spec.choices, spec.name).toContain(spec.default);
      // A boolean attribute is off when absent (HTML): no default of its own.
      if (spec.kind === 'boolean') expect(spec.default, spec.name).toBeNull();
    }
  });

  it('is what the typed property interfaces declare, no more and no fewer', () => {
    const mirror = interfaceGetters('src/element/mirror-attributes.ts');
    const element = interfaceGetters('src/element/planar-mirror-properties.ts');
    expect([...mirror].sort()).toEqual(MIRROR_ATTRIBUTE_SPECS.map((s) => s.property).sort());
    expect([...mirror, ...element].sort()).toEqual(PLANAR_MIRROR_ATTRIBUTE_SPECS.map((s) => s.property).sort());
  });

  it("is the README's attribute table (npm run docs:attributes writes it)", () => {
    const readme = readFileSync('README.md', 'utf8');
    expect(withAttributeTable(readme, attributeMarkdown(PLANAR_MIRROR_ATTRIBUTE_SPECS, ATTRIBUTE_DOCS))).toBe(readme);
  });

  it('has the prose of every row, and of no other attribute', () => {
    expect(Object.keys(ATTRIBUTE_DOCS).sort()).toEqual(PLANAR_MIRROR_ATTRIBUTE_SPECS.map((s) => s.name).sort());
    for (const doc of Object.values(ATTRIBUTE_DOCS)) expect(doc.summary.length * doc.doc.length * doc.type.length).toBeGreaterThan(0);
  });
});
