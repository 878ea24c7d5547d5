// Numeric limits shared by the text parsers (src/text/) and the render layer, kept here, below
// both, so that a parser never imports the renderer to learn how far the camera may go.

/**
 * The furthest the camera orbits from its target, in units: `camera-orbit` accepts up to this
 * and the controls zoom out to it. The depth range follows the scene (math/depth-range.ts), so
 * the scene stays drawn out here; the limit only keeps a typo or a long scroll finite.
 */
export const MAX_CAMERA_DISTANCE = 1000;

/**
 * The largest mirror width or height, in scene units: ten times the farthest camera distance,
 * so a floor this size reaches the horizon from every orbit. Larger quads break in float32 on
 * the GPU: positions interpolated across them drift (at 1e5 the shadows on the floor move), at
 * about 3e5 SwiftShader draws the floor over the whole frame, the teapot gone, and at 1e9 the
 * mirror vanishes. So larger sizes are refused, with a warning, rather than drawn wrong.
 */
export const MAX_MIRROR_SIZE = 10 * MAX_CAMERA_DISTANCE;
