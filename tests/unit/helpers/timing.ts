/**
 * CPU time of one `run()`, in milliseconds: the process's user + system time, so that waiting
 * for a core on a busy machine does not count (wall-clock time here varies 3x between runs).
 */
export function cpuMs(run: () => void): number {
  const start = process.cpuUsage();
  run();
  const used = process.cpuUsage(start);
  return (used.user + used.system) / 1000;
}

function median(values: number[]): number {
  const sorted = [...values].sort((a, b) => a - b);
  return sorted[Math.floor(sorted.length / 2)];
}

/** The median CPU time of `runs` calls of `run()` (after one untimed warm-up call). */
export function medianMs(run: () => void, runs = 5): number {
  run();
  const times: number[] = [];
  for (let r = 0; r < runs; r++) times.push(cpuMs(run));
  return median(times);
}

/**
 * How much longer `process(make(2 * size))` takes than `process(make(size))`: 2 for linear
 * time, 4 for quadratic. Medians of `runs` CPU timings each, the two sizes taken in turn so that
 * a slow spell (a GC, a busy neighbour) falls on both.
 */
export function doublingRatio<T>(make: (size: number) => T, process: (input: T) => void, size: number, runs = 5): number {
  const small = make(size);
  const large = make(2 * size);
  process(small);
  process(large);
  const smallTimes: number[] = [];
  const largeTimes: number[] = [];
  for (let r = 0; r < runs; r++) {
    smallTimes.push(cpuMs(() => process(small)));
    largeTimes.push(cpuMs(() => process(large)));
  }
  return median(largeTimes) / median(smallTimes);
}
