// The API reports of both entry points (api/*.api.md), from declarations tsc emits into
// temp/api-types. `node scripts/api-report.mjs` rewrites the reports; with `--check` it fails
// when the public surface differs from the committed report (CI), printing the difference.
import { execFileSync } from 'node:child_process';
import { readFileSync, rmSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { Extractor, ExtractorConfig } from '@microsoft/api-extractor';

const root = fileURLToPath(new URL('..', import.meta.url));
const check = process.argv.includes('--check');

rmSync(`${root}temp/api-types`, { recursive: true, force: true });
execFileSync(
  `${root}node_modules/.bin/tsc`,
  ['-p', 'tsconfig.build.json', '--emitDeclarationOnly', '--declarationMap', 'false', '--sourceMap', 'false', '--outDir', 'temp/api-types'],
  { cwd: root, stdio: 'inherit' },
);

let failed = false;
for (const entry of ['planar-mirror', 'planar-mirror-core']) {
  const config = ExtractorConfig.loadFileAndPrepare(`${root}api/${entry}.json`);
  const result = Extractor.invoke(config, { localBuild: !check, showVerboseMessages: false });
  // A link that resolves to nothing, a type the entry forgot: warnings are failures too.
  const warnings = (readFileSync(`${root}api/${entry}.api.md`, 'utf8').match(/\(ae-[\w-]+\)/g) ?? []).length;
  if (warnings > 0) {
    failed = true;
    console.error(`api: ${entry}: ${warnings} API Extractor warning(s) in api/${entry}.api.md (ae-unresolved-link, ae-forgotten-export, …): fix the TSDoc or export the type`);
  }
  if (!result.succeeded) {
    failed = true;
    console.error(`api: ${entry}: the public API changed, or a public signature names a type the entry does not export; run \`npm run api\` and commit api/${entry}.api.md` +
      ` (${result.errorCount} errors, ${result.warningCount} warnings)`);
  } else if (result.apiReportChanged) {
    console.log(`api: ${entry}: report updated (api/${entry}.api.md): review the diff`);
  } else {
    console.log(`api: ${entry}: unchanged`);
  }
}
process.exit(failed ? 1 : 0);
