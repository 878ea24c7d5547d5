/**
 * `<planar-mirror>` and `<mirror-surface>`: a WebGL2 web component of real-time planar mirrors.
 * This entry defines the elements and exports their types.
 *
 * @packageDocumentation
 */
// planar-mirror's public API: the elements and what a page passes to them or reads from them.
// Importing this module defines the elements (in a browser; in Node it only exports). The
// renderer, the shapes, the loaders, the math and the geometry builders are on the
// `planar-mirror/core` subpath (src/core.ts), which defines nothing; the no-build bundle has both
// (src/bundle.ts).
import './define.js';

export { defineElements } from './define.js';
export { PlanarMirrorElement } from './element/planar-mirror-element.js';
export { MirrorSurfaceElement, type MirrorSurfaceElementEventMap } from './element/mirror-surface-element.js';
export type { PlanarMirrorElementEventMap, PlanarMirrorCameraChangeDetail, PlanarMirrorModelVisibilityDetail } from './element/events.js';
export type { HotspotUpdate, PositionAndNormal } from './element/hotspots.js';
export type { PlanarMirrorProperties } from './element/generated/planar-mirror-properties.js';
export type { MirrorSurfaceProperties } from './element/generated/mirror-surface-properties.js';
export type { PlanarMirrorErrorDetail } from './element/report-error.js';
export type { PlanarMirrorProgressDetail, PlanarMirrorLoadPhase } from './element/model-source.js';
export type { PlayAnimationOptions, PlanarMirrorLoopDetail } from './element/animation-player.js';
export type { PlanarMirrorAnimationAPI } from './element/animation-api.js';
export type { PlanarMirrorViewerAPI } from './element/viewer-api.js';
export type { PlanarMirrorEnvironmentChangeDetail } from './element/environment-source.js';
export { PlanarMirrorError } from './errors.js';
export { WebGLUnavailableError } from './gl/webgl-unavailable-error.js';
// What the element's script API takes and gives: addMirror's mirrors, the scene, the model, the stats.
export type { Mirror, ClippingMode, MirrorOptions, MirrorMaterial, MirrorShape, MirrorSurfaceKind } from './render/mirror.js';
export type { MeshArrays } from './geometry/mesh-arrays.js';
export type { PointList } from './text/typed-checks.js';
export type { ColorValue } from './text/css-color.js';
export { Scene, type SceneListener } from './scene/scene.js';
export type { SceneObject } from './scene/scene-object.js';
export type { DrawContext, PassKind } from './scene/draw-context.js';
export type { GLTFModel, GLTFModelContents } from './loaders/gltf/gltf-model.js';
export type { AnimationClip, AnimationChannel, AnimationPath } from './animation/animation-clip.js';
export type { Sampler, Interpolation } from './animation/sampler.js';
export type { NodeTree } from './animation/node-tree.js';
export type { Skin } from './animation/skin.js';
export type { MeshDeformation } from './scene/mesh-deformation.js';
export type { MeshInstances } from './scene/mesh-instances.js';
export type { ModelPart } from './loaders/gltf/model-part.js';
export type { Bounds, MeshData, MorphTarget } from './geometry/mesh-data.js';
export type { MeshMaterial, AlphaMode } from './scene/material.js';
export type { Texture, TextureOptions, TextureWrap, TextureColorSpace, TextureImage } from './scene/texture.js';
export type { KTX2Image, TranscodedLevel } from './loaders/ktx2/ktx2-image.js';
export type { TranscodeTarget } from './gl/compressed-formats.js';
export type { PunctualLight, PunctualLightSet, PunctualLightType } from './scene/punctual-lights.js';
export type { FrameStats } from './gl/gl-device.js';
