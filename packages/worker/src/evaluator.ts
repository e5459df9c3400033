import { EpisodeRunner, parseExperimentConfig, resolveExperiment } from '@crowdanim/core/sim';
import { toWorkerSchema, type FromWorker, type WorkerEvaluation } from './protocol.js';
import { formatZodIssues } from '@crowdanim/core/schema';

/**
 * The inside of an evaluation worker, independent of the transport: it
 * validates each message, runs core's episodes and answers. Web Worker and
 * worker_threads entry files only connect it to their message port.
 */
export function createEvaluatorHandler(post: (message: FromWorker, transfer?: ArrayBuffer[]) => void): (data: unknown) => void {
  let runner: EpisodeRunner | undefined;
  let configId = -1;
  return (data) => {
    const parsed = toWorkerSchema.safeParse(data);
    if (!parsed.success) {
      post({ type: 'failed', jobId: null, message: `invalid message to worker: ${formatZodIssues(parsed.error)}` });
      return;
    }
    const message = parsed.data;
    try {
      if (message.type === 'configure') {
        runner = new EpisodeRunner(resolveExperiment(parseExperimentConfig(message.config)));
        configId = message.configId;
        post({ type: 'configured', configId });
        return;
      }
      if (!runner || message.configId !== configId) {
        throw new Error(`job ${message.jobId} is for configuration ${message.configId}, but this worker has ${configId}`);
      }
      const length = runner.experiment.layout.genomeLength;
      if (message.genomes.length !== message.count * length) {
        throw new Error(`job ${message.jobId}: ${message.genomes.length} values for ${message.count} genomes of ${length}`);
      }
      const results: WorkerEvaluation[] = [];
      const transfer: ArrayBuffer[] = [];
      for (let i = 0; i < message.count; i++) {
        const genome = message.genomes.subarray(i * length, (i + 1) * length);
        const episode = runner.run(genome, { recordClip: message.recordClip });
        const result: WorkerEvaluation = { fitness: episode.fitness, terms: episode.terms, steps: episode.steps, terminated: episode.terminated };
        if (episode.scenarios) result.scenarios = episode.scenarios;
        if (message.recordClip) {
          result.clip = episode.clip as Uint8Array<ArrayBuffer>;
          transfer.push(episode.clip.buffer as ArrayBuffer);
        }
        results.push(result);
      }
      post({ type: 'result', jobId: message.jobId, results }, transfer);
    } catch (error) {
      post({ type: 'failed', jobId: message.type === 'evaluate' ? message.jobId : null, message: (error as Error).message });
    }
  };
}
