import type { Program } from './gl/program.js';
import type { KTX2Image } from './loaders/ktx2/ktx2-image.js';
import type { PunctualLightSet } from './scene/punctual-lights.js';
import type { TextureColorSpace } from './scene/texture.js';

// Code that only glTF models with certain extensions need (KHR_lights_punctual's shading,
// KHR_texture_basisu's upload), kept out of the entry: the glTF pipeline's lazily loaded chunk
// installs it (install-extension-code.ts) before it returns a model, and the programs and the
// GL layer look it up here when a frame has lights or a texture is a KTX2 one. Until then
// (no glTF read yet) lights are not shaded and there is no KTX2 image to upload. Type-only
// imports: this module stays below every layer.

/** The punctual lights' shader code and uniforms (programs/punctual-uniforms.ts). */
export interface PunctualShading {
  /** The lit fragment shader with the lights' code compiled in. */
  lit(fragment: string): string;
  /** A diffuse-only fragment shader (a mirror's surface, a panel past the recursion limit) with the lights' diffuse code compiled in. */
  diffuse(fragment: string): string;
  /** The lights' uniforms of a program compiled with them. */
  uniforms(program: Program): PunctualUploader;
}

/** Uploads a frame's lights into the program in use. */
export interface PunctualUploader {
  upload(gl: WebGL2RenderingContext, lights: PunctualLightSet): void;
}

/** Uploads `image`'s levels, transcoded for `gl`, into the bound TEXTURE_2D; returns the bytes they take (gl/ktx2-upload.ts). */
export type KTX2Uploader = (gl: WebGL2RenderingContext, image: KTX2Image, colorSpace: TextureColorSpace) => number;

/** What is installed (null: not yet). */
export const extensionCode: { punctual: PunctualShading | null; uploadKTX2: KTX2Uploader | null } = {
  punctual: null,
  uploadKTX2: null,
};
