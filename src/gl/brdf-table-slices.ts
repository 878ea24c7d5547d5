import { environmentBRDFRows } from '../math/brdf.js';

/** Rows of the table a task: 4 of 32 rows are 4-6 ms here, far under a long task's 50 ms. */
const ROWS_PER_TASK = 4;

/**
 * The split sum's BRDF table (math/brdf.ts), made a few rows a task after it is asked for,
 * rather than all at once in the task that makes the context: that task is the element's
 * upgrade, and the table's 35-45 ms were what kept it over 200 ms on this project's 2-core
 * machine (issue #30). Whoever draws first with it calls {@link finish}, which makes the rows
 * still missing at once, so a frame never reads a partial table: the image is the same, only
 * the task the work lands in changes. `done` hears of the finished table once.
 */
export class BRDFTableSlices {
  /** (a, b) per texel, `size` x `size`, row by row. */
  readonly table: Float32Array;
  private nextRow = 0;
  private timer: ReturnType<typeof setTimeout> | null = null;

  constructor(
    private readonly size: number,
    private readonly sampleCount: number,
    private readonly done: (table: Float32Array) => void,
  ) {
    this.table = new Float32Array(size * size * 2);
    this.timer = setTimeout(this.step, 0);
  }

  /** Whether every row is made (and `done` has been told). */
  get finished(): boolean {
    return this.nextRow >= this.size;
  }

  /** Makes the remaining rows now (a no-op once finished). */
  finish(): void {
    if (this.finished) return;
    this.rows(this.size);
  }

  /** Stops making rows (the context is going). */
  cancel(): void {
    if (this.timer !== null) clearTimeout(this.timer);
    this.timer = null;
  }

  private readonly step = (): void => {
    this.timer = null;
    this.rows(Math.min(this.size, this.nextRow + ROWS_PER_TASK));
    if (!this.finished) this.timer = setTimeout(this.step, 0);
  };

  private rows(to: number): void {
    environmentBRDFRows(this.table, this.size, this.sampleCount, this.nextRow, to);
    this.nextRow = to;
    if (this.finished) {
      this.cancel();
      this.done(this.table);
    }
  }
}
