import { defineConfig } from 'vite';

// The dev server hosts the playground (index.html) and the browser-test pages
// (tests/browser/pages). It listens on 127.0.0.1 only.
export default defineConfig({
  server: { host: '127.0.0.1', port: 5173, strictPort: false },
  preview: { host: '127.0.0.1' },
  build: { outDir: 'dist-site', target: 'es2022' },
});
