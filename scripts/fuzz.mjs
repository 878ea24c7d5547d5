// npm run fuzz [-- rounds]: runs the unit suite's property tests again and again, each round
// with a fresh random fast-check seed (npm test always uses one fixed seed). Stops at the first
// failing round and prints the command that reproduces it.
import { spawnSync } from 'node:child_process';
import { randomInt } from 'node:crypto';

const rounds = Number(process.argv[2] ?? 20);
if (!Number.isSafeInteger(rounds) || rounds < 1) {
  console.error(`rounds must be a positive integer, got ${JSON.stringify(process.argv[2])}`);
  process.exit(2);
}

for (let round = 1; round <= rounds; round++) {
  const seed = randomInt(-(2 ** 31), 2 ** 31);
  const result = spawnSync('npx', ['vitest', 'run', '--reporter=dot'], {
    env: { ...process.env, FAST_CHECK_SEED: String(seed) },
    stdio: ['ignore', 'pipe', 'pipe'],
    encoding: 'utf8',
  });
  if (result.status !== 0) {
    // The tail, with fast-check's long replay paths cut: the seed below is what reproduces it.
    const lines = (result.stdout + result.stderr).split('\n').map((line) => (line.length > 400 ? `${line.slice(0, 400)}…` : line));
    console.log(lines.slice(-60).join('\n'));
    console.error(`\nround ${round}/${rounds} failed with seed ${seed}; reproduce with:`);
    console.error(`  FAST_CHECK_SEED=${seed} npx vitest run`);
    process.exit(1);
  }
  console.log(`round ${round}/${rounds}: seed ${seed} passed`);
}
console.log(`all ${rounds} rounds passed`);
