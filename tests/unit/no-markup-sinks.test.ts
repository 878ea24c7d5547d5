import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join, relative } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';

// Attribute text must never become markup or code: the source uses none of the sinks that
// would parse it (and none that need 'unsafe-eval' under a Content-Security-Policy).

const SRC = fileURLToPath(new URL('../../src', import.meta.url));
const SINKS = /\b(innerHTML|outerHTML|insertAdjacentHTML|unsafeHTML|unsafeSVG|document\.write|srcdoc|createContextualFragment)\b|\bnew Function\s*\(|\beval\s*\(|setTimeout\s*\(\s*['"`]/;

function files(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    return statSync(path).isDirectory() ? files(path) : path.endsWith('.ts') ? [path] : [];
  });
}

describe('no markup or eval sinks in src/', () => {
  it('finds none', () => {
    const hits: string[] = [];
    for (const file of files(SRC)) {
      readFileSync(file, 'utf8').split('\n').forEach((line, i) => {
        if (SINKS.test(line)) hits.push(`${relative(SRC, file)}:${i + 1}: ${line.trim()}`);
      });
    }
    expect(hits).toEqual([]);
  });
});
