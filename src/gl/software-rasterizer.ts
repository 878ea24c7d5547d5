/**
 * Names of renderers that rasterize on the CPU: Chromium's SwiftShader (its fallback without
 * a usable GPU, and in most CI), Mesa's llvmpipe and softpipe, Windows's WARP ("Microsoft Basic
 * Render Driver"), Apple's software renderer. Matched in the unmasked renderer string, which
 * browsers give in full or in part (Firefox shortens it but keeps these words).
 */
const SOFTWARE_RENDERERS = /swiftshader|llvmpipe|softpipe|basic render|software/i;

/** Whether a renderer string names a software rasterizer (an empty or unknown name is taken for hardware). */
export function isSoftwareRenderer(name: string): boolean {
  return SOFTWARE_RENDERERS.test(name);
}

/** The context's renderer as the browser reports it: unmasked where the browser allows it. */
export function rendererName(gl: WebGL2RenderingContext): string {
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  const name: unknown = info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER);
  return typeof name === 'string' ? name : '';
}
