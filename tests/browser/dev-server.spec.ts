import { spawn, type ChildProcess } from 'node:child_process';
import { createServer } from 'node:net';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { expect, test } from '@playwright/test';
import { testServerCommand } from './helpers/test-server';

// The README's two commands in two terminals: `npm start` (the playground), then `npm test`,
// whose browser tests start a dev server of their own. Both must serve side by side.

const root = resolve(dirname(fileURLToPath(import.meta.url)), '../..');

async function freePort(): Promise<number> {
  return new Promise((done, fail) => {
    const server = createServer();
    server.once('error', fail);
    server.listen(0, '127.0.0.1', () => {
      const { port } = server.address() as { port: number };
      server.close(() => done(port));
    });
  });
}

/** Starts a shell command in its own process group; its output is kept for failure messages. */
function start(command: string): { child: ChildProcess; output: () => string } {
  let output = '';
  const child = spawn(command, { cwd: root, shell: true, detached: true, env: { ...process.env, CI: '' } });
  child.stdout?.on('data', (chunk) => (output += chunk));
  child.stderr?.on('data', (chunk) => (output += chunk));
  return { child, output: () => output };
}

function stop(child: ChildProcess): void {
  if (child.pid !== undefined && child.exitCode === null) process.kill(-child.pid, 'SIGTERM');
}

/** Polls a URL until it answers 200; null if the process exited first or time ran out. */
async function served(url: string, child: ChildProcess, timeoutMs: number): Promise<string | null> {
  const end = Date.now() + timeoutMs;
  while (Date.now() < end && child.exitCode === null) {
    try {
      const response = await fetch(url);
      if (response.ok) return await response.text();
    } catch {
      // Not listening yet.
    }
    await new Promise((done) => setTimeout(done, 250));
  }
  return null;
}

test('npm start and the test server run side by side', async () => {
  test.setTimeout(90_000);
  const [startPort, testPort] = [await freePort(), await freePort()];
  // Its own `npm start` bypasses Vite's command lock too: a developer's `npm start` (the README's
  // first command) may be running already, and must not fail this test (issue #25).
  const playground = start(`npm start -- --port ${startPort} --strictPort --bypass-lock`);
  let tests: ReturnType<typeof start> | null = null;
  try {
    const page = await served(`http://127.0.0.1:${startPort}/`, playground.child, 60_000);
    expect(page, `npm start did not serve:\n${playground.output()}`).toContain('<planar-mirror');
    tests = start(testServerCommand(testPort));
    const testPage = await served(`http://127.0.0.1:${testPort}/tests/browser/pages/stencil.html`, tests.child, 30_000);
    expect(testPage, `the test server did not start beside npm start:\n${tests.output()}`).not.toBeNull();
    // The playground is still there.
    expect(await served(`http://127.0.0.1:${startPort}/`, playground.child, 5_000)).toContain('<planar-mirror');
  } finally {
    stop(playground.child);
    if (tests) stop(tests.child);
  }
});
