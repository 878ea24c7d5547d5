// Writes README.md's attribute table and the elements' typed property interfaces
// (src/element/generated/) from the attribute tables (src/element/attribute-table.ts, loaded
// through Vite's module runner). With `--check` it only reports whether they are current
// (tests/unit/attribute-table.test.ts checks too).
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { runnerImport } from 'vite';

const root = fileURLToPath(new URL('..', import.meta.url));
const options = { configFile: false, logLevel: 'silent' };
const { module: table } = await runnerImport(`${root}src/element/attribute-table.ts`, options);
const { module: prose } = await runnerImport(`${root}src/element/attribute-docs.ts`, options);
const { module: markdown } = await runnerImport(`${root}scripts/attribute-markdown.ts`, options);
const { module: interfaces } = await runnerImport(`${root}scripts/attribute-interfaces.ts`, options);
const readme = readFileSync(`${root}README.md`, 'utf8');
const files = {
  'README.md': markdown.withAttributeTable(readme, markdown.attributeMarkdown(table.PLANAR_MIRROR_ATTRIBUTE_SPECS, prose.ATTRIBUTE_DOCS)),
  ...interfaces.generatedInterfaces(table.PLANAR_MIRROR_ATTRIBUTE_SPECS, table.MIRROR_ATTRIBUTE_SPECS, prose.ATTRIBUTE_DOCS),
};
const check = process.argv.includes('--check');
let stale = false;
for (const [path, text] of Object.entries(files)) {
  const current = existsSync(`${root}${path}`) ? readFileSync(`${root}${path}`, 'utf8') : null;
  if (current === text) continue;
  if (check) {
    console.error(`${path}: out of date; run \`npm run docs:attributes\``);
    stale = true;
  } else {
    mkdirSync(dirname(`${root}${path}`), { recursive: true });
    writeFileSync(`${root}${path}`, text);
    console.log(`${path}: written from the attribute table`);
  }
}
if (stale) process.exit(1);
