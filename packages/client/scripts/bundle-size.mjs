#!/usr/bin/env node
// Prints the JavaScript each route loads, gzipped, from the build in dist/
// (run `vite build` first; `pnpm bench` does both). The figures follow the
// manifest Vite writes (dist/.vite/manifest.json):
//   rater  = the entry chunks index.html loads (the main one, with the /rate route, and the early one that
//            asks for the first task: src/boot/early.ts) and their static imports
//   studio = that, plus the lazy studio chunk with its static and dynamic
//            imports, plus the Web Worker chunks it starts
//            (but what loads only on a person's request: the skeleton editor's lazy chunk, and the
//            animation encoders core/src/export.ts behind the best's file downloads, and the replay
//            worker that starts when a run result is opened)
//   editor = what opening the skeleton editor adds to the studio (its lazy chunk and the drop-test worker)
//   embed  = the entry and the lazy embedded player's chunk (/embed/:id in an iframe)
// Ends with the benchmark keys (docs/benchmarks.md): rater_js_gzip_kb, studio_js_gzip_kb, editor_js_gzip_kb, embed_js_gzip_kb.
import { existsSync, readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { gzipSync } from 'node:zlib';

const dist = join(dirname(fileURLToPath(import.meta.url)), '..', 'dist');
const manifestFile = join(dist, '.vite', 'manifest.json');
if (!existsSync(manifestFile)) {
  console.error(`no ${manifestFile}: run vite build first`);
  process.exit(1);
}
const manifest = JSON.parse(readFileSync(manifestFile, 'utf8'));
const byFile = new Map(Object.values(manifest).map((chunk) => [chunk.file, chunk]));

// index.html's own entry, and the early entry it loads beside it.
const entryKey = Object.keys(manifest).find((k) => manifest[k].isEntry && /index\.html$/.test(k));
const earlyKey = Object.keys(manifest).find((k) => manifest[k].isEntry && /boot\/early\.ts$/.test(k));
const studioKey = Object.keys(manifest).find((k) => /studio\/StudioPage\.tsx$/.test(k));
const embedKey = Object.keys(manifest).find((k) => /embed\/EmbedPage\.tsx$/.test(k));
const editorKey = Object.keys(manifest).find((k) => /editor\/SkeletonEditor\.tsx$/.test(k));
const encodersKey = Object.keys(manifest).find((k) => /core\/src\/export\.ts$/.test(k));
if (!entryKey || !earlyKey || !studioKey || !embedKey || !editorKey) {
  console.error('the manifest has no entry, no early entry, no studio chunk, no embed chunk or no skeleton editor chunk');
  process.exit(1);
}

/** Files of a chunk and of its static imports (and, with `dynamic`, its dynamic imports and the worker chunks it references). */
function closure(keys, { dynamic = false, skip = new Set(), skipWorkers = null } = {}, seen = new Set()) {
  for (const key of keys) {
    const chunk = manifest[key];
    if (!chunk || seen.has(chunk.file) || skip.has(key)) continue;
    seen.add(chunk.file);
    closure(chunk.imports ?? [], { dynamic, skip, skipWorkers }, seen);
    if (dynamic) {
      closure(chunk.dynamicImports ?? [], { dynamic, skip, skipWorkers }, seen);
      // Worker chunks appear as the chunk's assets; follow them (and anything they import).
      for (const asset of chunk.assets ?? []) {
        if (!asset.endsWith('.js') || skipWorkers?.test(asset)) continue;
        const worker = byFile.get(asset);
        const workerKey = worker ? Object.keys(manifest).find((k) => manifest[k] === worker) : undefined;
        if (workerKey) closure([workerKey], { dynamic, skip, skipWorkers }, seen);
        else seen.add(asset);
      }
    }
  }
  return seen;
}

const cache = new Map();
function sizes(file) {
  if (!cache.has(file)) {
    const bytes = readFileSync(join(dist, file));
    cache.set(file, { raw: bytes.length, gzip: gzipSync(bytes, { level: 9 }).length, text: bytes.toString('utf8') });
  }
  return cache.get(file);
}

const rater = [...closure([earlyKey, entryKey])].filter((f) => f.endsWith('.js'));
// The entry is already loaded when the studio chunk arrives: its own dynamic imports (the on-click tfjs export) are not the studio's.
const onRequest = new Set([editorKey, ...(encodersKey ? [encodersKey] : [])]);
const onRequestWorkers = /replay-worker/;
const studio = [...closure([studioKey], { dynamic: true, skip: onRequest, skipWorkers: onRequestWorkers }, new Set(rater))].filter((f) => f.endsWith('.js'));
const editor = [...closure([editorKey], { dynamic: true }, new Set([...rater, ...studio]))].filter((f) => f.endsWith('.js') && !rater.includes(f) && !studio.includes(f));
const embed = [...closure([earlyKey, entryKey, embedKey])].filter((f) => f.endsWith('.js'));
const kb = (n) => (n / 1024).toFixed(1);
const total = (files) => files.reduce((n, f) => n + sizes(f).gzip, 0);

function table(title, files) {
  console.log(`${title}:`);
  for (const f of files) console.log(`  ${f.padEnd(48)} ${kb(sizes(f).raw).padStart(8)} kB  gzip ${kb(sizes(f).gzip).padStart(7)} kB`);
  console.log(`  ${'total'.padEnd(48)} ${kb(files.reduce((n, f) => n + sizes(f).raw, 0)).padStart(8)} kB  gzip ${kb(total(files)).padStart(7)} kB`);
}

table('/rate (and /, /solutions/:id)', rater);
table('/studio', studio);
table('/studio, the skeleton editor opened', editor);
const replayKeys = Object.keys(manifest).filter((k) => onRequestWorkers.test(manifest[k].file));
const replayFiles = Object.values(manifest).flatMap((c) => (c.assets ?? []).filter((a) => onRequestWorkers.test(a)));
const replay = [...closure(replayKeys, { dynamic: true }, new Set([...rater, ...studio])), ...replayFiles].filter((f, i, all) => f.endsWith('.js') && !rater.includes(f) && !studio.includes(f) && all.indexOf(f) === i);
table('/studio, a run result opened (the replay worker)', replay);
if (encodersKey) table('/studio, a glTF/BVH/DragonBones download (the encoders)', [...closure([encodersKey], { dynamic: true }, new Set([...rater, ...studio]))].filter((f) => f.endsWith('.js') && !rater.includes(f) && !studio.includes(f)));
table('/embed/:id', embed);

// The rating pages must not carry tfjs or planck: string literals of both survive minification.
const markers = { tfjs: 'tfjsflags', planck: 'deterministic trigonometry not installed' };
// Nor the export's encoders (gifenc's quantiser format names), which load with the solution page's Export section.
const embedMarkers = { ...markers, gifenc: 'rgba4444' };
const scan = (files, marks) => {
  let ok = true;
  for (const f of files) {
    for (const [name, marker] of Object.entries(marks)) {
      if (sizes(f).text.includes(marker)) {
        console.log(`  !! ${f} contains ${name} code`);
        ok = false;
      }
    }
  }
  return ok;
};
const raterClean = scan(rater, markers);
const embedClean = scan(embed, embedMarkers) && !embed.some((f) => /StudioPage|run-worker|evaluator-worker/.test(f));
const clean = raterClean && embedClean;
console.log(raterClean ? 'rater bundle: no tfjs, no planck' : 'rater bundle: CONTAINS tfjs or planck');
console.log(embedClean ? 'embed bundle: no studio, no tfjs, no planck, no encoders' : 'embed bundle: CONTAINS studio, tfjs, planck or encoder code');
const raterKb = total(rater) / 1024;
if (raterKb > 300) console.log(`rater bundle over budget: ${raterKb.toFixed(1)} kB > 300 kB`);

console.log(`rater_js_gzip_kb: ${raterKb.toFixed(1)}`);
console.log(`studio_js_gzip_kb: ${(total(studio) / 1024).toFixed(1)}`);
console.log(`editor_js_gzip_kb: ${(total(editor) / 1024).toFixed(1)}`);
console.log(`embed_js_gzip_kb: ${(total(embed) / 1024).toFixed(1)}`);
if (!clean) process.exit(1);
