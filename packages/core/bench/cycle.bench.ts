/**
 * The gait's cycle (gait/cycle.ts) on the demo set's walkers, hoppers and
 * dinosaurs (packages/server/demo/solutions.json, re-simulated here: the
 * clips are deterministic, so these figures do not depend on the machine):
 *
 *   cycles_found                 of those that move without falling (the set's claim: no fall, ≥ 5 m), how many get a cycle
 *   cycles_moving                how many those are
 *   no_cycle_right               of the others (falls, stands, jumps, flailing), how many get "no cycle"
 *   no_cycle_of                  how many those are
 *   cycle_seam_error_rad_median  median over the found cycles of the unblended seam error (rad; goal ≤ 0.05)
 *   cycle_period_s_<name>        the period of each found cycle (s), the solution's name in lower case with _ for the rest
 *
 * Prints a table, then the keys as `key: value` lines.
 */
import { readFileSync } from 'node:fs';
import { z } from 'zod';
import { decodeClip } from '../src/clip/codec.js';
import { parseExperimentConfig, resolveExperiment } from '../src/config/experiment.js';
import { base64ToBytes, bytesToGenome } from '../src/controller/genome.js';
import { runEpisode } from '../src/episode/episode.js';
import { findCycle } from '../src/gait/cycle.js';

const SKELETONS = new Set(['walker-v1', 'hopper-v1', 'dinosaur-v1']);
const demoSet = z.object({
  solutions: z.array(
    z.looseObject({
      name: z.string(),
      skeleton: z.string(),
      config: z.record(z.string(), z.unknown()),
      genome: z.string(),
      claim: z.looseObject({ minDistance: z.number(), noFall: z.boolean() }).optional(),
    }),
  ),
});
const set = demoSet.parse(JSON.parse(readFileSync(new URL('../../server/demo/solutions.json', import.meta.url), 'utf8')));

const slug = (name: string) => name.toLowerCase().replace(/[^a-z0-9]+/g, '_').replace(/^_|_$/g, '');
const rows: { name: string; moves: boolean; text: string; period?: number; seam?: number }[] = [];
for (const demo of set.solutions.filter((s) => SKELETONS.has(s.skeleton))) {
  const config = parseExperimentConfig(demo.config);
  const episode = runEpisode(config, bytesToGenome(base64ToBytes(demo.genome)));
  const cycle = findCycle(decodeClip(episode.clip), resolveExperiment(config).skeleton, { fell: episode.terminated });
  const moves = demo.claim !== undefined && demo.claim.noFall && demo.claim.minDistance >= 5;
  if (cycle.found) {
    rows.push({
      name: demo.name,
      moves,
      period: cycle.periodS,
      seam: cycle.seamErrorRad,
      text: `${cycle.periodS.toFixed(3)} | ${cycle.periods} | ${cycle.strideM.toFixed(2)} | ${cycle.startFrame}..${cycle.endFrame} | ${cycle.seamErrorRad.toFixed(4)} | ${cycle.seamSpeedErrorRadS.toFixed(3)} | ${cycle.seamHeightErrorM.toFixed(4)} |`,
    });
  } else rows.push({ name: demo.name, moves, text: `no cycle (${cycle.reason}) | | | | | | |` });
}

const median = (values: number[]) => {
  const sorted = [...values].sort((a, b) => a - b);
  const mid = Math.floor(sorted.length / 2);
  return sorted.length === 0 ? NaN : sorted.length % 2 === 1 ? sorted[mid]! : (sorted[mid - 1]! + sorted[mid]!) / 2;
};
console.log('| solution | moves | period (s) | periods | stride (m) | frames | seam (rad) | seam speed (rad/s) | seam height (m) |');
console.log('| --- | --- | ---: | ---: | ---: | --- | ---: | ---: | ---: |');
for (const row of rows) console.log(`| ${row.name} | ${row.moves ? 'yes' : 'no'} | ${row.text}`);
const moving = rows.filter((r) => r.moves);
const others = rows.filter((r) => !r.moves);
console.log(`cycles_found: ${moving.filter((r) => r.period !== undefined).length}`);
console.log(`cycles_moving: ${moving.length}`);
console.log(`no_cycle_right: ${others.filter((r) => r.period === undefined).length}`);
console.log(`no_cycle_of: ${others.length}`);
console.log(`cycle_seam_error_rad_median: ${median(moving.flatMap((r) => (r.seam === undefined ? [] : [r.seam]))).toFixed(4)}`);
for (const row of rows) if (row.period !== undefined) console.log(`cycle_period_s_${slug(row.name)}: ${row.period.toFixed(3)}`);
