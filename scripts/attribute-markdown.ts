import { defaultText, type AnyAttributeSpec, type AttributeDoc } from '../src/element/attribute-spec';

// The README's attribute table, made from the element's attribute table
// (src/element/attribute-table.ts): `npm run docs:attributes` writes it between the markers,
// and a unit test fails when the README's copy is out of date.

export const START_MARKER = '<!-- attributes: written by `npm run docs:attributes` from src/element/attribute-table.ts -->';
export const END_MARKER = '<!-- /attributes -->';

/** What an absent attribute means, for the table's default column. */
function defaultCell(spec: AnyAttributeSpec<never>): string {
  if (spec.type.kind === 'boolean') return 'absent';
  const text = defaultText(spec);
  return text === null ? 'none' : `\`${text}\``;
}

/** The Markdown table of `specs` with their prose `docs`, one row each, in their order. */
export function attributeMarkdown(specs: readonly AnyAttributeSpec<never>[], docs: Readonly<Record<string, AttributeDoc>>): string {
  const rows = specs.map((spec) => `| \`${spec.name}\` | ${defaultCell(spec)} | ${docs[spec.name].doc.replace(/\|/g, '\\|')} |`);
  return ['| attribute | default | meaning |', '| --- | --- | --- |', ...rows].join('\n');
}

/** `readme` with its generated table replaced by `table`; throws when the markers are missing. */
export function withAttributeTable(readme: string, table: string): string {
  const start = readme.indexOf(START_MARKER);
  const end = readme.indexOf(END_MARKER);
  if (start < 0 || end < start) throw new Error('README.md: the attribute table markers are missing');
  return `${readme.slice(0, start + START_MARKER.length)}\n${table}\n${readme.slice(end)}`;
}
