import { vote } from '../api/client';
import { readVoteCount, writeVoteCount } from '../gallery/votes';
import { localVoteStore, VoteQueue } from './vote-queue';

/** This page's queue: localStorage, sent with the API client's vote(), checked with zod (loaded only when something is stored). */
export const voteQueue = new VoteQueue(
  localVoteStore,
  (v) => vote(v.taskId, v.value, v.glitch),
  async (raw) => (await import('./vote-schema')).parseStoredQueue(raw),
);

// "Your votes" counts votes the server has, wherever the queue settles them (a flush on another page too).
voteQueue.onSettled((_, outcome) => {
  if (outcome.kind === 'sent' || outcome.kind === 'already-counted') writeVoteCount(readVoteCount() + 1);
});

/** Sends what is queued whenever the browser says the network is back (on any page, not only /rate). */
export function syncVotesWhenOnline(): () => void {
  const flush = () => void voteQueue.flush();
  window.addEventListener('online', flush);
  return () => window.removeEventListener('online', flush);
}
