import { decodeClip, type DecodedClip } from '../clip/codec.js';
import { parseExperimentConfig, resolveExperiment } from '../config/experiment.js';
import { randomGenome } from '../controller/genome.js';
import { runEpisode } from '../episode/episode.js';
import { CYCLE_VERSION, type CycleFound } from '../gait/cycle.js';
import { createRng } from '../rng/factory.js';

/** For the export tests: a recorded episode of a skeleton with a seeded random controller (it flails; the poses are real). */
export function episodeClip(skeleton: string, seconds = 2): DecodedClip {
  const config = parseExperimentConfig({ skeleton, episodeSeconds: seconds, fitness: { terminate: false } });
  const genome = randomGenome(resolveExperiment(config).layout, createRng('seeded', 7));
  return decodeClip(runEpisode(config, genome).clip);
}

/** For the export tests: a "cycle" over frames start..end of a clip (not a real gait: the exports only read its window and travel). */
export function windowCycle(clip: DecodedClip, pelvis: number, start: number, end: number): CycleFound {
  const a = clip.frames[start]![pelvis]!;
  const b = clip.frames[end]![pelvis]!;
  return {
    version: CYCLE_VERSION,
    found: true,
    periodS: (end - start) / clip.fps,
    periods: 1,
    strideM: b[0] - a[0],
    startFrame: start,
    endFrame: end,
    fps: clip.fps,
    travel: { x: b[0] - a[0], y: b[1] - a[1] },
    periodicity: 1,
    seamErrorRad: 0,
    seamSpeedErrorRadS: 0,
    seamHeightErrorM: 0,
  };
}
