/**
 * A cheap, valid upload: a walker with a tiny network and a half-second
 * episode, with the exact fitness core computes for it.
 */
import { encodeGenome, parseExperimentConfig, resolveExperiment, runEpisode } from '@crowdanim/core/sim';

/** Pinned to config version 2, so that the fixture's network and motion stay what the tests were written for when the defaults change. */
export const FIXTURE_CONFIG = { version: 2, skeleton: 'walker', network: { hidden: [4] }, episodeSeconds: 0.5, fitness: { terminate: false } };

export interface UploadFixture {
  config: Record<string, unknown>;
  genome: string;
  genomeValues: Float32Array;
  fitness: number;
  terms: Record<string, number>;
  genomeLength: number;
}

export function uploadFixture(seed = 1, config: Record<string, unknown> = FIXTURE_CONFIG): UploadFixture {
  const parsed = parseExperimentConfig(config);
  const length = resolveExperiment(parsed).layout.genomeLength;
  const values = new Float32Array(length);
  for (let i = 0; i < length; i++) values[i] = (((i + 1) * 2654435761 * seed) % 1000) / 1000 - 0.5;
  const result = runEpisode(parsed, values);
  return { config, genome: encodeGenome(values), genomeValues: values, fitness: result.fitness, terms: { ...result.terms }, genomeLength: length };
}
