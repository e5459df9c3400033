/**
 * The main job until the crowd server exists: a short headless optimisation
 * of the paper's walker (DE, walk preset), one line per generation, the
 * result written to runs/demo-walker.json at the repository root.
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import { runExperiment } from '../src/run/local.js';

const generations = Number(process.env.DEMO_GENERATIONS ?? 20);
const config = { skeleton: 'walker', optimizer: { id: 'de' }, population: 32, generations, episodeSeconds: 10, seed: 1 };
const start = performance.now();
console.log(`crowdanim demo: walker, DE, population ${config.population}, ${generations} generations (set DEMO_GENERATIONS to change)`);
const run = runExperiment(config, (s) => {
  const seconds = (performance.now() - start) / 1000;
  console.log(
    `generation ${String(s.generation).padStart(3)}  best ${s.best.toFixed(3)} m  mean ${s.mean.toFixed(3)} m  ${(s.evaluations / seconds).toFixed(1)} evaluations/s`,
  );
});
const out = new URL('../../../runs/demo-walker.json', import.meta.url);
mkdirSync(new URL('.', out), { recursive: true });
writeFileSync(out, `${JSON.stringify({ config: run.config, history: run.history, best: run.best }, null, 2)}\n`);
console.log(`best distance ${run.best?.fitness.toFixed(3)} m; result written to runs/demo-walker.json`);
