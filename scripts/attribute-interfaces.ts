import type { AnyAttributeSpec, AttributeDoc } from '../src/element/attribute-spec';

// The typed property interfaces of <planar-mirror> and <mirror-surface>, made from their
// attribute tables (src/element/attribute-table.ts, mirror-attribute-table.ts) and the prose
// (attribute-docs.ts): `npm run docs:attributes` writes src/element/generated/*.ts, and a unit
// test fails when they are out of date. A getter reads the type the docs give; its setter also
// takes null or undefined (the default, as removing the attribute) and, for lists and points,
// the attribute's text (a number property takes text at run time too, but is typed a number).

/** What a property's setter takes beyond what its getter gives. */
function inputOf(spec: AnyAttributeSpec<never>): string {
  const type = spec.type;
  if (type.input) return type.input;
  switch (type.kind) {
    case 'list':
      return 'readonly number[] | string';
    case 'points':
      return 'readonly (readonly [number, number])[] | readonly number[] | string';
    default:
      return '';
  }
}

/** `a | b | a` as `a | b` (the unions here have no `|` inside brackets). */
function union(...types: string[]): string {
  return [...new Set(types.flatMap((type) => type.split(' | ')).filter((t) => t !== ''))].join(' | ');
}

/** The TypeScript of one interface of getter / setter pairs, one per row. */
function propertyInterface(name: string, summary: string, specs: readonly AnyAttributeSpec<never>[], docs: Readonly<Record<string, AttributeDoc>>, readType = (spec: AnyAttributeSpec<never>) => docs[spec.name].type): string {
  const members = specs.map((spec) => {
    const doc = docs[spec.name];
    const read = readType(spec);
    const input = union(inputOf(spec), read, 'null', 'undefined');
    return [
      `  /** ${doc.summary.replace(/\*\//g, '*\\/')} (\`${spec.name}\`) */`,
      `  get ${spec.property}(): ${read};`,
      `  set ${spec.property}(value: ${input});`,
    ].join('\n');
  });
  return [
    '// Written by `npm run docs:attributes` from the attribute table: do not edit.',
    '',
    `/** ${summary} */`,
    `export interface ${name} {`,
    members.join('\n'),
    '}',
    '',
  ].join('\n');
}

const SUMMARY = 'Each takes its typed value (or, for numbers and lists, the attribute\'s text, read as the attribute reads it); null or undefined restores the default, as removing the attribute does; a bad value warns, fires `error` and is ignored (nothing is thrown into the page). Setting a property does not write its attribute.';

/** The generated files, by path from the repository's root: the property interfaces of both elements. */
export function generatedInterfaces(element: readonly AnyAttributeSpec<never>[], mirror: readonly AnyAttributeSpec<never>[], docs: Readonly<Record<string, AttributeDoc>>): Record<string, string> {
  return {
    'src/element/generated/planar-mirror-properties.ts': propertyInterface('PlanarMirrorProperties', `The properties of \`<planar-mirror>\`'s attributes. ${SUMMARY}`, element, docs),
    // Only <planar-mirror>'s own plane can be `none` (read as null).
    'src/element/generated/mirror-surface-properties.ts': propertyInterface('MirrorSurfaceProperties', `The properties of \`<mirror-surface>\`'s attributes (those of \`<planar-mirror>\`'s own mirror). ${SUMMARY}`, mirror, docs, (spec) => (spec.name === 'plane' ? '[number, number, number, number]' : docs[spec.name].type)),
  };
}
