import { readFileSync } from 'node:fs';
import type { Logger } from 'pino';
import { DEMO_SET_FILE } from '../config/paths.js';
import type { Store } from '../repositories/store.js';
import type { SolutionService, VerifiedSolution } from '../services/solutions.js';
import { demoSetSchema, type DemoSet } from './schema.js';

export const DEMO_META_KEY = 'demo_set';

export function readDemoSet(file: string = DEMO_SET_FILE): DemoSet {
  return demoSetSchema.parse(JSON.parse(readFileSync(file, 'utf8')));
}

export interface DemoLoadResult {
  /** False when this database had the demo set already. */
  ran: boolean;
  loaded: number;
  skipped: { name: string; reason: string }[];
}

/**
 * Puts the demo set into a database that never had it: each solution goes
 * through the same checks and re-simulation as an upload, one that does not
 * re-simulate to its stored fitness is skipped (and logged), and the rest
 * are stored together with the marker in one transaction (gold checks
 * marked with their known class), so a crash
 * half-way leaves nothing to duplicate on the next start.
 */
export async function loadDemoSet(
  repos: Store,
  solutions: SolutionService,
  logger: Logger,
  set: DemoSet = readDemoSet(),
  now: () => number = Date.now,
): Promise<DemoLoadResult> {
  if ((await repos.meta.get(DEMO_META_KEY)) !== undefined) return { ran: false, loaded: 0, skipped: [] };
  const skipped: DemoLoadResult['skipped'] = [];
  const verified: { solution: VerifiedSolution; gold: 'good' | 'poor' | undefined }[] = [];
  const results = await Promise.allSettled(
    set.solutions.map((demo) =>
      solutions.verify({ config: demo.config, genome: demo.genome, fitness: demo.fitness, generation: demo.generation, source: 'demo' }),
    ),
  );
  results.forEach((result, i) => {
    const demo = set.solutions[i]!;
    if (result.status === 'fulfilled') verified.push({ solution: result.value, gold: demo.gold });
    else {
      const reason = result.reason instanceof Error ? result.reason.message : String(result.reason);
      skipped.push({ name: demo.name, reason });
      logger.warn({ demo: demo.name, reason }, 'demo solution skipped: it does not re-simulate to its stored fitness or is invalid');
    }
  });
  const rows = await Promise.all(
    verified.map(async ({ solution, gold }) => ({ row: await solutions.row(null, solution), gold: gold === undefined ? undefined : gold === 'good' ? (1 as const) : (0 as const) })),
  );
  // Another instance starting on the same database may have stored it meanwhile: the marker is checked again in the transaction.
  const stored = await repos.storeDemo(rows, {
    key: DEMO_META_KEY,
    value: JSON.stringify({ loadedAt: new Date(now()).toISOString(), loaded: verified.length, skipped: skipped.length }),
  });
  logger.info({ loaded: stored, skipped: skipped.length }, 'demo set loaded');
  return { ran: true, loaded: stored, skipped };
}
