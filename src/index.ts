// planar-mirror's public API. Importing this module defines the elements (in a browser).
import './define.js';

export { defineElements } from './define.js';
export { PlanarMirrorElement, MAX_PIXEL_RATIO, type ScenePreset, type PlanarMirrorDebugInfo } from './element/planar-mirror-element.js';
export { MirrorSurfaceElement } from './element/mirror-surface-element.js';
export type { PlanarMirrorErrorDetail } from './element/report-error.js';
export { CONTROL_KEYS } from './element/camera-controls.js';
export { Mirror, CLIPPING_MODES, type ClippingMode, type MirrorOptions } from './render/mirror.js';
export { Renderer, MAX_RECURSION, MASKING_MODES, type MaskingMode, type RendererSettings } from './render/renderer.js';
export { Scene } from './scene/scene.js';
export type { SceneObject } from './scene/scene-object.js';
export type { DrawContext, PassKind } from './scene/draw-context.js';
export { MeshObject, type MeshObjectOptions } from './scene/mesh-object.js';
export { Teapot, Box, Sphere, Quad, Mesh, type MeshArrays } from './scene/shapes.js';
export { loadOBJ } from './scene/load-obj.js';
export type { LitMaterial } from './scene/lit-program.js';
export type { FrameStats } from './gl/gl-device.js';
export { PlanarMirrorError } from './errors.js';
export { WebGLUnavailableError } from './gl/webgl-unavailable-error.js';
export * from './math/index.js';
export * from './geometry/index.js';
