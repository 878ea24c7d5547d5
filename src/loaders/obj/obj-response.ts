import type { MeshData } from '../../geometry/mesh-data.js';
import type { OBJLimitsAndBytes } from './obj.js';
import { OBJParser } from './obj-parser.js';
import { readWithLimit } from '../read-with-limit.js';
import { TaskSlicer } from '../task-slicer.js';

// loadOBJ's parsing half, imported on its first use (load-obj.ts): the OBJ parser and the
// streaming reader stay out of what every page loads.

export { resolveOBJLimits } from './obj.js';

/**
 * Bytes decoded and parsed between looks at the clock (a millisecond or two of work): a body may
 * come in one 20 MB chunk (a Blob, a cache), and decoding that alone would be a long task.
 */
const PIECE = 1 << 16;

/** Reads and parses the body as it arrives, yielding to the page between slices. */
export async function parseOBJResponse(
  response: Response,
  limits: OBJLimitsAndBytes,
  signal: AbortSignal | undefined,
): Promise<MeshData> {
  const parser = new OBJParser(limits);
  const slicer = new TaskSlicer(signal);
  const decoder = new TextDecoder();
  if (response.body !== null) {
    for await (const bytes of readWithLimit(response.body, { maxBytes: limits.maxBytes, signal })) {
      for (let start = 0; start < bytes.byteLength; start += PIECE) {
        // A UTF-8 sequence cut between two pieces waits in the decoder for the rest.
        parser.push(decoder.decode(bytes.subarray(start, start + PIECE), { stream: true }));
        if (slicer.due) await slicer.yield();
      }
    }
  }
  parser.push(decoder.decode());
  const steps = parser.finishInSteps();
  for (;;) {
    const step = steps.next();
    if (step.done === true) return step.value;
    if (slicer.due) await slicer.yield();
  }
}
