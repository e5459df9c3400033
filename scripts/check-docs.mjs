#!/usr/bin/env node
// The docs check of the test command: in every Markdown file git tracks,
// each relative link resolves (the file exists; a #fragment names a heading
// of that file, with GitHub's anchors), and each `pnpm <script>` or
// `pnpm --filter <package> <script>` the text names is a script of that
// package.json. Prints each problem as file:line and exits 1 when there is
// one. `node scripts/check-docs.mjs --self-test` checks the checker.
import { execFileSync } from 'node:child_process';
import { existsSync, readFileSync, statSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const ROOT = resolve(dirname(fileURLToPath(import.meta.url)), '..');

/** pnpm's own commands and flags: `pnpm <one of these>` names no script. */
const PNPM_BUILTINS = new Set(['install', 'i', 'add', 'remove', 'rm', 'update', 'up', 'exec', 'dlx', 'store', 'why', 'list', 'ls', 'outdated', 'audit', 'rebuild', 'prune', 'import', 'link', 'unlink', 'publish', 'pack', 'init', 'create', 'env', 'setup', 'config', 'root', 'bin', 'fetch', 'approve-builds', 'self-update']);

/** GitHub's heading anchor: lower case, punctuation dropped, spaces to hyphens; repeats get -1, -2. */
export function headingAnchors(markdown) {
  const anchors = new Set();
  const seen = new Map();
  let fenced = false;
  for (const line of markdown.split('\n')) {
    if (/^\s*(```|~~~)/.test(line)) fenced = !fenced;
    if (fenced) continue;
    const heading = /^#{1,6}\s+(.*?)\s*#*\s*$/.exec(line);
    if (!heading) continue;
    const text = heading[1].replace(/`/g, '').replace(/\[([^\]]*)\]\([^)]*\)/g, '$1');
    const base = text
      .toLowerCase()
      .replace(/[^\p{L}\p{N}\s_-]/gu, '')
      .replace(/\s/g, '-');
    const count = seen.get(base) ?? 0;
    seen.set(base, count + 1);
    anchors.add(count === 0 ? base : `${base}-${count}`);
  }
  return anchors;
}

/** Markdown links `[text](target)` outside code, with their line numbers. */
export function linksOf(markdown) {
  const links = [];
  let fenced = false;
  markdown.split('\n').forEach((line, index) => {
    if (/^\s*(```|~~~)/.test(line)) {
      fenced = !fenced;
      return;
    }
    if (fenced) return;
    const prose = line.replace(/`[^`]*`/g, '');
    for (const match of prose.matchAll(/\]\(\s*<?([^)\s>]+)>?(?:\s+"[^"]*")?\s*\)/g)) links.push({ target: match[1], line: index + 1 });
  });
  return links;
}

/** `pnpm …` commands the text names as code (code spans, and lines of code blocks up to a `#` comment), with their line numbers. */
export function pnpmCommandsOf(markdown) {
  const commands = [];
  let fenced = false;
  markdown.split('\n').forEach((line, index) => {
    if (/^\s*(```|~~~)/.test(line)) {
      fenced = !fenced;
      return;
    }
    const code = fenced ? [line.replace(/\s#.*$/, '')] : [...line.matchAll(/`([^`]+)`/g)].map((m) => m[1]);
    for (const text of code) {
      for (const match of text.matchAll(/(?:^|[\s(&|;])pnpm((?:\s+[^\s|;&)]+)+)/g)) commands.push({ words: match[1].trim().split(/\s+/), line: index + 1 });
    }
  });
  return commands;
}

/** What `pnpm <words>` runs: a script of a package, or nothing to check (a builtin, a placeholder). */
export function scriptOf(words) {
  let filter;
  let i = 0;
  while (i < words.length && words[i].startsWith('-')) {
    const flag = words[i];
    if (flag === '--filter' || flag === '-F') {
      filter = words[i + 1];
      i += 2;
    } else if (flag.startsWith('--filter=')) {
      filter = flag.slice('--filter='.length);
      i += 1;
    } else if (flag === '-r' || flag === '--recursive' || flag === '--silent' || flag === '-s' || flag === '--parallel' || flag === '--if-present') i += 1;
    else return undefined;
  }
  let name = words[i];
  if (name === 'run') name = words[i + 1];
  if (!name || PNPM_BUILTINS.has(name) || !/^[a-z][\w:.-]*$/.test(name)) return undefined;
  if (filter !== undefined && !filter.startsWith('@')) return undefined;
  return { filter, name };
}

function packageScripts() {
  const byName = new Map();
  const read = (path) => JSON.parse(readFileSync(path, 'utf8'));
  const root = read(join(ROOT, 'package.json'));
  for (const dir of ['packages/core', 'packages/client', 'packages/server', 'packages/worker', 'e2e']) {
    const file = join(ROOT, dir, 'package.json');
    if (existsSync(file)) {
      const pkg = read(file);
      byName.set(pkg.name, new Set(Object.keys(pkg.scripts ?? {})));
    }
  }
  return { root: new Set(Object.keys(root.scripts ?? {})), byName };
}

export function checkFile(path, text, scripts) {
  const problems = [];
  const where = (line) => `${relative(ROOT, path)}:${line}`;
  for (const { target, line } of linksOf(text)) {
    if (/^[a-z][a-z0-9+.-]*:/i.test(target)) continue;
    const [file, fragment] = target.split('#');
    const destination = file === '' ? path : resolve(dirname(path), decodeURIComponent(file));
    if (!existsSync(destination)) {
      problems.push(`${where(line)}: link to ${target}: no such file`);
      continue;
    }
    if (fragment && destination.endsWith('.md') && statSync(destination).isFile()) {
      const anchors = headingAnchors(destination === path ? text : readFileSync(destination, 'utf8'));
      if (!anchors.has(fragment.toLowerCase())) problems.push(`${where(line)}: link to ${target}: ${relative(ROOT, destination)} has no heading #${fragment}`);
    }
  }
  for (const { words, line } of pnpmCommandsOf(text)) {
    const script = scriptOf(words);
    if (!script) continue;
    if (script.filter === undefined) {
      if (!scripts.root.has(script.name)) problems.push(`${where(line)}: pnpm ${script.name}: no such script in package.json`);
    } else {
      const own = scripts.byName.get(script.filter);
      if (!own) problems.push(`${where(line)}: pnpm --filter ${script.filter}: no such package`);
      else if (!own.has(script.name)) problems.push(`${where(line)}: pnpm --filter ${script.filter} ${script.name}: no such script in its package.json`);
    }
  }
  return problems;
}

function selfTest() {
  const scripts = { root: new Set(['bench', 'seed:demo']), byName: new Map([['@crowdanim/worker', new Set(['bench'])]]) };
  const page = join(ROOT, 'README.md');
  const text = ['# A title', '## Tests and `bench`', 'See [here](#tests-and-bench), [there](#nowhere) and [a file](no-such-file.md).', 'Run `pnpm bench`, `pnpm seed:demo`, `pnpm missing`, `pnpm install`,', '`pnpm --filter @crowdanim/worker bench` and `pnpm --filter @crowdanim/worker nope`.', '```', '[in code](nothing.md)', '```'].join('\n');
  const found = checkFile(page, text, scripts);
  const expected = ['README.md:3: link to #nowhere: README.md has no heading #nowhere', 'README.md:3: link to no-such-file.md: no such file', 'README.md:4: pnpm missing: no such script in package.json', 'README.md:5: pnpm --filter @crowdanim/worker nope: no such script in its package.json'];
  if (JSON.stringify(found) !== JSON.stringify(expected)) {
    console.error(`docs check self-test failed:\n got      ${JSON.stringify(found, null, 1)}\n expected ${JSON.stringify(expected, null, 1)}`);
    process.exit(1);
  }
  console.log('docs check self-test: ok');
}

if (process.argv.includes('--self-test')) selfTest();
else {
  const files = execFileSync('git', ['ls-files', '*.md'], { cwd: ROOT, encoding: 'utf8' })
    .split('\n')
    .filter((file) => file && !file.includes('node_modules/'));
  const scripts = packageScripts();
  const problems = files.flatMap((file) => checkFile(join(ROOT, file), readFileSync(join(ROOT, file), 'utf8'), scripts));
  for (const problem of problems) console.error(problem);
  if (problems.length > 0) {
    console.error(`docs check: ${problems.length} problem(s) in ${files.length} Markdown files (fix the link or the command, or add the script)`);
    process.exit(1);
  }
  console.log(`docs check: ${files.length} Markdown files, every relative link and pnpm script resolves`);
}
