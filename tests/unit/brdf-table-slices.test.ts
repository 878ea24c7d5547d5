import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { BRDFTableSlices } from '../../src/gl/brdf-table-slices.js';
import { environmentBRDFTable } from '../../src/math/brdf.js';

describe('BRDFTableSlices', () => {
  beforeEach(() => vi.useFakeTimers());
  afterEach(() => vi.useRealTimers());

  it('makes the table a few rows a task, the same table as at once, and says so once', () => {
    const done = vi.fn();
    const slices = new BRDFTableSlices(16, 32, done);
    // Nothing in the task that asked for it.
    expect(slices.finished).toBe(false);
    expect(slices.table.every((value) => value === 0)).toBe(true);
    vi.advanceTimersToNextTimer();
    expect(slices.finished).toBe(false);
    // Four rows of 16 x 2 values are made, the rest not yet.
    expect(slices.table.subarray(0, 4 * 16 * 2).some((value) => value !== 0)).toBe(true);
    expect(slices.table.subarray(4 * 16 * 2).every((value) => value === 0)).toBe(true);
    vi.runAllTimers();
    expect(slices.finished).toBe(true);
    expect(done).toHaveBeenCalledTimes(1);
    expect(Array.from(slices.table)).toEqual(Array.from(environmentBRDFTable(16, 32)));
  });

  it('finish() makes the missing rows at once; no task runs after it', () => {
    const done = vi.fn();
    const slices = new BRDFTableSlices(8, 16, done);
    vi.advanceTimersToNextTimer();
    slices.finish();
    expect(done).toHaveBeenCalledTimes(1);
    expect(done.mock.calls[0][0]).toBe(slices.table);
    expect(Array.from(slices.table)).toEqual(Array.from(environmentBRDFTable(8, 16)));
    expect(vi.getTimerCount()).toBe(0);
    slices.finish();
    expect(done).toHaveBeenCalledTimes(1);
  });

  it('cancel() stops it: no rows are made after', () => {
    const done = vi.fn();
    const slices = new BRDFTableSlices(8, 16, done);
    slices.cancel();
    vi.runAllTimers();
    expect(slices.finished).toBe(false);
    expect(done).not.toHaveBeenCalled();
  });
});
