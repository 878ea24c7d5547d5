// BENCH-SCENE's set-up as `<planar-mirror>` markup (BENCH-SCENE.md, "What users run: the
// element"): the element's own mirror is the floor mirror (plane="none" without one: the teapot
// preset's opaque floor), the walls are `<mirror-surface>` children. The teapot is the element's
// preset (src/scene/teapot-preset.ts: BENCH-SCENE's bobbing, turning teapot on the element's
// clock), or the glTF model with `src`.
import { benchLook, type ElementMarkup } from './element-mount.js';
import { MODEL_URL, WALKER_URL, type Variant } from './scene.js';

/** An 8 x 4 wall mirror standing on the floor, its centre 2 up (as bench/pm.ts's walls). */
function wall(plane: string, center: string): Record<string, string> {
  return { plane, size: '8 4', center, up: '0 1 0' };
}

const WALLS: Readonly<Record<string, Record<string, string>>> = {
  wallX: wall('1 0 0 4', '-4 2 0'),
  wallZ: wall('0 0 1 4', '0 2 -4'),
  wallFar: wall('-1 0 0 7', '7 2 0'),
};

/**
 * The element's attributes and children for `variant`, the camera at `orbit`. `antialias` is
 * always written (the variant's `elementAntialias`, else "4"), so that a row says what it
 * measured whatever the element's default is on this machine.
 */
export function elementScene(variant: Variant, orbit: readonly number[]): ElementMarkup {
  const floor = variant.mirrors.includes('floor');
  const attributes: Record<string, string> = {
    // The clock stands still: each frame sets `time` (the preset's teapot follows it).
    paused: '',
    time: '0',
    antialias: variant.elementAntialias ?? '4',
    recursion: String(variant.recursion),
    ...(floor ? { plane: '0 1 0 0', size: '8 8', alpha: '0.4' } : { plane: 'none' }),
    ...(variant.roughness !== undefined ? { roughness: String(variant.roughness) } : {}),
    ...(variant.model ? { src: MODEL_URL } : {}),
    // The walker plays on the element's clock: each frame's `time` poses it.
    ...(variant.walker ? { src: WALKER_URL, autoplay: '' } : {}),
    ...benchLook(orbit),
  };
  const surfaces = variant.mirrors.filter((id) => id !== 'floor').map((id) => WALLS[id]);
  return { attributes, surfaces };
}
