// `planar-mirror/core`: the engine without the elements, for pages that drive a canvas of
// their own: the Renderer, mirrors and scenes, the pure math (planes, reflections, oblique
// projections, mirror quads) and the geometry builders. Importing it defines no element and
// touches no DOM.
export { Renderer, MAX_RECURSION, MASKING_MODES, type MaskingMode, type RendererSettings } from './render/renderer.js';
export { Mirror, CLIPPING_MODES, type ClippingMode, type MirrorOptions } from './render/mirror.js';
export { Scene } from './scene/scene.js';
export type { SceneObject } from './scene/scene-object.js';
export type { DrawContext, PassKind } from './scene/draw-context.js';
export { MeshObject, type MeshObjectOptions } from './scene/mesh-object.js';
export { Teapot, Box, Sphere, Quad, Mesh, type MeshArrays } from './scene/shapes.js';
export { loadOBJ, type LoadOBJOptions } from './scene/load-obj.js';
export type { LitMaterial } from './scene/lit-program.js';
export type { FrameStats } from './gl/gl-device.js';
export { PlanarMirrorError } from './errors.js';
export { WebGLUnavailableError } from './gl/webgl-unavailable-error.js';
export * from './math/index.js';
export * from './geometry/index.js';
