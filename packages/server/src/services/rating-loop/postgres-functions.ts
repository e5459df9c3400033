/**
 * The rating loop's two server-side functions on PostgreSQL (postgres.ts
 * calls them): a single task's lease in one call, and a batch of votes in
 * one call, each for a batch. Their SQL is written from the rules (rules.ts: eligibility, the
 * policy queues, the open tasks a lease gives again), so the rules stay in
 * one place; only the arithmetic of a vote's standing stays in TypeScript,
 * and the vote function is given its results.
 */
import { pgFunction, type PgFunction } from '../../db/pg/functions.js';
import { eligibleSql, POLICY_QUEUES, type AssignmentPolicyId, type AssignmentQueue } from './rules.js';

/** Eligibility of a row of `solutions` inside the lease function. */
const ELIGIBLE = `gold IS NULL AND ${eligibleSql('v_rater', 'v_except', 'v_except2')}`;

/**
 * One policy queue's pick (see PgRatingLoop and the SQLite engine's pick):
 * the lowest load, its tie broken at v_from, locked with SKIP LOCKED. FOR NO
 * KEY UPDATE: the lease changes no key, so the foreign-key checks of other
 * transactions' inserts (FOR KEY SHARE) neither wait for it nor make it
 * skip the row.
 */
function queuePick(queue: AssignmentQueue): string {
  const flags = queue.kind === 'active' ? `settled = 0 AND uncertain = ${queue.uncertain ? 1 : 0} AND ` : '';
  const order = queue.kind === 'active' ? 'load, critic_margin, shuffle' : 'load, shuffle';
  const margin = queue.kind === 'active' ? 'critic_margin = v_low.critic_margin AND ' : '';
  return `
    IF v_pick IS NULL THEN
      SELECT id, load, critic_margin INTO v_low FROM solutions WHERE ${flags}load < p_target AND ${ELIGIBLE} ORDER BY ${order} LIMIT 1;
      IF FOUND THEN
        SELECT id INTO v_pick FROM solutions
          WHERE ${flags}load = v_low.load AND ${margin}shuffle >= p_from[i] AND load < p_target AND ${ELIGIBLE}
          ORDER BY ${order} LIMIT 1 FOR NO KEY UPDATE SKIP LOCKED;
        IF v_pick IS NULL THEN
          SELECT id INTO v_pick FROM solutions WHERE ${flags}load < p_target AND ${ELIGIBLE} ORDER BY ${order} LIMIT 1 FOR NO KEY UPDATE SKIP LOCKED;
        END IF;
      END IF;
    END IF;`;
}

/** A leased task's solution counts into the answer (the caller keeps them for the vote: postgres.ts). */
const SOLUTION_COUNTS = `SELECT vote_sum, vote_count, uncertain, settled, gold, gold_sum, gold_count
          INTO o_vote_sum, o_vote_count, o_uncertain, o_settled, o_solution_gold, o_gold_sum, o_gold_count FROM solutions WHERE id = o_solution;`;

/**
 * A batch of single tasks' leases, one transaction, in the order given.
 * First the raters' advisory locks (the same key as the pair path's), in
 * one order for every batch; then for each lease: the open task to give
 * again (the `p_limit`-th oldest: openTaskToGive), else the policy's pick
 * among the eligible solutions below the target, locked (SKIP LOCKED:
 * PostgreSQL re-checks the locked row's load against the target, and a
 * later lease of the batch sees this one's load), and the new task with the
 * load it takes; `p_gold`: a gold check instead when there is one for the
 * rater (no load taken). Each answer carries the task and its solution's
 * counts as they are now (what a vote on it is worked out from); a lease
 * without a row in the answer (o_index is its position, from 1) found
 * nothing left.
 */
export function leaseFunction(policy: AssignmentPolicyId): PgFunction {
  return pgFunction(
    'crowdanim_leases',
    (name) => `CREATE FUNCTION ${name}(
  p_rater text[], p_limit integer[], p_pairs boolean[], p_gold boolean[], p_from bigint[], p_shuffle bigint[],
  p_now bigint, p_expires bigint, p_target integer)
RETURNS TABLE (o_index integer, o_task bigint, o_solution bigint, o_other bigint, o_expires bigint, o_issued bigint, o_gold integer,
  o_vote_sum integer, o_vote_count integer, o_uncertain integer, o_settled integer, o_solution_gold integer, o_gold_sum integer, o_gold_count integer)
LANGUAGE plpgsql VOLATILE AS $fn$
DECLARE
  i integer;
  v_rater text;
  v_open record;
  v_n integer;
  v_except bigint;
  v_except2 bigint;
  v_low record;
  v_pick bigint;
  v_gold bigint;
BEGIN
  PERFORM pg_advisory_xact_lock(hashtext(current_schema() || 'crowdanim:rater'), hashtext(r.id))
    FROM (SELECT DISTINCT id FROM unnest(p_rater) AS u(id) ORDER BY id) r;
  <<lease>>
  FOR i IN 1 .. coalesce(array_length(p_rater, 1), 0) LOOP
    v_rater := p_rater[i];
    v_n := 0;
    v_except := 0;
    v_except2 := 0;
    v_pick := NULL;
    v_gold := NULL;
    o_index := i;
    FOR v_open IN
      SELECT id, solution_id, other_solution_id, expires_at, issued_at, gold FROM tasks
      WHERE rater_id = v_rater AND used = 0 AND released = 0 AND expires_at > p_now AND (p_pairs[i] OR other_solution_id IS NULL)
      ORDER BY id LIMIT p_limit[i]
    LOOP
      v_n := v_n + 1;
      IF v_n = p_limit[i] THEN
        o_task := v_open.id; o_solution := v_open.solution_id; o_other := v_open.other_solution_id; o_expires := v_open.expires_at;
        o_issued := v_open.issued_at; o_gold := v_open.gold;
        ${SOLUTION_COUNTS}
        RETURN NEXT;
        CONTINUE lease;
      END IF;
      v_except := v_open.solution_id;
      v_except2 := coalesce(v_open.other_solution_id, 0);
    END LOOP;
${POLICY_QUEUES[policy].map(queuePick).join('\n')}
    CONTINUE lease WHEN v_pick IS NULL;
    o_expires := p_expires;
    o_issued := p_now;
    o_other := NULL;
    IF p_gold[i] THEN
      SELECT id INTO v_gold FROM solutions WHERE gold IS NOT NULL AND ${eligibleSql('v_rater', 'v_except', 'v_except2')} ORDER BY random() LIMIT 1;
      IF v_gold IS NOT NULL THEN
        INSERT INTO tasks (rater_id, solution_id, issued_at, expires_at, gold, other_solution_id) VALUES (v_rater, v_gold, p_now, p_expires, 1, NULL) RETURNING id INTO o_task;
        o_solution := v_gold;
        o_gold := 1;
        ${SOLUTION_COUNTS}
        RETURN NEXT;
        CONTINUE lease;
      END IF;
    END IF;
    INSERT INTO tasks (rater_id, solution_id, issued_at, expires_at, gold, other_solution_id) VALUES (v_rater, v_pick, p_now, p_expires, 0, NULL) RETURNING id INTO o_task;
    UPDATE solutions SET open_leases = open_leases + 1, load = load + 1, shuffle = p_shuffle[i] WHERE id = v_pick
      RETURNING vote_sum, vote_count, uncertain, settled, gold, gold_sum, gold_count
      INTO o_vote_sum, o_vote_count, o_uncertain, o_settled, o_solution_gold, o_gold_sum, o_gold_count;
    o_solution := v_pick;
    o_gold := 0;
    RETURN NEXT;
  END LOOP;
END
$fn$`,
  );
}

/** The columns the vote function answers with a vote's task and solution as they are (TaskForVote's, prefixed). */
export const VOTE_ROW_COLUMNS =
  'o_rater text, o_solution bigint, o_issued bigint, o_expires bigint, o_used integer, o_released integer, o_gold integer, o_other bigint, ' +
  'o_vote_sum integer, o_vote_count integer, o_uncertain integer, o_settled integer, o_solution_gold integer, o_gold_sum integer, o_gold_count integer';

/**
 * A batch of single votes, one transaction, in the order given (by
 * solution, so two instances' batches lock rows in one order). Each vote
 * locks its task and then the task's solution (FOR NO KEY UPDATE, as the
 * lease); when they are not what the vote was worked out from (p_rater,
 * p_solution and p_sum ... p_gold_vote: what the caller last knew, from
 * the lease, an earlier vote, or an earlier answer of this function), the
 * vote is `changed`, nothing of it is written, and the answer carries the
 * task and solution as they are, so the caller can check and work it out
 * again without another read; no such task: `missing`. A second vote of
 * the rater on the solution is `already_rated`; else the rating, the task's
 * use and the solution's new counts and standing (computed by voteEffect)
 * are written: `stored`.
 */
export const VOTE_FUNCTION = pgFunction(
  'crowdanim_votes',
  (name) => `CREATE FUNCTION ${name}(
  p_task bigint[], p_rater text[], p_solution bigint[], p_value integer[], p_glitch integer[], p_gold_vote integer[], p_lease integer[],
  p_sum integer[], p_count integer[], p_gold_sum integer[], p_gold_count integer[],
  p_new_sum integer[], p_new_count integer[], p_wilson double precision[], p_uncertain integer[], p_settled integer[],
  p_now bigint, p_simulated integer)
RETURNS TABLE (o_task bigint, o_status text, ${VOTE_ROW_COLUMNS})
LANGUAGE plpgsql VOLATILE AS $fn$
DECLARE
  i integer;
  v_t record;
  v_s record;
BEGIN
  FOR i IN 1 .. coalesce(array_length(p_task, 1), 0) LOOP
    o_task := p_task[i];
    SELECT * INTO v_t FROM tasks WHERE id = p_task[i] FOR NO KEY UPDATE;
    IF NOT FOUND THEN
      o_status := 'missing';
      RETURN NEXT;
      CONTINUE;
    END IF;
    SELECT vote_sum, vote_count, uncertain, settled, gold, gold_sum, gold_count INTO v_s FROM solutions WHERE id = v_t.solution_id FOR NO KEY UPDATE;
    IF v_t.rater_id <> p_rater[i] OR v_t.solution_id <> p_solution[i] OR v_t.other_solution_id IS NOT NULL
       OR v_t.used <> 0 OR v_t.released <> 0 OR v_t.expires_at <= p_now OR v_t.gold <> 1 - p_lease[i]
       OR v_s.vote_sum <> p_sum[i] OR v_s.vote_count <> p_count[i] OR v_s.gold_sum <> p_gold_sum[i] OR v_s.gold_count <> p_gold_count[i]
       OR (v_s.gold IS NOT NULL) <> (p_gold_vote[i] = 1) THEN
      o_status := 'changed';
      o_rater := v_t.rater_id; o_solution := v_t.solution_id; o_issued := v_t.issued_at; o_expires := v_t.expires_at;
      o_used := v_t.used; o_released := v_t.released; o_gold := v_t.gold; o_other := v_t.other_solution_id;
      o_vote_sum := v_s.vote_sum; o_vote_count := v_s.vote_count; o_uncertain := v_s.uncertain; o_settled := v_s.settled;
      o_solution_gold := v_s.gold; o_gold_sum := v_s.gold_sum; o_gold_count := v_s.gold_count;
      RETURN NEXT;
      CONTINUE;
    END IF;
    o_rater := NULL; o_solution := NULL; o_issued := NULL; o_expires := NULL; o_used := NULL; o_released := NULL; o_gold := NULL; o_other := NULL;
    o_vote_sum := NULL; o_vote_count := NULL; o_uncertain := NULL; o_settled := NULL; o_solution_gold := NULL; o_gold_sum := NULL; o_gold_count := NULL;
    INSERT INTO ratings (rater_id, solution_id, task_id, value, created_at, simulated, gold, glitch)
      VALUES (p_rater[i], p_solution[i], p_task[i], p_value[i], p_now, p_simulated, p_gold_vote[i], p_glitch[i])
      ON CONFLICT (rater_id, solution_id) DO NOTHING;
    IF NOT FOUND THEN
      o_status := 'already_rated';
      RETURN NEXT;
      CONTINUE;
    END IF;
    UPDATE tasks SET used = 1 WHERE id = p_task[i];
    UPDATE solutions SET vote_sum = p_new_sum[i], vote_count = p_new_count[i],
        gold_sum = gold_sum + p_gold_vote[i] * p_value[i], gold_count = gold_count + p_gold_vote[i],
        open_leases = open_leases - p_lease[i], load = load + (1 - p_gold_vote[i]) - p_lease[i],
        wilson_lower = p_wilson[i], uncertain = p_uncertain[i], settled = p_settled[i], glitch_flags = glitch_flags + p_glitch[i]
      WHERE id = p_solution[i];
    o_status := 'stored';
    RETURN NEXT;
  END LOOP;
END
$fn$`,
);
