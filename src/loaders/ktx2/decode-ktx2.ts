import { messageOf, PlanarMirrorError } from '../../errors.js';
import { installExtensionCode } from '../../install-extension-code.js';
import type { BasisModule } from './basis-transcoder.js';
import { basisModule } from './basis-module.js';
import { KTX2Image } from './ktx2-image.js';

/**
 * A KTX2 image (KHR_texture_basisu) checked and ready for the GPU: the transcoder is fetched on
 * the first one, so a model without KTX2 textures never loads it.
 *
 * @throws (rejects with) PlanarMirrorError naming `where`: the transcoder did not load, or the file is not one it reads
 */
export async function decodeKTX2(bytes: Uint8Array, where: string): Promise<KTX2Image> {
  let module: BasisModule;
  try {
    module = await basisModule();
  } catch (error) {
    throw new PlanarMirrorError(`${where}: the Basis Universal transcoder for its KTX2 image did not load (${messageOf(error)})`);
  }
  installExtensionCode(); // its upload (extension-code.ts), for an image decoded outside readGLTFModel
  return new KTX2Image(module, bytes, where);
}
