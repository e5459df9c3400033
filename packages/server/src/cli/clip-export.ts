import { writeFile, rename } from 'node:fs/promises';
import { parseArgs } from 'node:util';
import { ANIMATION_FORMATS } from '@crowdanim/core/api';
import { ConfigError, CYCLE_VARIANTS, decodeClip, decodeGenome, parseExperimentConfig, runEpisode, skeletonSpecOf, type DecodedClip, type SkeletonSpec } from '@crowdanim/core/sim';
import { readFileSync } from 'node:fs';
import { z } from 'zod';
import { ApiError } from '../errors.js';
import { animationFile, clipPart } from '../services/animation-export.js';
import type { Store } from '../repositories/store.js';
import { openCommandStore, UsageError, userFile } from './database.js';

export const CLIP_EXPORT_FORMATS = [...ANIMATION_FORMATS, 'json'] as const;

export const CLIP_EXPORT_USAGE = `usage: pnpm clip:export (--id N [--db FILE|URL] | --result FILE) --format gltf|bvh|dragonbones|json [--cycle whole|root|inplace] --out FILE
  --id N         a solution of the server's database (--db FILE or postgres:// URL, else CROWDANIM_DB): its stored clip
  --result FILE  a pnpm batch result file: its best genome, re-simulated with its config
  --format       gltf (skinned glTF 2.0, one file: the animations whole, cycle_root, cycle_inplace),
                 bvh (Biovision, cm and degrees: one animation), dragonbones (DragonBones JSON 5.5, a _ske.json:
                 the same animations as the glTF) or json (the decoded clip: one part)
  --cycle        whole (default): the clip as recorded; root: its gait cycle, the pelvis travelling; inplace: the cycle
                 with the forward travel removed. bvh and json hold that part alone; gltf and dragonbones hold all
                 three when the motion has a cycle (else the whole clip) and put that one first (exit 1 with the
                 reason when the motion has no cycle and --cycle asks for one)
  --out FILE     where to write (atomically: a temporary file renamed at the end)
The same files as GET /api/solutions/:id/animation.gltf, .bvh and .dragonbones (?cycle=); works offline.`;

/** What the command reads of a batch result file (pnpm batch --out). */
const batchResultSchema = z.object({
  format: z.literal('crowdanim-batch-result', { error: 'not a pnpm batch result file (its "format" is not "crowdanim-batch-result")' }),
  config: z.unknown(),
  best: z.object({ genome: z.string() }, { error: 'the result has no best solution' }).loose(),
}).loose();

/** `pnpm clip:export`: a clip as an animation file. Exit code 0, 2 bad arguments or input, 1 failure. */
export async function runClipExport(argv: readonly string[], out: (line: string) => void = console.log, err: (line: string) => void = console.error, env = process.env): Promise<number> {
  let store: Store | undefined;
  try {
    let values;
    try {
      ({ values } = parseArgs({
        args: [...argv],
        options: { id: { type: 'string' }, db: { type: 'string' }, result: { type: 'string' }, format: { type: 'string' }, cycle: { type: 'string', default: 'whole' }, out: { type: 'string' }, help: { type: 'boolean', short: 'h' } },
        strict: true,
      }));
    } catch (error) {
      throw new UsageError(`${(error as Error).message}\n${CLIP_EXPORT_USAGE}`);
    }
    if (values.help) {
      out(CLIP_EXPORT_USAGE);
      return 0;
    }
    const format = values.format;
    if (format === undefined || !(CLIP_EXPORT_FORMATS as readonly string[]).includes(format)) {
      throw new UsageError(`--format must be one of ${CLIP_EXPORT_FORMATS.join(', ')}${format === undefined ? '' : `, not "${format}"`}\n${CLIP_EXPORT_USAGE}`);
    }
    const variant = CYCLE_VARIANTS.find((v) => v === values.cycle);
    if (variant === undefined) throw new UsageError(`--cycle must be one of ${CYCLE_VARIANTS.join(', ')}, not "${values.cycle}"\n${CLIP_EXPORT_USAGE}`);
    if (values.out === undefined) throw new UsageError(`--out FILE is missing\n${CLIP_EXPORT_USAGE}`);
    if ((values.id === undefined) === (values.result === undefined)) throw new UsageError(`give either --id N (with the database) or --result FILE\n${CLIP_EXPORT_USAGE}`);
    if (values.result !== undefined && values.db !== undefined) throw new UsageError('--db goes with --id, not with --result');

    let clip: DecodedClip;
    let spec: SkeletonSpec;
    let name: string;
    let filename: string;
    let config: unknown;
    let terms: Record<string, number>;
    if (values.id !== undefined) {
      if (!/^[1-9][0-9]{0,14}$/.test(values.id)) throw new UsageError(`--id "${values.id}": a solution id is a positive integer`);
      const id = Number(values.id);
      store = await openCommandStore(values.db, env);
      const row = await store.solutions.get(id);
      const stored = await store.solutions.clip(id);
      if (!row || !stored) throw new ApiError(404, 'not_found', `no solution ${id}`);
      clip = decodeClip(new Uint8Array(stored));
      config = JSON.parse(row.config) as unknown;
      terms = JSON.parse(row.terms) as Record<string, number>;
      spec = skeletonSpecOf(parseExperimentConfig(config));
      name = `crowdanim solution ${id}`;
      filename = `crowdanim-${id}`;
    } else {
      const file = userFile(values.result!, env);
      let parsed;
      try {
        parsed = batchResultSchema.safeParse(JSON.parse(readFileSync(file, 'utf8')));
      } catch (error) {
        throw new UsageError(`--result ${values.result}: ${(error as Error).message}`);
      }
      if (!parsed.success) throw new UsageError(`--result ${values.result}: ${parsed.error.issues[0]!.message}`);
      let parsedConfig;
      try {
        parsedConfig = parseExperimentConfig(parsed.data.config);
      } catch (error) {
        if (error instanceof ConfigError) throw new UsageError(`--result ${values.result}: ${error.message}`);
        throw error;
      }
      const episode = runEpisode(parsedConfig, decodeGenome(parsed.data.best.genome));
      clip = decodeClip(episode.clip);
      config = parsedConfig;
      terms = { ...episode.terms };
      spec = skeletonSpecOf(parsedConfig);
      name = `crowdanim batch result ${values.result}`;
      filename = `crowdanim-${spec.id}`;
    }

    // A motion without a cycle is 422 no_cycle on the server; here a failure with the same reason.
    const chosen = ANIMATION_FORMATS.find((f) => f === format);
    const file = chosen === undefined ? undefined : await animationFile(chosen, clip, spec, { config, terms, name, filename }, variant);
    const part = file === undefined ? clipPart(clip, config, terms, variant) : undefined;
    const text = file?.body ?? `${JSON.stringify(part)}\n`;
    const target = userFile(values.out, env);
    const partial = `${target}.partial-${process.pid}`;
    await writeFile(partial, text);
    await rename(partial, target);
    const frames = file?.frames ?? part!.frames.length;
    const held = file === undefined ? '' : `; animations: ${file.animations.join(', ')}`;
    out(`clip:export: ${frames} frames of ${spec.id} at ${clip.fps} fps${variant === 'whole' ? '' : ` (the ${variant} cycle)`} as ${format} to ${values.out} (${text.length} bytes${held})`);
    return 0;
  } catch (error) {
    if (error instanceof UsageError) {
      err(`clip:export: ${error.message}`);
      return 2;
    }
    err(`clip:export: ${(error as Error).message}`);
    return 1;
  } finally {
    await store?.close();
  }
}
