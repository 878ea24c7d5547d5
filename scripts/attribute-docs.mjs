// Writes README.md's attribute table from the element's attribute table
// (src/element/attribute-table.ts, loaded through Vite's module runner). With `--check` it
// only reports whether the README is current (tests/unit/attribute-table.test.ts checks too).
import { readFileSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { runnerImport } from 'vite';

const root = fileURLToPath(new URL('..', import.meta.url));
const options = { configFile: false, logLevel: 'silent' };
const { module: table } = await runnerImport(`${root}src/element/attribute-table.ts`, options);
const { module: prose } = await runnerImport(`${root}src/element/attribute-docs.ts`, options);
const { module: markdown } = await runnerImport(`${root}scripts/attribute-markdown.ts`, options);
const path = `${root}README.md`;
const readme = readFileSync(path, 'utf8');
const next = markdown.withAttributeTable(readme, markdown.attributeMarkdown(table.PLANAR_MIRROR_ATTRIBUTE_SPECS, prose.ATTRIBUTE_DOCS));
if (process.argv.includes('--check')) {
  if (next !== readme) {
    console.error('README.md: the attribute table is out of date; run `npm run docs:attributes`');
    process.exit(1);
  }
} else if (next !== readme) {
  writeFileSync(path, next);
  console.log('README.md: attribute table written');
}
