import { z } from 'zod';

/**
 * The offline vote queue as stored in localStorage, checked with zod when
 * read back. A chunk of its own (vote-queue.ts imports it only when
 * something is stored), so the rating route loads no zod to find the queue
 * empty.
 */
const taskId = z.number().int().positive();
/** ISO time the rater cast it. */
const castAt = z.string();

/**
 * A single task's vote (`value`, `glitch`) or a pair task's (`choice`). The
 * stored format stays version 1: a queue written before pairs holds single
 * votes only, which still parse.
 */
export const queuedVoteSchema = z.union([
  z.object({ taskId, value: z.union([z.literal(0), z.literal(1)]), glitch: z.boolean(), castAt }),
  z.object({ taskId, choice: z.enum(['left', 'right', 'tie']), castAt }),
]);
export type QueuedVote = z.infer<typeof queuedVoteSchema>;

const storedQueueSchema = z.object({ version: z.literal(1), votes: z.array(z.unknown()) });

/** The stored votes that pass the schema, one per task (anything else is dropped: it could never be sent). */
export function parseStoredQueue(raw: unknown): QueuedVote[] {
  const stored = storedQueueSchema.safeParse(raw);
  if (!stored.success) return [];
  const votes: QueuedVote[] = [];
  for (const entry of stored.data.votes) {
    const vote = queuedVoteSchema.safeParse(entry);
    if (vote.success && !votes.some((v) => v.taskId === vote.data.taskId)) votes.push(vote.data);
  }
  return votes;
}
