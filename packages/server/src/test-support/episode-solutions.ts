import { createRng, genomeToBytes, parseExperimentConfig, randomGenome, resolveExperiment, runEpisode, type ExperimentConfigInput } from '@crowdanim/core';
import type { CrowdApp } from '../http/app.js';
import { drawShuffle } from '../services/rating-loop/index.js';

/**
 * Stores `count` solutions of random genomes with their real clips (what a
 * critic learns from), without re-simulation through the API. Returns each
 * one's id and distance. The default config is pinned to version 2, so the
 * solutions (and what a critic learns of them) stay the same when the
 * defaults change.
 */
export async function insertEpisodeSolutions(
  app: CrowdApp,
  count: number,
  seed: number,
  input: ExperimentConfigInput = { version: 2, episodeSeconds: 1 },
): Promise<{ id: number; distance: number }[]> {
  const config = parseExperimentConfig(input);
  const layout = resolveExperiment(config).layout;
  const rng = createRng('seeded', seed);
  const stored: { id: number; distance: number }[] = [];
  for (let i = 0; i < count; i++) {
    const genome = randomGenome(layout, rng);
    const episode = runEpisode(config, genome);
    const id = await app.locals.repos.solutions.insert({
      skeleton: 'walker-v1',
      network: layout.sizes.join(':'),
      fitness: episode.fitness,
      source: 'api',
      parentId: null,
      generation: 0,
      contributorId: null,
      createdAt: Date.UTC(2026, 0, 1),
      shuffle: drawShuffle(),
      terms: JSON.stringify(episode.terms),
      config: JSON.stringify(config),
      genome: genomeToBytes(genome),
      clip: episode.clip,
    });
    stored.push({ id, distance: episode.terms.distance });
  }
  return stored;
}
