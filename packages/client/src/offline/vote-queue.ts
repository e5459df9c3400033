import { ApiError } from '../api/client';
import { readJson, removeKey, STORAGE_KEYS, writeJson } from '../storage';
import type { QueuedVote } from './vote-schema';

export type { QueuedVote } from './vote-schema';

/**
 * Votes not yet answered by the server, kept in localStorage so a vote cast
 * while the network is down (or while the tab closes) is sent later, once.
 *
 * Exactly once rests on the task id: a vote is stored before its first
 * send and removed when an answer arrives, and the server takes one vote per
 * task. When a send reached the server but its answer was lost, the resend
 * gets 409 `task_used`: the vote was counted, and it leaves the queue as
 * such. A lease that ran out while the vote waited gives 409 `task_expired`:
 * the vote cannot count, and the page says so.
 *
 * An empty queue is no key at all, so finding it empty needs no parsing;
 * what is stored is checked by `parse` (zod, vote-schema.ts, loaded then).
 */
/** What became of one queued vote. */
export type VoteOutcome =
  | { kind: 'sent' }
  /** 409 task_used on a resend: the server had it already. */
  | { kind: 'already-counted' }
  /** 409 task_expired: the lease ran out before the vote arrived. */
  | { kind: 'expired' }
  /** Any other refusal (forbidden, not found, banned): it will never count. */
  | { kind: 'rejected'; message: string };

/** How a flush ended: every vote answered, or stopped at one the network could not send (kept for the next flush). */
export type FlushResult = 'done' | 'offline';

export interface VoteStore {
  /** undefined: nothing stored. */
  read(): unknown;
  write(value: unknown): void;
  clear(): void;
}

export type QueueParser = (raw: unknown) => QueuedVote[] | Promise<QueuedVote[]>;

export type VoteSender = (vote: QueuedVote) => Promise<unknown>;

export const localVoteStore: VoteStore = {
  read: () => readJson<unknown>(STORAGE_KEYS.voteQueue),
  write: (value) => void writeJson(STORAGE_KEYS.voteQueue, value),
  clear: () => removeKey(STORAGE_KEYS.voteQueue),
};

/**
 * A refusal that settles the vote (4xx but rate limiting); anything else (no
 * network, 5xx, 429) may pass later. task_used is "already counted" only on
 * a resend: on a vote's first send it means another vote took the task
 * (another tab), and this one does not count.
 */
function outcomeOfError(error: unknown, firstSend: boolean): VoteOutcome | null {
  if (!(error instanceof ApiError)) return null;
  if (error.status === 409 && error.code === 'task_used') return firstSend ? { kind: 'rejected', message: error.summary } : { kind: 'already-counted' };
  if (error.status === 409 && error.code === 'task_expired') return { kind: 'expired' };
  if (error.status >= 400 && error.status < 500 && error.status !== 429 && error.status !== 408) return { kind: 'rejected', message: error.summary };
  return null;
}

export class VoteQueue {
  private flushing: Promise<FlushResult> | undefined;
  /** Votes added by this page and not sent yet: their first send cannot be a resend (any stored before the page loaded may have reached the server). */
  private readonly unsent = new Set<number>();
  private readonly listeners = new Set<(vote: QueuedVote, outcome: VoteOutcome) => void>();

  /** Reads and writes of the store, one at a time (a vote added during a flush is not lost to its write). */
  private chain: Promise<unknown> = Promise.resolve();

  constructor(
    private readonly store: VoteStore,
    private readonly send: VoteSender,
    private readonly parse: QueueParser,
  ) {}

  private locked<T>(work: () => Promise<T>): Promise<T> {
    const run = this.chain.then(work, work);
    this.chain = run.catch(() => undefined);
    return run;
  }

  /**
   * The votes as this queue last read or wrote them. Storage is parsed once
   * (the parser may be a chunk to load, which the network may not give);
   * after that the queue trusts what it wrote itself. Another tab's write
   * (forget()) makes the next read parse again.
   */
  private known: QueuedVote[] | undefined;

  private async read(): Promise<QueuedVote[]> {
    if (this.known) return this.known;
    const raw = this.store.read();
    this.known = raw === undefined ? [] : await this.parse(raw);
    return this.known;
  }

  private write(votes: QueuedVote[]): void {
    this.known = votes;
    if (votes.length === 0) this.store.clear();
    else this.store.write({ version: 1, votes });
  }

  /** Drops what the queue knows of the store (it was changed elsewhere: another tab). */
  forget(): void {
    this.known = undefined;
  }

  /** The stored votes that pass the schema, oldest first. */
  pending(): Promise<QueuedVote[]> {
    return this.locked(() => this.read());
  }

  /** Stores a vote (one per task: a second vote for a queued task is ignored, as the server would refuse it). */
  add(vote: QueuedVote): Promise<void> {
    return this.locked(async () => {
      const votes = await this.read();
      if (votes.some((v) => v.taskId === vote.taskId)) return;
      this.write([...votes, vote]);
      this.unsent.add(vote.taskId);
    });
  }

  private remove(taskId: number): Promise<void> {
    return this.locked(async () => this.write((await this.read()).filter((v) => v.taskId !== taskId)));
  }

  /** Called with each vote's outcome as it settles (the rating page reports expired ones). */
  onSettled(listener: (vote: QueuedVote, outcome: VoteOutcome) => void): () => void {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }

  /**
   * Sends the queued votes oldest first. One flush at a time: a call during
   * a flush joins it, so no vote is in flight twice from this page.
   */
  flush(): Promise<FlushResult> {
    this.flushing ??= this.run().finally(() => {
      this.flushing = undefined;
    });
    return this.flushing;
  }

  private async run(): Promise<FlushResult> {
    for (;;) {
      const vote = (await this.pending())[0];
      if (!vote) return 'done';
      let outcome: VoteOutcome | null;
      const firstSend = this.unsent.delete(vote.taskId);
      try {
        await this.send(vote);
        outcome = { kind: 'sent' };
      } catch (error) {
        outcome = outcomeOfError(error, firstSend);
      }
      if (!outcome) return 'offline';
      await this.remove(vote.taskId);
      for (const listener of this.listeners) listener(vote, outcome);
    }
  }
}
