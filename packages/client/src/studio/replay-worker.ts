/// <reference lib="webworker" />
// Replays one genome's episode off the page's thread: an opened run result's best.
import { decodeGenome, parseExperimentConfig, resolveExperiment, runEpisode } from '@crowdanim/core/sim';
import { toReplayWorkerSchema, type FromReplayWorker } from './replay-protocol';

const scope = self as unknown as DedicatedWorkerGlobalScope;
scope.addEventListener('message', (event: MessageEvent<unknown>) => {
  const parsed = toReplayWorkerSchema.safeParse(event.data);
  if (!parsed.success) return;
  const { requestId, config, genome } = parsed.data;
  let reply: FromReplayWorker;
  try {
    const parsedConfig = parseExperimentConfig(config);
    const decoded = decodeGenome(genome);
    const expected = resolveExperiment(parsedConfig).layout.genomeLength;
    if (decoded.length !== expected) throw new Error(`the genome has ${decoded.length} parameters; this config's network takes ${expected}`);
    const episode = runEpisode(parsedConfig, decoded);
    reply = { type: 'result', requestId, clip: new Uint8Array(episode.clip), fitness: episode.fitness, terms: { ...episode.terms } };
  } catch (e) {
    reply = { type: 'error', requestId, message: e instanceof Error ? e.message : String(e) };
  }
  scope.postMessage(reply, reply.type === 'result' ? [reply.clip.buffer] : []);
});
