/**
 * The PostgreSQL loop's vote path when what an instance knows is stale:
 * another instance voted on the solution since the lease, or leased the
 * task itself. The vote is still worked out from the solution's current
 * counts (the aggregates equal a recount), and a vote that no longer may
 * count is refused as on one instance.
 */
import { randomUUID } from 'node:crypto';
import { afterAll, describe, expect, it } from 'vitest';
import type { PgStore } from '../../repositories/pg/store.js';
import { insertSolution, recount } from '../../test-support/harness.js';
import { openTestPgStore } from '../../test-support/pg-test-store.js';
import type { RatingLoopSettings } from './contract.js';
import { PgRatingLoop } from './postgres.js';

const settings: RatingLoopSettings = { targetVotes: 10, leaseMs: 60_000, assignment: 'fewest', goldRate: 0, simulation: false, pairShare: 0 };
const stores: PgStore[] = [];
afterAll(async () => {
  for (const store of stores) await store.close();
});

async function twoInstances() {
  const first = await openTestPgStore();
  const second = await openTestPgStore(first.schema);
  stores.push(first.store, second.store);
  let now = Date.UTC(2026, 0, 1);
  const clock = { now: () => now, advance: (ms: number) => (now += ms) };
  return {
    a: new PgRatingLoop(first.store.pool, settings, clock.now),
    b: new PgRatingLoop(second.store.pool, settings, clock.now),
    store: first.store,
    sql: first.sql,
    clock,
    rater: async () => {
      const id = randomUUID();
      await first.store.raters.insert(id, Buffer.from(id.replaceAll('-', ''), 'hex'), now);
      return id;
    },
  };
}

describe('PgRatingLoop votes on stale knowledge', () => {
  it('counts a vote from the current counts after another instance voted on the solution, and one on a task the instance did not lease', async () => {
    const { a, b, store, sql, rater } = await twoInstances();
    const solution = await insertSolution(store);
    const raters = await Promise.all([rater(), rater(), rater()]);
    // Three leases of the one solution: two on instance a, one on b.
    const tasks = [await a.assign(raters[0]!), await a.assign(raters[1]!), await b.assign(raters[2]!)];
    expect(tasks.map((t) => t?.solutionId)).toEqual([solution, solution, solution]);
    // b votes first: a's counts for the solution are stale now.
    expect(await b.vote(raters[2]!, tasks[2]!.taskId, 1)).toMatchObject({ solutionId: solution, votes: 1, average: 1 });
    expect(await a.vote(raters[0]!, tasks[0]!.taskId, 0)).toMatchObject({ votes: 2, average: 0.5 });
    // A task a leased, voted on through b (which knows nothing of it).
    expect(await b.vote(raters[1]!, tasks[1]!.taskId, 1)).toMatchObject({ votes: 3 });
    expect((await recount(sql)).map((r) => [r.stored, r.counted])).toEqual([[[2, 3], [2, 3]]]);
    expect(await sql.one('SELECT load, open_leases FROM solutions WHERE id = ?', solution)).toEqual({ load: 3, open_leases: 0 });
  });

  it('refuses, on either instance, a second vote, another rater\'s task and an expired lease, changing nothing', async () => {
    const { a, b, store, sql, rater, clock } = await twoInstances();
    await insertSolution(store);
    await insertSolution(store);
    const [one, two] = await Promise.all([rater(), rater()]);
    const task = (await a.assign(one!))!;
    await a.vote(one!, task.taskId, 1);
    await expect(b.vote(one!, task.taskId, 1)).rejects.toMatchObject({ status: 409, code: 'task_used' });
    await expect(a.vote(one!, task.taskId, 1)).rejects.toMatchObject({ status: 409, code: 'task_used' });
    const other = (await a.assign(two!))!;
    await expect(b.vote(one!, other.taskId, 1)).rejects.toMatchObject({ status: 403 });
    await expect(a.vote(one!, other.taskId, 1)).rejects.toMatchObject({ status: 403 });
    await expect(b.vote(one!, 987654, 1)).rejects.toMatchObject({ status: 404 });
    clock.advance(settings.leaseMs);
    await expect(a.vote(two!, other.taskId, 0)).rejects.toMatchObject({ status: 409, code: 'task_expired' });
    expect(await sql.value('SELECT count(*) FROM ratings')).toBe(1);
  });
});
