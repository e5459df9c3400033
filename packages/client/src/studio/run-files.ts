import { decodeClip } from '@crowdanim/core/clip';
import type { BestSolution } from '@crowdanim/core/sim';
import {
  findCycle,
  RESULT_FILE_FORMAT,
  RESULT_FILE_VERSION,
  skeletonSpecOf,
  base64ToBytes,
  type ExperimentConfig,
  type GaitReport,
  type ResultFile,
} from '@crowdanim/core/schema';

/**
 * The files of a run's best, made in the browser without publishing: the
 * run result (the same file `pnpm batch --out` writes, which the studio
 * opens again), the config, the genome, the clip, and the animation files
 * the server serves for a published solution (skinned glTF and DragonBones
 * with the whole clip and its gait cycles, BVH of the whole clip).
 */
export const BEST_FILE_KINDS = ['result', 'config', 'genome', 'clip', 'gltf', 'bvh', 'dragonbones'] as const;
export type BestFileKind = (typeof BEST_FILE_KINDS)[number];

export interface BestSource {
  config: ExperimentConfig;
  best: BestSolution;
  history: ResultFile['history'];
  /** The best distinct genomes, best first (the result file's `top`). */
  top: readonly BestSolution[];
  /** The best's clip in core's encoding (its episode under `config`). */
  clip: Uint8Array;
  gait: GaitReport | null;
  /** The files' common name, e.g. "crowdanim-studio-walker-v1". */
  name: string;
}

export const BEST_FILE_LABELS: Record<BestFileKind, string> = {
  result: 'Download run result',
  config: 'Download config',
  genome: 'Download genome',
  clip: 'Download clip',
  gltf: 'Download glTF',
  bvh: 'Download BVH',
  dragonbones: 'Download DragonBones',
};

/** The result file of a run (core's resultFileSchema). */
export function resultFileOf(source: BestSource): ResultFile {
  return { format: RESULT_FILE_FORMAT, version: RESULT_FILE_VERSION, config: source.config, history: [...source.history], best: source.best, top: [...source.top], gait: source.gait };
}

const json = (value: unknown) => new Blob([`${JSON.stringify(value, null, 2)}\n`], { type: 'application/json' });

/** One file of the best: its name and contents. The animation encoders load when first asked for. */
export async function bestFile(kind: BestFileKind, source: BestSource): Promise<{ filename: string; blob: Blob }> {
  const base = source.name;
  switch (kind) {
    case 'result':
      return { filename: `${base}-result.json`, blob: json(resultFileOf(source)) };
    case 'config':
      return { filename: `${base}-config.json`, blob: json(source.config) };
    case 'genome':
      return { filename: `${base}-genome.bin`, blob: new Blob([base64ToBytes(source.best.genome) as Uint8Array<ArrayBuffer>], { type: 'application/octet-stream' }) };
    case 'clip':
      return { filename: `${base}.clip`, blob: new Blob([source.clip as Uint8Array<ArrayBuffer>], { type: 'application/octet-stream' }) };
    default: {
      const { animationTakes, clipToBvh, takesToDragonBones, takesToGltf } = await import('@crowdanim/core/export');
      const clip = decodeClip(source.clip);
      const spec = skeletonSpecOf(source.config);
      if (kind === 'bvh') return { filename: `${base}.bvh`, blob: new Blob([clipToBvh(clip, spec)], { type: 'text/plain' }) };
      const takes = animationTakes(clip, findCycle(clip, spec, { fell: ((source.best.terms as Readonly<Record<string, number>>).fell ?? 0) > 0 }), 'whole');
      if (kind === 'gltf') return { filename: `${base}.gltf`, blob: json(await takesToGltf(takes, spec, { name: base })) };
      return { filename: `${base}_ske.json`, blob: json(takesToDragonBones(takes, spec, { name: base })) };
    }
  }
}
