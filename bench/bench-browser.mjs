// What both bench runners (run.mjs, copy-methods.mjs) start: a Vite dev server on 127.0.0.1 and
// headless Chromium with the browser tests' flags.
import { readFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from '@playwright/test';
import { createServer } from 'vite';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');

/** The browser tests' flags (software WebGL2 here), read from playwright.config.ts, then `extra`. */
export function chromiumArgs(extra = []) {
  const text = readFileSync(join(root, 'playwright.config.ts'), 'utf8');
  const block = /args:\s*\[([\s\S]*?)\]/.exec(text);
  const flags = block ? [...block[1].matchAll(/'([^']+)'/g)].map((m) => m[1]) : [];
  return [...flags, ...extra];
}

/**
 * A Vite dev server for the repository on 127.0.0.1:`port` (no HMR, no watcher), listening. Its
 * pre-bundled dependencies go to a cache of the port's own: servers of other checkouts that share
 * one node_modules (worktrees) would otherwise re-bundle node_modules/.vite under it, and its
 * pages then fail with "Outdated Optimize Dep".
 */
export async function startServer(port, optimizeDeps) {
  const server = await createServer({
    root,
    cacheDir: join(root, 'node_modules', `.vite-bench-${port}`),
    configFile: false,
    logLevel: 'warn',
    server: { host: '127.0.0.1', port, strictPort: true, hmr: false, watch: null },
    optimizeDeps,
  });
  await server.listen();
  return server;
}

/** Headless Chromium ($PLANAR_MIRROR_CHROMIUM, else Debian's) with the tests' flags and `extraArgs`. */
export function launchBrowser(extraArgs = []) {
  return chromium.launch({ executablePath: process.env.PLANAR_MIRROR_CHROMIUM ?? '/usr/bin/chromium', args: chromiumArgs(extraArgs) });
}
