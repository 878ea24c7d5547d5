import { Teapot } from './shapes.js';

/**
 * The default scene's teapot (the benchmark scene's): bobs through the floor's height,
 * y = 1 + 0.5 sin t (its bottom dips 0.5 below the floor, exposing what clipping removes),
 * and turns 0.8 rad/s about +Y.
 */
export class BobbingTeapot extends Teapot {
  private time = Number.NaN;

  constructor() {
    super({ color: '#c8a060', specular: '#444444', shininess: 60 });
  }

  update(time: number): boolean {
    if (time === this.time) return false;
    this.time = time;
    this.position[1] = 1 + 0.5 * Math.sin(time);
    this.rotation[1] = 0.8 * time;
    return true;
  }
}
