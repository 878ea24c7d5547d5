// Proves the harness: a real WebGL2 context with an 8-bit stencil buffer that masks drawing.
// The left half of the canvas is tagged in the stencil, then a full-screen quad is drawn with
// stencil EQUAL 1; colour must land only where the mask was written.
const canvas = document.getElementById('c') as HTMLCanvasElement;
const gl = canvas.getContext('webgl2', { stencil: true, antialias: false, preserveDrawingBuffer: true });

function compile(type: number, source: string): WebGLShader {
  const shader = gl!.createShader(type)!;
  gl!.shaderSource(shader, source);
  gl!.compileShader(shader);
  if (!gl!.getShaderParameter(shader, gl!.COMPILE_STATUS)) throw new Error(gl!.getShaderInfoLog(shader) ?? '');
  return shader;
}

function run(): Record<string, unknown> {
  if (!gl) return { webgl2: false };
  const program = gl.createProgram()!;
  gl.attachShader(program, compile(gl.VERTEX_SHADER, `#version 300 es
    in vec2 p; uniform vec4 rect;
    void main() { gl_Position = vec4(mix(rect.xy, rect.zw, p), 0.0, 1.0); }`));
  gl.attachShader(program, compile(gl.FRAGMENT_SHADER, `#version 300 es
    precision mediump float; uniform vec4 color; out vec4 o;
    void main() { o = color; }`));
  gl.linkProgram(program);
  gl.useProgram(program);
  const buffer = gl.createBuffer();
  gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
  gl.bufferData(gl.ARRAY_BUFFER, new Float32Array([0, 0, 1, 0, 0, 1, 1, 1]), gl.STATIC_DRAW);
  const location = gl.getAttribLocation(program, 'p');
  gl.enableVertexAttribArray(location);
  gl.vertexAttribPointer(location, 2, gl.FLOAT, false, 0, 0);
  const rect = gl.getUniformLocation(program, 'rect');
  const color = gl.getUniformLocation(program, 'color');

  gl.clearColor(0, 0, 0, 1);
  gl.clearStencil(0);
  gl.clear(gl.COLOR_BUFFER_BIT | gl.STENCIL_BUFFER_BIT);
  gl.enable(gl.STENCIL_TEST);
  // Mask: the left half, stencil := 1, colour writes off.
  gl.colorMask(false, false, false, false);
  gl.stencilFunc(gl.ALWAYS, 1, 0xff);
  gl.stencilOp(gl.KEEP, gl.KEEP, gl.REPLACE);
  gl.uniform4f(rect, -1, -1, 0, 1);
  gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4);
  // Draw everywhere, but only where stencil == 1.
  gl.colorMask(true, true, true, true);
  gl.stencilFunc(gl.EQUAL, 1, 0xff);
  gl.stencilOp(gl.KEEP, gl.KEEP, gl.KEEP);
  gl.uniform4f(rect, -1, -1, 1, 1);
  gl.uniform4f(color, 1, 0, 0, 1);
  gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4);

  const pixels = new Uint8Array(64 * 64 * 4);
  gl.readPixels(0, 0, 64, 64, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
  let redInside = 0;
  let redOutside = 0;
  for (let y = 0; y < 64; y++) {
    for (let x = 0; x < 64; x++) {
      const red = pixels[(y * 64 + x) * 4] > 200;
      if (x < 32 && red) redInside++;
      if (x >= 32 && red) redOutside++;
    }
  }
  return {
    webgl2: true,
    stencilBits: gl.getParameter(gl.STENCIL_BITS) as number,
    contextStencil: gl.getContextAttributes()?.stencil ?? false,
    renderer: gl.getParameter(gl.RENDERER) as string,
    redInside,
    redOutside,
    glError: gl.getError(),
  };
}

(window as unknown as { harnessResult: unknown }).harnessResult = run();
