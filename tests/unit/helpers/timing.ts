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
 * a slow spell (a GC, a busy neighbour) falls on both; the smallest of `attempts` such ratios,
 * since a spell can still fall on the large input's runs (2.67 for a linear parser, once, with
 * other test processes on both cores) but nothing makes a quadratic one run in linear time.
 */
export function doublingRatio<T>(make: (size: number) => T, process: (input: T) => void, size: number, runs = 5, attempts = 3): number {
  const small = make(size);
  const large = make(2 * size);
  process(small);
  process(large);
  let best = Infinity;
  for (let attempt = 0; attempt < attempts; attempt++) {
    const smallTimes: number[] = [];
    const largeTimes: number[] = [];
    for (let r = 0; r < runs; r++) {
      smallTimes.push(cpuMs(() => process(small)));
      largeTimes.push(cpuMs(() => process(large)));
    }
    best = Math.min(best, median(largeTimes) / median(smallTimes));
    // Linear already: more attempts would only cost time.
    if (best < 2.2) break;
  }
  return best;
}
