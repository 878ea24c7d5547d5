import { existsSync } from 'node:fs';
import { defineConfig } from '@playwright/test';
import { testServerCommand } from './tests/browser/helpers/test-server';

// Debian's Chromium where it exists (browsers cannot be downloaded on our machines),
// PLANAR_MIRROR_CHROMIUM to override, Playwright's own browser elsewhere.
const systemChromium = '/usr/bin/chromium';
const executablePath =
  process.env.PLANAR_MIRROR_CHROMIUM ?? (existsSync(systemChromium) ? systemChromium : undefined);

const port = Number(process.env.PLANAR_MIRROR_TEST_PORT ?? 5199);

export default defineConfig({
  testDir: 'tests/browser',
  testMatch: '**/*.spec.ts',
  // One reference image per test, no platform suffix: the tolerance absorbs renderer drift.
  snapshotPathTemplate: '{testDir}/__screenshots__/{testFileName}/{arg}{ext}',
  timeout: 60_000,
  expect: { timeout: 20_000 },
  fullyParallel: false,
  workers: 1,
  retries: process.env.CI ? 1 : 0,
  reporter: process.env.CI ? [['list']] : [['list']],
  use: {
    baseURL: `http://127.0.0.1:${port}`,
    viewport: { width: 320, height: 240 },
    deviceScaleFactor: 1,
    launchOptions: {
      executablePath,
      args: [
        '--no-sandbox',
        '--disable-gpu',
        '--disable-quic',
        '--no-first-run',
        '--disable-background-networking',
        '--disable-component-update',
        '--disable-sync',
        '--enable-unsafe-swiftshader',
        '--use-angle=swiftshader',
      ],
    },
  },
  webServer: {
    command: testServerCommand(port),
    env: { PLANAR_MIRROR_TEST_SERVER: '1' },
    url: `http://127.0.0.1:${port}/tests/browser/pages/stencil.html`,
    reuseExistingServer: !process.env.CI,
    timeout: 60_000,
  },
});
