import type { AnimationClip } from '../../animation/animation-clip.js';
import type { NodeTree } from '../../animation/node-tree.js';
import type { Bounds } from '../../geometry/mesh-data.js';
import type { TaskSlicer } from '../task-slicer.js';
import { toBounds, type PoseBounds } from './pose-bounds.js';

/** Key times a clip is measured at, at most (evenly chosen among its keys past that). */
const MOST_KEY_SAMPLES = 240;
/** Evenly spaced times measured besides the keys: a spline may overshoot between its keys. */
const BETWEEN_SAMPLES = 32;
/**
 * How much the measured box grows, as a share of its diagonal on every side: a joint turning
 * between two samples sweeps an arc that bulges past the chord the samples see (a 15° step
 * bulges by 0.9% of the radius).
 */
const ARC_MARGIN = 0.02;

/**
 * The bounds, in the model's space, of the rest pose and of every clip over its duration:
 * measured at the clip's key times (where LINEAR and STEP reach their extremes), halfway between
 * them and at evenly spaced times (CUBICSPLINE's overshoot, slerp's arcs), each pose by
 * {@link PoseBounds} (conservative boxes), then grown by ARC_MARGIN for what turns between the
 * samples. A model without animations gets its rest bounds as they are. Computed once at load,
 * in slices of the main thread's time; leaves
 * `nodes` in the rest pose. Framing, the near and far planes and culling use it, so no limb is
 * cut off or culled in any pose.
 */
export async function motionBounds(poses: PoseBounds, nodes: NodeTree, clips: readonly AnimationClip[], slicer: TaskSlicer): Promise<Bounds> {
  const min = [Infinity, Infinity, Infinity];
  const max = [-Infinity, -Infinity, -Infinity];
  nodes.resetPose();
  nodes.updateWorlds();
  poses.add(min, max, nodes, null);
  for (const clip of clips) {
    for (const time of sampleTimes(clip)) {
      clip.pose(nodes, time);
      poses.add(min, max, nodes, null);
      if (slicer.due) await slicer.yield();
    }
  }
  nodes.resetPose();
  nodes.updateWorlds();
  if (clips.length > 0) {
    const margin = ARC_MARGIN * Math.hypot(max[0] - min[0], max[1] - min[1], max[2] - min[2]);
    for (let k = 0; k < 3; k++) {
      min[k] -= margin;
      max[k] += margin;
    }
  }
  return toBounds(min, max);
}

/** The times `clip` is measured at: its keys and the midpoints between them (thinned to MOST_KEY_SAMPLES), and BETWEEN_SAMPLES + 1 even ones. */
function sampleTimes(clip: AnimationClip): number[] {
  const keys = clip.keyTimes();
  const times: number[] = [];
  const step = Math.max(1, keys.length / MOST_KEY_SAMPLES);
  for (let i = 0; i < keys.length; i += step) {
    const k = Math.floor(i);
    times.push(keys[k]);
    if (k + 1 < keys.length) times.push((keys[k] + keys[k + 1]) / 2);
  }
  if (keys.length > 0) times.push(keys[keys.length - 1]);
  for (let i = 0; i <= BETWEEN_SAMPLES; i++) times.push((clip.duration * i) / BETWEEN_SAMPLES);
  return times;
}
