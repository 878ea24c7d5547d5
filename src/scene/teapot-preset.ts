import { Quad, Teapot } from './shapes.js';

/**
 * The default scene's teapot (the benchmark scene's): bobs through the floor's height,
 * y = 1 + 0.5 sin t (its bottom dips 0.5 below the floor, exposing what clipping removes),
 * and turns 0.8 rad/s about +Y.
 */
export class BobbingTeapot extends Teapot {
  private time = Number.NaN;

  constructor() {
    super({ color: '#c8a060' });
  }

  update(time: number): boolean {
    if (time === this.time) return false;
    this.time = time;
    this.position[1] = 1 + 0.5 * Math.sin(time);
    this.rotation[1] = 0.8 * time;
    return true;
  }
}

/**
 * The preset's opaque floor, for a stage without its own mirror (`plane="none"`): where the
 * default floor mirror would be (y = 0, 8 x 8), in the mirror's grey, lit and shadowed. It
 * casts no shadow (nothing is below it).
 */
export class PresetFloor extends Quad {
  constructor() {
    super({ width: 8, height: 8, color: '#9a9a9a', roughness: 0.8, castsShadow: false });
  }
}
