/// <reference types="vite/client" />

// custom-elements.json, bundled by the plugin in vite.config.ts.
declare module 'virtual:planar-mirror-manifest' {
  const manifest: import('./manifest-types').Manifest;
  export default manifest;
}
