import { readdirSync, readFileSync, statSync } from 'node:fs';
import { dirname, join, normalize, relative } from 'node:path';
import { describe, expect, it } from 'vitest';

// docs/ARCHITECTURE.md's import rules, checked: each folder of src/ imports at run time only
// from the folders its row allows, no module imports itself back through others, and no file is
// over 300 lines but the two the page names. Type-only imports are free (they leave no code).

const SRC = 'src';

/** What each folder may import at run time (src/ itself: errors.ts and limits.ts). */
const ALLOWED: Record<string, readonly string[]> = {
  math: ['.'],
  text: ['.', 'math'],
  geometry: ['.', 'math'],
  animation: ['.', 'math'],
  scene: ['.', 'math', 'text', 'geometry'],
  shaders: ['.'],
  gl: ['.', 'math', 'geometry', 'shaders'],
  programs: ['.', 'math', 'text', 'geometry', 'scene', 'shaders', 'gl'],
  loaders: ['.', 'math', 'text', 'geometry', 'scene', 'animation', 'loaders'],
  render: ['.', 'math', 'text', 'geometry', 'scene', 'shaders', 'gl', 'programs'],
};
const LONG_FILES = new Set(['src/loaders/obj/obj-parser.ts', 'src/geometry/teapot-patches.ts']);

function sources(folder: string): string[] {
  return readdirSync(folder).flatMap((name) => {
    const path = join(folder, name);
    return statSync(path).isDirectory() ? sources(path) : path.endsWith('.ts') ? [path] : [];
  });
}

/** The folder a module belongs to: its first folder under src/ ('.' for src/ itself). */
const layerOf = (path: string): string => relative(SRC, dirname(path)).split('/')[0] || '.';

/** The modules `path` imports at run time (relative imports, `import type` left out). */
function runtimeImports(path: string): string[] {
  const text = readFileSync(path, 'utf8');
  const out: string[] = [];
  const pattern = /^(import|export)\s+(type\s+)?[^'"]*?from\s+['"](\.[^'"]+)['"]|import\(\s*['"](\.[^'"]+)['"]\s*\)/gm;
  for (const match of text.matchAll(pattern)) {
    if (match[2]) continue;
    const spec = (match[3] ?? match[4]).replace(/\?.*$/, '');
    if (!spec.endsWith('.js')) continue;
    out.push(normalize(join(dirname(path), spec.replace(/\.js$/, '.ts'))));
  }
  return out;
}

const files = sources(SRC);
const graph = new Map(files.map((file) => [file, runtimeImports(file).filter((target) => files.includes(target))]));

describe('architecture (docs/ARCHITECTURE.md)', () => {
  it('each folder imports only from the folders below it', () => {
    const breaches: string[] = [];
    for (const [file, targets] of graph) {
      const allowed = ALLOWED[layerOf(file)];
      if (!allowed) continue;
      for (const target of targets) {
        const layer = layerOf(target);
        if (layer !== layerOf(file) && !allowed.includes(layer)) breaches.push(`${file} -> ${target}`);
      }
    }
    expect(breaches).toEqual([]);
  });

  it('has no import cycle', () => {
    const state = new Map<string, 'open' | 'done'>();
    const cycles: string[] = [];
    const visit = (file: string, path: string[]): void => {
      state.set(file, 'open');
      for (const target of graph.get(file) ?? []) {
        if (state.get(target) === 'open') cycles.push([...path.slice(path.indexOf(target)), target].join(' -> '));
        else if (!state.has(target)) visit(target, [...path, target]);
      }
      state.set(file, 'done');
    };
    for (const file of files) if (!state.has(file)) visit(file, [file]);
    expect(cycles).toEqual([]);
  });

  it('keeps files under 300 lines, but the OBJ parser and the teapot data', () => {
    const long = files.filter((file) => !LONG_FILES.has(file) && readFileSync(file, 'utf8').split('\n').length > 301);
    expect(long).toEqual([]);
    expect(readFileSync('src/element/planar-mirror-element.ts', 'utf8').split('\n').length).toBeLessThanOrEqual(201);
  });
});
