import { vote, votePair } from '../api/client';
import { readVoteCount, writeVoteCount } from '../gallery/votes';
import { STORAGE_KEYS } from '../storage';
import { localVoteStore, VoteQueue } from './vote-queue';

/** This page's queue: localStorage, sent with the API client's vote() or votePair(), checked with zod (loaded only when something is stored). */
export const voteQueue = new VoteQueue(
  localVoteStore,
  (v) => ('choice' in v ? votePair(v.taskId, v.choice) : vote(v.taskId, v.value, v.glitch)),
  async (raw) => (await import('./vote-schema')).parseStoredQueue(raw),
);

// "Your votes" counts votes the server has, wherever the queue settles them (a flush on another page too).
voteQueue.onSettled((_, outcome) => {
  if (outcome.kind === 'sent' || outcome.kind === 'already-counted') writeVoteCount(readVoteCount() + 1);
});

/** Sends what is queued whenever the browser says the network is back (on any page, not only /rate); follows other tabs' queue writes. */
export function syncVotesWhenOnline(): () => void {
  const flush = () => void voteQueue.flush();
  const changed = (event: StorageEvent) => {
    if (event.key === STORAGE_KEYS.voteQueue || event.key === null) voteQueue.forget();
  };
  window.addEventListener('online', flush);
  window.addEventListener('storage', changed);
  return () => {
    window.removeEventListener('online', flush);
    window.removeEventListener('storage', changed);
  };
}
