// planar-mirror's public API. Importing this module defines the elements (in a browser).
import './define';

export { defineElements } from './define';
export { PlanarMirrorElement, MAX_PIXEL_RATIO, type ScenePreset } from './element/planar-mirror-element';
export { MirrorSurfaceElement } from './element/mirror-surface-element';
export type { PlanarMirrorErrorDetail } from './element/report-error';
export { CONTROL_KEYS } from './element/camera-controls';
export { Mirror, CLIPPING_MODES, type ClippingMode, type MirrorOptions } from './render/mirror';
export { Renderer, MAX_RECURSION, MASKING_MODES, type MaskingMode, type RendererSettings } from './render/renderer';
export { Scene } from './scene/scene';
export type { SceneObject } from './scene/scene-object';
export type { DrawContext, PassKind } from './scene/draw-context';
export { MeshObject, type MeshObjectOptions } from './scene/mesh-object';
export { Teapot, Box, Sphere, Quad, Mesh, type MeshArrays } from './scene/shapes';
export { loadOBJ } from './scene/load-obj';
export type { LitMaterial } from './scene/lit-program';
export type { FrameStats } from './gl/gl-device';
export { PlanarMirrorError } from './errors';
export { WebGLUnavailableError } from './gl/webgl-unavailable-error';
export * from './math/index';
export * from './geometry/index';
