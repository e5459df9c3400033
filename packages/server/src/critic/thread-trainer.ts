import type { Worker } from 'node:worker_threads';
import { spawnTsWorker } from '../threads/spawn.js';
import { trainingResultSchema } from './thread-messages.js';
import type { ComputedCritic, CriticTrainingJob } from './train.js';

/** Computes a critic from a training job (the retrainer's one dependency on threads). */
export interface CriticComputer {
  compute(job: CriticTrainingJob): Promise<ComputedCritic>;
  /** Stops a training under way (its promise rejects). */
  close(): Promise<void>;
}

const ENTRY = new URL('./train-thread.ts', import.meta.url);

/**
 * Trains each critic on a fresh worker thread, never on the request thread.
 * Trainings are rare (one per CROWDANIM_CRITIC_RETRAIN_RATINGS ratings), so
 * a thread is started for each and ends with it: nothing idles between them.
 */
export class ThreadCriticComputer implements CriticComputer {
  private readonly running = new Set<Worker>();

  compute(job: CriticTrainingJob): Promise<ComputedCritic> {
    return new Promise((resolve, reject) => {
      const worker = spawnTsWorker(ENTRY, { job });
      this.running.add(worker);
      let settled = false;
      const settle = (action: () => void) => {
        if (settled) return;
        settled = true;
        this.running.delete(worker);
        action();
      };
      worker.once('message', (raw: unknown) => {
        const parsed = trainingResultSchema.safeParse(raw);
        if (!parsed.success) {
          const why = parsed.error.issues[0]?.message ?? '';
          settle(() => reject(new Error(`the training thread sent a malformed result: ${why}`)));
        } else if (parsed.data.type === 'failed') {
          const why = parsed.data.message;
          settle(() => reject(new Error(why)));
        } else {
          const { type: _type, ...computed } = parsed.data;
          settle(() => resolve(computed));
        }
        void worker.terminate();
      });
      worker.once('error', (error) => settle(() => reject(error)));
      worker.once('exit', (code) => settle(() => reject(new Error(`the training thread exited with code ${code} before it answered`))));
    });
  }

  async close(): Promise<void> {
    await Promise.all([...this.running].map((worker) => worker.terminate()));
  }
}
