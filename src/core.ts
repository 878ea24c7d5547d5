// `planar-mirror/core`: the engine without the elements, for pages that drive a canvas of
// their own: the Renderer, mirrors and scenes, the pure math (planes, reflections, oblique
// projections, mirror quads) and the geometry builders. Importing it defines no element and
// touches no DOM.
export { Renderer, MAX_RECURSION, MASKING_MODES, type MaskingMode, type RendererSettings } from './render/renderer.js';
export type { EnvironmentImage } from './loaders/load-environment.js';
export { Mirror, CLIPPING_MODES, MIRROR_SHAPES, type ClippingMode, type MirrorOptions, type MirrorMaterial, type MirrorShape, type MirrorSurfaceKind } from './render/mirror.js';
export { MESH_PLANARITY_TOLERANCE } from './geometry/planar-mesh.js';
export { OrbitCamera } from './render/orbit-camera.js';
export { DirectionalLight } from './render/directional-light.js';
export { defaultLighting, type LightingSettings } from './scene/lighting.js';
export { Scene, type SceneListener } from './scene/scene.js';
export type { SceneObject } from './scene/scene-object.js';
export type { DrawContext, PassKind } from './scene/draw-context.js';
export { MeshObject, type MeshObjectOptions } from './scene/mesh-object.js';
export { Teapot, Box, Sphere, Quad, Mesh, type MeshArrays } from './scene/shapes.js';
export { loadOBJ, type LoadOBJOptions } from './scene/load-obj.js';
export { loadGLTF, type LoadGLTFOptions, type GLTFModel, type GLTFSource, type ModelPart, type ImageDecoder } from './gltf/load-gltf.js';
export { frameBounds, type Framing } from './gltf/model-bounds.js';
export type { MeshMaterial, AlphaMode } from './scene/material.js';
export { loadTexture, Texture, MAX_TEXTURE_SIZE, type TextureOptions, type LoadTextureOptions, type TextureWrap, type TextureColorSpace, type TextureImage } from './scene/texture.js';
export type { FrameStats } from './gl/gl-device.js';
export { PlanarMirrorError } from './errors.js';
export { WebGLUnavailableError } from './gl/webgl-unavailable-error.js';
export * from './math/index.js';
export * from './text/index.js';
export * from './geometry/index.js';
