import { execFile } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { createServer } from 'node:http';
import type { AddressInfo } from 'node:net';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { promisify } from 'node:util';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '../../..');

/** A page served with a Content-Security-Policy of its own. */
export interface PolicyPage {
  /** The `content-security-policy` header of every file under `/<name>/`. */
  policy: string;
  /** The page's module script (served as `/<name>/page.js`, loaded by `/<name>/`). */
  script: string;
}

export interface PolicyServer {
  origin: string;
  close(): Promise<void>;
}

/**
 * Builds the no-build bundle (what a plain page loads) into a folder of its own and serves, for
 * each named page, `/<name>/` (a `<planar-mirror>` in markup), `/<name>/page.js` and
 * `/<name>/planar-mirror.bundle.js` under that page's policy. Nothing else is served.
 */
export async function servePolicyPages(pages: Record<string, PolicyPage>): Promise<PolicyServer> {
  const out = mkdtempSync(join(tmpdir(), 'planar-mirror-policy-'));
  let bundle: string;
  try {
    await promisify(execFile)(join(root, 'node_modules/.bin/vite'), ['build', '-c', 'vite.bundle.config.ts', '--outDir', out, '--logLevel', 'warn'], { cwd: root });
    bundle = readFileSync(join(out, 'planar-mirror.bundle.js'), 'utf8');
  } finally {
    rmSync(out, { recursive: true, force: true });
  }
  const server = createServer((request, response) => {
    const [, name, file] = new URL(request.url ?? '/', 'http://x').pathname.split('/');
    const page = pages[name];
    const body: Record<string, [string, string]> = page
      ? {
          '': ['text/html', `<!doctype html><html><head><meta charset="utf-8"><link rel="icon" href="data:,"><script type="module" src="/${name}/page.js"></script></head><body><planar-mirror paused time="1" style="display:block;width:160px;height:120px">No WebGL2</planar-mirror></body></html>`],
          'page.js': ['text/javascript', page.script],
          'planar-mirror.bundle.js': ['text/javascript', bundle],
        }
      : {};
    const entry = body[file ?? ''];
    if (!page || !entry) {
      response.writeHead(404).end();
      return;
    }
    response.writeHead(200, { 'content-type': entry[0], 'content-security-policy': page.policy }).end(entry[1]);
  });
  await new Promise<void>((done) => server.listen(0, '127.0.0.1', done));
  return {
    origin: `http://127.0.0.1:${(server.address() as AddressInfo).port}`,
    close: () => new Promise<void>((done) => server.close(() => done())),
  };
}
