import { execFileSync } from 'node:child_process';
import { rmSync } from 'node:fs';
import { describe, expect, it } from 'vitest';

// The framework types generated from custom-elements.json (scripts/framework-types.mjs)
// against the fixtures of tests/types: correct usage compiles, and each misuse marked
// `@ts-expect-error` (a misspelt attribute, a wrong event detail) must fail, or tsc reports
// the unused directive.

describe('framework types', () => {
  it('type-check the fixtures: right usage compiles, a misspelt attribute or a wrong event detail does not', () => {
    rmSync('tests/types/generated', { recursive: true, force: true });
    execFileSync('node', ['scripts/framework-types.mjs', '--outdir', 'tests/types/generated'], { stdio: 'pipe' });
    let output = '';
    try {
      execFileSync('node_modules/.bin/tsc', ['-p', 'tests/types/tsconfig.json'], { encoding: 'utf8', stdio: 'pipe' });
    } catch (error) {
      output = String((error as { stdout?: string }).stdout ?? error);
    } finally {
      rmSync('tests/types/generated', { recursive: true, force: true });
    }
    expect(output).toBe('');
  }, 120_000);
});
