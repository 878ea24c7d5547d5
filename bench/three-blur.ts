// The three.js side of the glossy-floor case (issue #15): drei's MeshReflectorMaterial needs
// React, so the stand-in is three's own Reflector with a two-pass (separable) Gaussian run on
// its render target after each reflection pass, at the target's full size (960 x 540): the
// blur a "blurred reflector" costs. Its radius is fixed (no contact hardening, which would need
// a depth pass more): σ = 6 target pixels, 13 bilinear taps a pass.
import { Mesh, OrthographicCamera, PlaneGeometry, Scene, ShaderMaterial, Vector2, WebGLRenderTarget, type WebGLRenderer } from 'three';
import type { Reflector } from 'three/examples/jsm/objects/Reflector.js';

const SIGMA = 6;
const PAIRS = 6;

function kernel(): { offsets: number[]; weights: number[] } {
  const texel = (i: number) => Math.exp((-i * i) / (2 * SIGMA * SIGMA));
  let total = texel(0);
  for (let i = 1; i <= 2 * PAIRS; i++) total += 2 * texel(i);
  const offsets = [0];
  const weights = [texel(0) / total];
  for (let i = 1; i <= PAIRS; i++) {
    const a = texel(2 * i - 1);
    const b = texel(2 * i);
    offsets.push(((2 * i - 1) * a + 2 * i * b) / (a + b));
    weights.push((a + b) / total);
  }
  return { offsets, weights };
}

/** Blurs `reflector`'s target after each of its passes, with two full-screen passes through a second target. */
export function blurReflector(renderer: WebGLRenderer, reflector: Reflector): void {
  const target = reflector.getRenderTarget();
  const temp = new WebGLRenderTarget(target.width, target.height);
  const { offsets, weights } = kernel();
  const material = new ShaderMaterial({
    uniforms: { uSource: { value: null }, uStep: { value: new Vector2() }, uOffsets: { value: offsets }, uWeights: { value: weights } },
    vertexShader: 'varying vec2 vUv; void main() { vUv = uv; gl_Position = vec4(position.xy, 0.0, 1.0); }',
    fragmentShader: `uniform sampler2D uSource; uniform vec2 uStep; uniform float uOffsets[${PAIRS + 1}]; uniform float uWeights[${PAIRS + 1}];
      varying vec2 vUv;
      void main() {
        vec4 c = texture2D(uSource, vUv) * uWeights[0];
        for (int i = 1; i <= ${PAIRS}; i++) {
          c += texture2D(uSource, vUv + uStep * uOffsets[i]) * uWeights[i];
          c += texture2D(uSource, vUv - uStep * uOffsets[i]) * uWeights[i];
        }
        gl_FragColor = c;
      }`,
    depthTest: false,
    depthWrite: false,
  });
  const quad = new Mesh(new PlaneGeometry(2, 2), material);
  const scene = new Scene();
  scene.add(quad);
  const camera = new OrthographicCamera(-1, 1, 1, -1, 0, 1);
  const original = reflector.onBeforeRender;
  reflector.onBeforeRender = function (...args: Parameters<typeof original>) {
    original.apply(this, args);
    const current = renderer.getRenderTarget();
    const autoClear = renderer.autoClear;
    renderer.autoClear = false;
    material.uniforms.uSource.value = target.texture;
    material.uniforms.uStep.value.set(1 / target.width, 0);
    renderer.setRenderTarget(temp);
    renderer.render(scene, camera);
    material.uniforms.uSource.value = temp.texture;
    material.uniforms.uStep.value.set(0, 1 / target.height);
    renderer.setRenderTarget(target);
    renderer.render(scene, camera);
    renderer.setRenderTarget(current);
    renderer.autoClear = autoClear;
  };
}
