/**
 * The engine of planar-mirror without the elements: shapes, loaders, the renderer, the math.
 *
 * @packageDocumentation
 */
// `planar-mirror/core`: the engine without the elements, for pages that drive a canvas of
// their own: the Renderer, mirrors and scenes, the pure math (planes, reflections, oblique
// projections, mirror quads) and the geometry builders. Importing it defines no element and
// touches no DOM.
export { Renderer, MAX_RECURSION, type MaskingMode, type RendererSettings } from './render/renderer.js';
export { Mirror, type ClippingMode, type MirrorOptions, type MirrorMaterial, type MirrorShape, type MirrorSurfaceKind } from './render/mirror.js';
export type { EnvironmentImage } from './loaders/load-environment.js';
export { MESH_PLANARITY_TOLERANCE } from './geometry/planar-mesh.js';
export { OrbitCamera } from './render/orbit-camera.js';
export { DirectionalLight } from './render/directional-light.js';
export { defaultLighting, type LightingSettings } from './scene/lighting.js';
export { groundProjectedDirection, noGroundProjection, type GroundProjection } from './scene/ground-projection.js';
export type { ToneMapping } from './math/tone-mapping.js';
export { Scene, type SceneListener } from './scene/scene.js';
export type { SceneObject } from './scene/scene-object.js';
export type { DrawContext, PassKind } from './scene/draw-context.js';
export { MeshObject, type MeshObjectOptions } from './scene/mesh-object.js';
export { InstancedMesh } from './scene/instanced-mesh.js';
export { StaticBatch, STATIC_BATCH_MAX_TRIANGLES, type StaticBatchOptions } from './scene/static-batch.js';
export { MeshInstances, MAX_INSTANCES } from './scene/mesh-instances.js';
export { Teapot, Box, Sphere, Quad, Mesh, type MeshArrays } from './scene/shapes.js';
export { loadOBJ, type LoadOBJOptions } from './loaders/obj/load-obj.js';
export { loadGLTF, type LoadGLTFOptions, type GLTFLoadPhase, type GLTFModel, type GLTFModelContents, type GLTFSource, type ModelPart, type ImageDecoder } from './loaders/gltf/load-gltf.js';
export { frameBounds, type Framing } from './loaders/gltf/model-bounds.js';
export type { MeshMaterial, AlphaMode } from './scene/material.js';
export { Texture, MAX_TEXTURE_SIZE, type TextureOptions, type TextureWrap, type TextureColorSpace, type TextureImage } from './scene/texture.js';
export { loadTexture, type LoadTextureOptions } from './loaders/load-texture.js';
export type { KTX2Image, TranscodedLevel } from './loaders/ktx2/ktx2-image.js';
export type { TranscodeTarget } from './gl/compressed-formats.js';
export { PunctualLightSet, MAX_PUNCTUAL_LIGHTS, type PunctualLight, type PunctualLightType } from './scene/punctual-lights.js';
export type { FrameStats } from './gl/gl-device.js';
export { PlanarMirrorError } from './errors.js';
export { WebGLUnavailableError } from './gl/webgl-unavailable-error.js';
export type { ColorValue } from './text/css-color.js';
export type { PointList } from './text/typed-checks.js';
// The pure math (out-parameter functions in gl-matrix's style) and the geometry builders.
export { normalizePlane, planeDistance, planePoint, transformPlane } from './math/plane.js';
export { reflectionMatrix } from './math/reflection.js';
export { obliqueProjectionNO } from './math/oblique.js';
export { mirrorBasis, mirrorQuadCorners } from './math/mirror-quad.js';
export type { Bounds, MeshData, MorphTarget } from './geometry/mesh-data.js';
export { MeshDeformation } from './scene/mesh-deformation.js';
// glTF animation: what a loaded model's animations, nodes and skins are, and the pure sampler.
export { AnimationClip, type AnimationChannel, type AnimationPath } from './animation/animation-clip.js';
export { NodeTree } from './animation/node-tree.js';
export { Skin } from './animation/skin.js';
export { sampleInto, type Sampler, type Interpolation } from './animation/sampler.js';
export { Playback, type PlaybackStep } from './animation/playback.js';
export { computeBounds, computeSmoothNormals } from './geometry/mesh-data.js';
export { computeTangents } from './geometry/tangents.js';
export { weldVertices, type WeldOptions } from './geometry/weld-vertices.js';
export { createBoxGeometry } from './geometry/box.js';
export { createQuadGeometry } from './geometry/quad.js';
export { createSphereGeometry } from './geometry/sphere.js';
export { createTeapotGeometry } from './geometry/teapot.js';
export { parseOBJ, type ParseOBJOptions } from './loaders/obj/obj.js';
