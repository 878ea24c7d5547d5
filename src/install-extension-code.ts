import { extensionCode } from './extension-code.js';
import { uploadKTX2 } from './gl/ktx2-upload.js';
import { PUNCTUAL_SHADING } from './programs/punctual-uniforms.js';

// Imported by the glTF pipeline only (loaders/gltf/gltf-pipeline.ts), so this code and what it
// imports travel in the pipeline's lazy chunk, not in the entry (extension-code.ts says why).

/** Makes KHR_lights_punctual's shading and KTX2 uploads available to every device; idempotent. */
export function installExtensionCode(): void {
  extensionCode.punctual = PUNCTUAL_SHADING;
  extensionCode.uploadKTX2 = (gl, image, colorSpace) => uploadKTX2(gl, image, colorSpace).bytes;
}
