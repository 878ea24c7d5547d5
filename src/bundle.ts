// The no-build bundle's entry (dist/planar-mirror.bundle.js, `planar-mirror/bundle`): a plain
// page loads one file, so it has both entries' names: the elements (index.ts) and the engine,
// shapes, loaders and math (core.ts). Both name the same modules, so nothing is there twice.
export * from './index.js';
export * from './core.js';
// The main entry names Texture as a type only (a model's textures); here it is the class too.
export { Texture } from './scene/texture.js';
