// A plain static file server over the repository (no bundler, no transforms), as a page's own
// server would serve the no-build bundle, three.js's modules and the models.
import { createReadStream, statSync } from 'node:fs';
import { createServer } from 'node:http';
import { extname, join, normalize, resolve } from 'node:path';

const TYPES = {
  '.html': 'text/html; charset=utf-8', '.js': 'text/javascript', '.mjs': 'text/javascript', '.json': 'application/json',
  '.map': 'application/json', '.wasm': 'application/wasm', '.glb': 'model/gltf-binary', '.gltf': 'model/gltf+json',
  '.bin': 'application/octet-stream', '.png': 'image/png', '.jpg': 'image/jpeg', '.hdr': 'application/octet-stream',
};

/** Serves `root` on 127.0.0.1:`port` (and `mounts`: URL prefix → folder); resolves with the server once it listens. */
export function serveStatic(root, port, mounts = {}) {
  const server = createServer((request, response) => {
    let pathname = decodeURIComponent(new URL(request.url, 'http://x').pathname);
    const prefix = Object.keys(mounts).find((p) => pathname.startsWith(p));
    const base = resolve(prefix ? mounts[prefix] : root);
    if (prefix) pathname = pathname.slice(prefix.length);
    const path = normalize(join(base, pathname));
    let size = -1;
    try {
      if (path.startsWith(base)) size = statSync(path).isFile() ? statSync(path).size : -1;
    } catch { /* not there */ }
    if (size < 0) {
      response.writeHead(404).end();
      return;
    }
    response.writeHead(200, {
      'content-type': TYPES[extname(path)] ?? 'application/octet-stream',
      'content-length': size,
      'cache-control': 'no-store',
    });
    createReadStream(path).pipe(response);
  });
  return new Promise((done) => server.listen(port, '127.0.0.1', () => done(server)));
}
