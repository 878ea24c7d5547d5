import { defineConfig } from '@playwright/test';
import base from './playwright.config';

// `npm run fidelity`: the fidelity harness (tests/fidelity), with the browser tests' Chromium and
// server; not part of `npm test` (see docs/FIDELITY.md).
export default defineConfig({
  ...base,
  testDir: 'tests/fidelity',
  testMatch: '**/*.spec.ts',
  timeout: 180_000,
  retries: 0,
});
