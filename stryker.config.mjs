// Mutation testing (`npm run mutate`): Stryker changes the pure code one operator at a time and
// expects the unit tests to notice. Only code Node can test is mutated: the math, the text
// parsers and the render set-up kept free of GL; the GL passes are tested in the browser, out of
// Stryker's reach.
/** @type {import('@stryker-mutator/api/core').PartialStrykerOptions} */
export default {
  testRunner: 'vitest',
  // The unit suite less the slow OBJ suites, which test no mutated file but through the decimal
  // scanner, tested directly (vitest.stryker.config.ts says more).
  vitest: { configFile: 'vitest.stryker.config.ts' },
  mutate: [
    'src/math/**/*.ts',
    '!src/math/index.ts',
    'src/text/**/*.ts',
    '!src/text/index.ts',
    'src/render/child-level.ts',
    'src/render/shadow-cache.ts',
    'src/programs/panel-lighting.ts',
  ],
  // The sandbox gets only what the unit tests read: the tree is shared, and browser runs write
  // into test-results/ while Stryker copies it.
  ignorePatterns: ['**', '!src/**', '!tests/unit/**', '!public/**', '!package.json', '!tsconfig.json', '!vitest.config.ts', '!vitest.stryker.config.ts'],
  coverageAnalysis: 'perTest',
  // Static mutants (module-level constants such as MIN_NORMAL_LENGTH) cannot be traced to the
  // tests that cover them, so each re-runs the whole unit suite: about a twentieth of the
  // mutants and most of the time. They are left out (listed as ignored in the report) to keep
  // the run fit for CI; `npm run mutate -- --ignoreStatic false` runs them too.
  ignoreStatic: true,
  // A mutant that loops forever is killed (a timeout counts as detected) after this much longer
  // than its tests took in the initial run; Stryker's 5 s default made each such mutant slow.
  timeoutMS: 3000,
  concurrency: 2,
  // Below 90% of mutants killed the run fails.
  thresholds: { high: 95, low: 90, break: 90 },
  reporters: ['clear-text', 'progress', 'html'],
  htmlReporter: { fileName: 'reports/mutation/index.html' },
  tempDirName: '.stryker-tmp',
  cleanTempDir: 'always',
};
