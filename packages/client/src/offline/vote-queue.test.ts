import { describe, expect, it } from 'vitest';
import { ApiError } from '../api/client';
import { localVoteStore, VoteQueue, type QueuedVote, type VoteOutcome, type VoteStore, type VoteSender } from './vote-queue';
import { parseStoredQueue } from './vote-schema';

const memory = (initial?: unknown): VoteStore & { value: unknown } => {
  const store = {
    value: initial,
    read: () => store.value,
    write: (v: unknown) => {
      store.value = JSON.parse(JSON.stringify(v));
    },
    clear: () => {
      store.value = undefined;
    },
  };
  return store;
};

const queueOf = (store: VoteStore, send: VoteSender) => new VoteQueue(store, send, parseStoredQueue);

const vote = (taskId: number, value: 0 | 1 = 1): QueuedVote => ({ taskId, value, glitch: false, castAt: '2026-12-17T10:00:00.000Z' });
const offline = () => Promise.reject(new TypeError('Failed to fetch'));

describe('VoteQueue', () => {
  it('keeps a vote the network could not send and sends it, once, on the next flush', async () => {
    const store = memory();
    let online = false;
    const sent: number[] = [];
    const queue = queueOf(store, async (v) => {
      if (!online) return offline();
      sent.push(v.taskId);
    });
    await queue.add(vote(7));
    expect(await queue.flush()).toBe('offline');
    expect((await queue.pending()).map((v) => v.taskId)).toEqual([7]);
    online = true;
    expect(await queue.flush()).toBe('done');
    expect(await queue.flush()).toBe('done');
    expect(sent).toEqual([7]);
    expect(await queue.pending()).toEqual([]);
  });

  it('sends oldest first and stops at the first that cannot go, keeping it and the rest', async () => {
    const store = memory();
    const sent: number[] = [];
    const queue = queueOf(store, async (v) => {
      if (v.taskId === 2) return offline();
      sent.push(v.taskId);
    });
    for (const id of [1, 2, 3]) await queue.add(vote(id));
    expect(await queue.flush()).toBe('offline');
    expect(sent).toEqual([1]);
    expect((await queue.pending()).map((v) => v.taskId)).toEqual([2, 3]);
  });

  it('reads task_used on a resend as already counted and task_expired as expired, and drops both', async () => {
    let online = false;
    const queue = queueOf(memory(), async (v) => {
      if (!online) return offline();
      throw v.taskId === 1 ? new ApiError(409, 'task_used', 'already rated') : new ApiError(409, 'task_expired', 'lease expired');
    });
    const outcomes: [number, VoteOutcome][] = [];
    queue.onSettled((v, o) => outcomes.push([v.taskId, o]));
    await queue.add(vote(1));
    await queue.add(vote(2));
    // The first send may have reached the server before the network failed: the next is a resend.
    expect(await queue.flush()).toBe('offline');
    online = true;
    expect(await queue.flush()).toBe('done');
    expect(await queue.flush()).toBe('done');
    expect(outcomes).toEqual([
      [1, { kind: 'already-counted' }],
      [2, { kind: 'expired' }],
    ]);
    expect(await queue.pending()).toEqual([]);
  });

  it('drops a refused vote but keeps one refused by a server error or rate limit for later', async () => {
    const errors: Record<number, ApiError> = { 1: new ApiError(403, 'forbidden', 'not yours'), 2: new ApiError(503, 'unavailable', 'later'), 3: new ApiError(429, 'rate_limited', 'slow') };
    // The API client's own "could not reach the server" is kept too.
    const unreachable = queueOf(memory(), async () => {
      throw new ApiError(0, 'network', 'could not reach the server');
    });
    await unreachable.add(vote(6));
    expect(await unreachable.flush()).toBe('offline');
    expect((await unreachable.pending()).map((v) => v.taskId)).toEqual([6]);
    const queue = queueOf(memory(), async (v) => {
      throw errors[v.taskId];
    });
    const outcomes: VoteOutcome[] = [];
    queue.onSettled((_, o) => outcomes.push(o));
    await queue.add(vote(1));
    await queue.add(vote(2));
    expect(await queue.flush()).toBe('offline');
    expect(outcomes).toEqual([{ kind: 'rejected', message: 'forbidden: not yours' }]);
    expect((await queue.pending()).map((v) => v.taskId)).toEqual([2]);
  });

  it('runs one flush at a time: a second call while one is under way sends nothing twice', async () => {
    let release: () => void = () => undefined;
    const gate = new Promise<void>((resolve) => (release = resolve));
    let sends = 0;
    const queue = queueOf(memory(), async () => {
      sends++;
      await gate;
    });
    await queue.add(vote(5));
    const first = queue.flush();
    const second = queue.flush();
    release();
    expect(await Promise.all([first, second])).toEqual(['done', 'done']);
    expect(sends).toBe(1);
  });

  it('on a first send, task_used is another vote on the task: this one is refused, not counted', async () => {
    const queue = queueOf(memory(), async () => {
      throw new ApiError(409, 'task_used', 'this task already has a vote');
    });
    const outcomes: VoteOutcome[] = [];
    queue.onSettled((_, o) => outcomes.push(o));
    await queue.add(vote(3));
    expect(await queue.flush()).toBe('done');
    expect(outcomes).toEqual([{ kind: 'rejected', message: 'task_used: this task already has a vote' }]);
  });

  it('a vote stored before the page loaded may have been sent: task_used on its send is already counted', async () => {
    const store = memory({ version: 1, votes: [vote(8)] });
    const queue = queueOf(store, async () => {
      throw new ApiError(409, 'task_used', 'this task already has a vote');
    });
    const outcomes: VoteOutcome[] = [];
    queue.onSettled((_, o) => outcomes.push(o));
    expect(await queue.flush()).toBe('done');
    expect(outcomes).toEqual([{ kind: 'already-counted' }]);
  });

  it('keeps a vote added while a flush is under way', async () => {
    let release: () => void = () => undefined;
    const gate = new Promise<void>((resolve) => (release = resolve));
    const sent: number[] = [];
    const queue = queueOf(memory(), async (v) => {
      if (v.taskId === 1) await gate;
      sent.push(v.taskId);
    });
    await queue.add(vote(1));
    const flushing = queue.flush();
    const adding = queue.add(vote(2));
    release();
    await adding;
    expect(await flushing).toBe('done');
    expect(sent).toEqual([1, 2]);
  });

  it('parses storage once: adding and sending offline needs no parser (it may be a chunk the network cannot give)', async () => {
    let parses = 0;
    const store = memory({ version: 1, votes: [vote(1)] });
    const queue = new VoteQueue(store, offline, (raw) => {
      parses++;
      return parseStoredQueue(raw);
    });
    await queue.add(vote(2));
    expect(await queue.flush()).toBe('offline');
    expect((await queue.pending()).map((v) => v.taskId)).toEqual([1, 2]);
    expect(parses).toBe(1);
    // Another tab wrote the queue: the next read parses it again.
    store.value = { version: 1, votes: [vote(3)] };
    queue.forget();
    expect((await queue.pending()).map((v) => v.taskId)).toEqual([3]);
    expect(parses).toBe(2);
  });

  it('takes one vote per task', async () => {
    const queue = queueOf(memory(), async () => undefined);
    await queue.add(vote(4, 1));
    await queue.add(vote(4, 0));
    expect(await queue.pending()).toEqual([vote(4, 1)]);
  });

  it('ignores what in storage does not pass the schema', async () => {
    const bad = memory({ version: 1, votes: [vote(1), { taskId: -3, value: 1, glitch: false, castAt: 'x' }, { taskId: 2, value: 2 }, 'junk', vote(1, 0), vote(9, 0)] });
    expect(await queueOf(bad, async () => undefined).pending()).toEqual([vote(1), vote(9, 0)]);
    expect(await queueOf(memory({ version: 2, votes: [vote(1)] }), async () => undefined).pending()).toEqual([]);
    expect(await queueOf(memory('not json at all'), async () => undefined).pending()).toEqual([]);
  });

  it('keeps a pair vote cast offline and sends it, once, with its choice, in order with single votes', async () => {
    let online = false;
    const sent: QueuedVote[] = [];
    const queue = queueOf(memory(), async (v) => {
      if (!online) return offline();
      sent.push(v);
    });
    const pair: QueuedVote = { taskId: 12, choice: 'tie', castAt: '2026-12-17T10:00:01.000Z' };
    await queue.add(vote(11));
    await queue.add(pair);
    // One vote per task, whatever its kind.
    await queue.add({ taskId: 12, choice: 'left', castAt: '2026-12-17T10:00:02.000Z' });
    expect(await queue.flush()).toBe('offline');
    online = true;
    expect(await queue.flush()).toBe('done');
    expect(await queue.flush()).toBe('done');
    expect(sent).toEqual([vote(11), pair]);
  });

  it('reads pair votes back from storage and drops ones outside the schema', async () => {
    const pair = { taskId: 5, choice: 'right', castAt: '2026-12-17T10:00:00.000Z' };
    const stored = memory({ version: 1, votes: [pair, { taskId: 6, choice: 'both', castAt: 'x' }, { taskId: 7, choice: 'left' }, { taskId: 8, castAt: 'x' }, vote(9)] });
    expect(await queueOf(stored, async () => undefined).pending()).toEqual([pair, vote(9)]);
  });

  it('survives a reload: the localStorage store gives a new queue the votes of the old one', async () => {
    await queueOf(localVoteStore, offline).add(vote(11));
    const sent: number[] = [];
    expect(await queueOf(localVoteStore, async (v) => void sent.push(v.taskId)).flush()).toBe('done');
    expect(sent).toEqual([11]);
    // An empty queue is no key at all (finding it empty reads nothing).
    expect(localStorage.getItem('crowdanim.voteQueue')).toBeNull();
  });
});
