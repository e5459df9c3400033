import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { pino } from 'pino';
import { openDatabase } from '../src/db/open.js';
import { createApp } from '../src/http/app.js';
import { drawShuffle } from '../src/services/tasks.js';

const variant = process.argv[2] ?? 'base';
const db = openDatabase(join(mkdtempSync(join(tmpdir(), 'sqlb-')), 'x.db'));
const app = createApp({ db, logger: pino({ level: 'silent' }), clientDir: '/none', goldRate: 0 });
if (variant.includes('noactive')) db.exec('DROP INDEX solutions_active_queue');
if (variant.includes('nobysol')) db.exec('DROP INDEX ratings_by_solution');
const { repos, services } = app.locals;
db.transaction(() => {
  for (let i = 0; i < 4000; i++)
    repos.solutions.insert({ skeleton: 'walker-v1', network: '21:30:30:30:4', fitness: 1, source: 'api', parentId: null, generation: 0, contributorId: null, createdAt: 0, shuffle: drawShuffle(), terms: '{}', config: '{}', genome: new Uint8Array(4), clip: new Uint8Array(4) });
})();
const raters = Array.from({ length: 16 }, () => services.raters.create());
const N = 8000;
let done = 0;
const t0 = performance.now();
for (let i = 0; i < N; i++) {
  const r = raters[i % 16]!;
  const t = services.tasks.assign(r.raterId);
  if (!t) continue;
  services.ratings.vote(r.raterId, t.taskId, 1);
  done++;
}
const us = ((performance.now() - t0) * 1000) / done;
console.log(variant, us.toFixed(1), 'µs per rating');
