// Types for the vendored Basis Universal transcoder (basis-transcoder.js): the part of its
// Embind API that ktx2-image.ts uses. The factory resolves to the initialised module.

/** One KTX2 file opened in the transcoder's heap: `close()` and `delete()` free it. */
export interface BasisKTX2File {
  isValid(): boolean;
  getWidth(): number;
  getHeight(): number;
  getLevels(): number;
  getFaces(): number;
  getLayers(): number;
  getHasAlpha(): boolean;
  isUASTC(): boolean;
  isETC1S(): boolean;
  isHDR(): boolean;
  startTranscoding(): boolean;
  getImageTranscodedSizeInBytes(level: number, layer: number, face: number, format: number): number;
  getImageLevelInfo(level: number, layer: number, face: number): { origWidth: number; origHeight: number; width: number; height: number };
  transcodeImage(out: Uint8Array, level: number, layer: number, face: number, format: number, getAlphaForOpaqueFormats: number, channel0: number, channel1: number): number;
  close(): void;
  delete(): void;
}

export interface BasisModule {
  initializeBasis(): void;
  KTX2File: new (bytes: Uint8Array) => BasisKTX2File;
  transcoder_texture_format: Record<string, { value: number }>;
}

declare const createBasisModule: (options?: { locateFile?: (file: string) => string; wasmBinary?: ArrayBuffer | Uint8Array }) => Promise<BasisModule>;
export default createBasisModule;
