import { describe, expect, it } from 'vitest';
import { PgBatcher, settledError, settledValue, type Settled } from './batcher.js';

/** A batch executor whose calls the test settles by hand. */
function manual() {
  const calls: { inputs: number[]; settle: (results: Settled<number>[]) => void; fail: (error: unknown) => void }[] = [];
  let called: () => void = () => {};
  const execute = (inputs: number[]) =>
    new Promise<Settled<number>[]>((resolve, reject) => {
      calls.push({ inputs, settle: resolve, fail: reject });
      called();
    });
  const nextCall = () => new Promise<void>((resolve) => (called = resolve));
  return { calls, execute, nextCall };
}

describe('PgBatcher', () => {
  it('sends the units of one turn as one batch, in arrival order, each settling with its own outcome', async () => {
    const { calls, execute, nextCall } = manual();
    const batcher = new PgBatcher(execute);
    const first = nextCall();
    const answers = Promise.allSettled([1, 2, 3].map((n) => batcher.run(n)));
    await first;
    expect(calls.map((c) => c.inputs)).toEqual([[1, 2, 3]]);
    calls[0]!.settle([settledValue(10), settledError(new Error('two')), settledValue(30)]);
    const results = await answers;
    expect(results.map((r) => (r.status === 'fulfilled' ? r.value : (r.reason as Error).message))).toEqual([10, 'two', 30]);
  });

  it('keeps at most maxInFlight batches under way; what arrives meanwhile forms the next batch', async () => {
    const { calls, execute, nextCall } = manual();
    const batcher = new PgBatcher(execute, { maxInFlight: 1 });
    let call = nextCall();
    const a = batcher.run(1);
    await call;
    const rest = [batcher.run(2), batcher.run(3)];
    // Another turn passes: the second batch waits for the first.
    await new Promise((resolve) => setImmediate(resolve));
    expect(calls).toHaveLength(1);
    call = nextCall();
    calls[0]!.settle([settledValue(1)]);
    await call;
    expect(calls.map((c) => c.inputs)).toEqual([[1], [2, 3]]);
    calls[1]!.settle([settledValue(2), settledValue(3)]);
    expect(await Promise.all([a, ...rest])).toEqual([1, 2, 3]);
    await batcher.idle();
  });

  it('rejects every unit of a batch whose statement failed, and goes on with the next batch', async () => {
    const { calls, execute, nextCall } = manual();
    const batcher = new PgBatcher(execute, { maxUnits: 2 });
    let call = nextCall();
    const units = Promise.allSettled([1, 2, 3].map((n) => batcher.run(n)));
    await call;
    call = nextCall();
    calls[0]!.fail(new Error('connection lost'));
    await call;
    calls.find((c) => c.inputs[0] === 3)!.settle([settledValue(3)]);
    const results = await units;
    expect(results.map((r) => (r.status === 'fulfilled' ? r.value : (r.reason as Error).message))).toEqual(['connection lost', 'connection lost', 3]);
    expect(calls.map((c) => c.inputs)).toEqual([[1, 2], [3]]);
  });
});
