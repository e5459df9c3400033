import { genomeToBytes, parseExperimentConfig, resolveExperiment, runEpisode } from '@crowdanim/core/sim';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { uploadFixture } from '../test-support/upload-fixture.js';
import { ResimBusyError, ResimRejectedError, ResimTimeoutError } from './errors.js';
import { ResimPool } from './pool.js';

/** An honest but expensive job: the largest network for a minute of simulated time (seconds of work). */
function expensiveJob() {
  const config = parseExperimentConfig({ skeleton: 'walker', episodeSeconds: 60, network: { hidden: [256, 256, 256, 256, 256, 256] }, fitness: { terminate: false } });
  return { config, genome: genomeToBytes(new Float32Array(resolveExperiment(config).layout.genomeLength)) };
}

describe('ResimPool', () => {
  // A short time limit for the test of time limits; the others get the default, so a loaded machine cannot fail them.
  let pool: ResimPool;
  let relaxed: ResimPool;
  beforeAll(async () => {
    pool = new ResimPool({ size: 1, timeoutMs: 400, maxQueue: 2 });
    relaxed = new ResimPool({ size: 1 });
    await Promise.all([pool.ready(), relaxed.ready()]);
  });
  afterAll(() => Promise.all([pool.close(), relaxed.close()]));

  it('re-simulates off the main thread exactly as core does in this thread', async () => {
    const fixture = uploadFixture(3);
    const result = await relaxed.run({ config: fixture.config, genome: genomeToBytes(fixture.genomeValues) });
    const local = runEpisode(fixture.config, fixture.genomeValues);
    expect(result.fitness).toBe(local.fitness);
    expect(result.terms).toEqual({ ...local.terms });
    expect(Buffer.from(result.clip).equals(Buffer.from(local.clip))).toBe(true);
    expect(result.steps).toBe(local.steps);
  });

  it('reports what core refused', async () => {
    const fixture = uploadFixture(3);
    await expect(relaxed.run({ config: { ...fixture.config, episodeSeconds: 99 }, genome: genomeToBytes(fixture.genomeValues) })).rejects.toBeInstanceOf(
      ResimRejectedError,
    );
    await expect(relaxed.run({ config: fixture.config, genome: new Uint8Array(8) })).rejects.toThrow(/genome has 2 values/);
  });

  it('terminates a job over the time limit, replaces the worker, and refuses jobs beyond the queue', async () => {
    const fixture = uploadFixture(4);
    const slow = pool.run(expensiveJob());
    const queued = [pool.run(expensiveJob()), pool.run(expensiveJob())];
    await expect(pool.run(expensiveJob())).rejects.toBeInstanceOf(ResimBusyError);
    await expect(slow).rejects.toBeInstanceOf(ResimTimeoutError);
    for (const job of queued) await expect(job).rejects.toBeInstanceOf(ResimTimeoutError);
    // The replacement worker takes the next job.
    const result = await pool.run({ config: fixture.config, genome: genomeToBytes(fixture.genomeValues) });
    expect(result.fitness).toBe(fixture.fitness);
  });
});
