// planar-mirror's public API: what a page needs. Importing this module defines the elements
// (in a browser; in Node it only exports). The renderer, the math and the geometry builders are
// on the `planar-mirror/core` subpath (src/core.ts), which defines nothing.
import './define.js';

export { defineElements } from './define.js';
export { PlanarMirrorElement, type ScenePreset } from './element/planar-mirror-element.js';
export { MirrorSurfaceElement, type MirrorSurfaceElementEventMap } from './element/mirror-surface-element.js';
export type { PlanarMirrorElementEventMap, PlanarMirrorCameraChangeDetail } from './element/events.js';
export type { PlanarMirrorProperties } from './element/generated/planar-mirror-properties.js';
export type { MirrorSurfaceProperties } from './element/generated/mirror-surface-properties.js';
export type { PlanarMirrorErrorDetail } from './element/report-error.js';
export type { PlanarMirrorProgressDetail } from './element/model-source.js';
export type { Mirror, ClippingMode, MirrorOptions, MirrorMaterial, MirrorShape, MirrorSurfaceKind } from './render/mirror.js';
export { Scene, type SceneListener } from './scene/scene.js';
export type { SceneObject } from './scene/scene-object.js';
export type { DrawContext, PassKind } from './scene/draw-context.js';
export { MeshObject, type MeshObjectOptions } from './scene/mesh-object.js';
export { Teapot, Box, Sphere, Quad, Mesh, type MeshArrays } from './scene/shapes.js';
export { loadOBJ, type LoadOBJOptions } from './scene/load-obj.js';
export { loadGLTF, type LoadGLTFOptions, type GLTFModel, type GLTFSource, type ModelPart, type ImageDecoder } from './gltf/load-gltf.js';
export type { MeshMaterial, AlphaMode } from './scene/material.js';
export { loadTexture, Texture, type TextureOptions, type LoadTextureOptions, type TextureWrap, type TextureColorSpace, type TextureImage } from './scene/texture.js';
export type { ColorValue } from './text/css-color.js';
export type { FrameStats } from './gl/gl-device.js';
export { PlanarMirrorError } from './errors.js';
export { WebGLUnavailableError } from './gl/webgl-unavailable-error.js';
export type { Bounds, MeshData } from './geometry/mesh-data.js';
