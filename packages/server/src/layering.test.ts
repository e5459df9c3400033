import { readdirSync, readFileSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';

/**
 * The server's layers, read from its imports (type-only ones too): route →
 * handler → service → repository, never upwards, and no import cycle
 * anywhere under src/ (tests and test support included).
 */
const SRC = dirname(fileURLToPath(import.meta.url));

function sourceFiles(dir: string): string[] {
  return readdirSync(dir, { withFileTypes: true }).flatMap((entry) => {
    const path = join(dir, entry.name);
    if (entry.isDirectory()) return sourceFiles(path);
    return /\.tsx?$/.test(entry.name) ? [path] : [];
  });
}

/** Every file's relative imports (`from './x.js'`, `import('./x.js')`), as files under src/. */
function importGraph(files: readonly string[]): Map<string, string[]> {
  const known = new Set(files);
  const graph = new Map<string, string[]>();
  for (const file of files) {
    const text = readFileSync(file, 'utf8');
    const targets = [...text.matchAll(/(?:^|\s)(?:import|export)\s[^'";]*?from\s+['"](\.[^'"]+)['"]|import\(\s*['"](\.[^'"]+)['"]\s*\)/g)].map((m) =>
      resolve(dirname(file), (m[1] ?? m[2]!).replace(/\.js$/, '.ts')),
    );
    graph.set(file, [...new Set(targets.filter((target) => known.has(target)))]);
  }
  return graph;
}

/** The strongly connected components with more than one file, or a file importing itself (Tarjan's algorithm). */
function importCycles(graph: Map<string, string[]>): string[][] {
  let counter = 0;
  const index = new Map<string, number>();
  const low = new Map<string, number>();
  const stack: string[] = [];
  const onStack = new Set<string>();
  const cycles: string[][] = [];
  const visit = (file: string) => {
    index.set(file, counter);
    low.set(file, counter++);
    stack.push(file);
    onStack.add(file);
    for (const next of graph.get(file) ?? []) {
      if (!index.has(next)) {
        visit(next);
        low.set(file, Math.min(low.get(file)!, low.get(next)!));
      } else if (onStack.has(next)) low.set(file, Math.min(low.get(file)!, index.get(next)!));
    }
    if (low.get(file) !== index.get(file)) return;
    const component: string[] = [];
    let member: string;
    do {
      member = stack.pop()!;
      onStack.delete(member);
      component.push(member);
    } while (member !== file);
    if (component.length > 1 || graph.get(file)!.includes(file)) cycles.push(component.sort());
  };
  for (const file of graph.keys()) if (!index.has(file)) visit(file);
  return cycles;
}

const files = sourceFiles(SRC);
const graph = importGraph(files);
const name = (file: string) => relative(SRC, file);

describe('the server’s import structure', () => {
  it('reads the imports it checks', () => {
    const services = graph.get(join(SRC, 'services/index.ts'));
    expect(services?.map(name)).toContain('services/rating-loop/index.ts');
    expect(graph.get(join(SRC, 'services/rating-loop/sqlite.ts'))?.map(name)).toContain('services/rating-loop/rules.ts');
  });

  it('has no import from repositories/ or db/ into services/, handlers/, routes/ or http/', () => {
    const upward = [...graph].flatMap(([file, targets]) =>
      /^(repositories|db)\//.test(name(file)) ? targets.filter((target) => /^(services|handlers|routes|http)\//.test(name(target))).map((target) => `${name(file)} → ${name(target)}`) : [],
    );
    expect(upward).toEqual([]);
  });

  it('has no import cycle', () => {
    expect(importCycles(graph).map((cycle) => cycle.map(name).join(' ⇄ '))).toEqual([]);
  });

  it('finds a cycle and a self-import when there is one', () => {
    const fake = new Map([
      ['a', ['b']],
      ['b', ['c']],
      ['c', ['a']],
      ['d', ['d']],
      ['e', ['a']],
    ]);
    expect(importCycles(fake)).toEqual([['a', 'b', 'c'], ['d']]);
  });
});
