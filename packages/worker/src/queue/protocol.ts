import { createHash } from 'node:crypto';
import type { Genome } from '@crowdanim/core/sim';
import { z } from 'zod';
import { evaluationResultSchema, type WorkerEvaluation } from '../protocol.js';

/**
 * What travels through the BullMQ queue between `QueuePool` (the batch) and
 * `worker:serve`: one job per shard, its result as the job's return value.
 * Both ends validate what they receive with these schemas.
 *
 * - The config travels with every job as JSON text, with the SHA-256 of that
 *   text: a worker evaluates only with a config whose hash it has checked.
 * - Genomes travel as one base64 Float32Array of `count` genomes back to back.
 * - Results are JSON in which the numbers JSON cannot carry (-0, NaN,
 *   ±Infinity) and clips (Uint8Array, base64) are tagged, so a result read
 *   from Redis is bit for bit what the worker computed.
 * - `runId` (one per pool), `generation` and `shard` name the job and come
 *   back in its result: a result of another run or generation is refused.
 */
export const QUEUE_PROTOCOL_VERSION = 1;
export const DEFAULT_QUEUE_NAME = 'crowdanim-eval';
export const SHARD_JOB_NAME = 'shard';

export const shardJobSchema = z.object({
  v: z.literal(QUEUE_PROTOCOL_VERSION),
  runId: z.string().regex(/^[A-Za-z0-9_]+$/),
  generation: z.int().min(0),
  shard: z.int().min(0),
  /** Index of the shard's first genome in the generation. */
  start: z.int().min(0),
  count: z.int().min(1),
  /** The ExperimentConfig as JSON text (initialPopulation emptied). */
  config: z.string().min(2),
  /** SHA-256 (hex) of `config`. */
  configHash: z.string().regex(/^[0-9a-f]{64}$/),
  /** base64 of a Float32Array holding `count` genomes. */
  genomes: z.string(),
  recordClip: z.boolean(),
});
export type ShardJob = z.infer<typeof shardJobSchema>;

export const shardResultSchema = z.object({
  v: z.literal(QUEUE_PROTOCOL_VERSION),
  runId: z.string(),
  generation: z.int(),
  shard: z.int(),
  configHash: z.string(),
  /** Who evaluated it (`worker:serve`'s name: host and pid). */
  worker: z.string(),
  /** Wall time of the evaluation itself on the worker, in ms. */
  evaluationMs: z.number().min(0),
  /** `encodeResults` text. */
  results: z.string(),
});
export type ShardResult = z.infer<typeof shardResultSchema>;

export function hashConfig(configJson: string): string {
  return createHash('sha256').update(configJson).digest('hex');
}

export function jobIdOf(runId: string, generation: number, shard: number): string {
  // BullMQ refuses custom ids with ':' and ids that are plain integers.
  return `${runId}-g${generation}-s${shard}`;
}

export function encodeGenomes(genomes: readonly Genome[], start: number, end: number): string {
  const length = genomes[start]!.length;
  const packed = new Float32Array((end - start) * length);
  for (let i = start; i < end; i++) {
    if (genomes[i]!.length !== length) throw new Error(`genome ${i} has ${genomes[i]!.length} values, genome ${start} ${length}`);
    packed.set(genomes[i]!, (i - start) * length);
  }
  return Buffer.from(packed.buffer, packed.byteOffset, packed.byteLength).toString('base64');
}

export function decodeGenomes(base64: string, count: number): Genome[] {
  const bytes = Buffer.from(base64, 'base64');
  if (bytes.byteLength % (4 * count) !== 0) throw new Error(`${bytes.byteLength} bytes of genomes do not split into ${count} genomes of float32`);
  const length = bytes.byteLength / 4 / count;
  const all = new Float32Array(bytes.byteLength / 4);
  new Uint8Array(all.buffer).set(bytes);
  return Array.from({ length: count }, (_, i) => all.slice(i * length, (i + 1) * length));
}

const SPECIAL = '$num';
const BYTES = '$b64';

/** Results as JSON text that keeps -0, NaN, ±Infinity and clips. */
export function encodeResults(results: readonly WorkerEvaluation[]): string {
  return JSON.stringify(results, (_key, value: unknown) => {
    if (typeof value === 'number') {
      if (Object.is(value, -0)) return { [SPECIAL]: '-0' };
      if (!Number.isFinite(value)) return { [SPECIAL]: String(value) };
      return value;
    }
    if (value instanceof Uint8Array) return { [BYTES]: Buffer.from(value.buffer, value.byteOffset, value.byteLength).toString('base64') };
    return value;
  });
}

const specialNumbers: Record<string, number> = { '-0': -0, NaN: Number.NaN, Infinity: Number.POSITIVE_INFINITY, '-Infinity': Number.NEGATIVE_INFINITY };

/** The inverse of encodeResults, validated with the pool protocol's result schema. */
export function decodeResults(text: string): WorkerEvaluation[] {
  const raw: unknown = JSON.parse(text, (_key, value: unknown) => {
    if (typeof value === 'object' && value !== null && !Array.isArray(value)) {
      const keys = Object.keys(value);
      if (keys.length === 1 && keys[0] === SPECIAL) {
        const name = (value as Record<string, unknown>)[SPECIAL];
        if (typeof name === 'string' && Object.hasOwn(specialNumbers, name)) return specialNumbers[name];
      }
      if (keys.length === 1 && keys[0] === BYTES) {
        const data = (value as Record<string, unknown>)[BYTES];
        if (typeof data === 'string') return new Uint8Array(Buffer.from(data, 'base64'));
      }
    }
    return value;
  });
  return z.array(evaluationResultSchema).parse(raw);
}

/** `redis://HOST:PORT[/DB]` (or rediss://) checked, for the --queue flags. */
export function parseRedisUrl(text: string): URL {
  let url: URL;
  try {
    url = new URL(text);
  } catch {
    throw new Error(`must be a Redis URL such as redis://127.0.0.1:6379, got "${text}"`);
  }
  if (url.protocol !== 'redis:' && url.protocol !== 'rediss:') throw new Error(`must be a redis:// (or rediss://) URL, got "${text}"`);
  if (url.hostname === '') throw new Error(`names no host: "${text}"`);
  return url;
}
