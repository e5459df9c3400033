import { useCallback, useEffect, useLayoutEffect, useRef, useState } from 'react';
import { ApiError, requestTask, vote } from '../api/client';
import type { Task } from '../api/types';
import { ClipPlayer } from '../clip/ClipPlayer';
import { loadSolutionScene } from '../clip/load';
import type { Scene } from '../clip/scene';
import { Link } from '../router';
import { readVoteCount, writeVoteCount } from './votes';

export const RATE_QUESTION = 'Does this motion look natural and life-like?';

type Phase = 'loading' | 'task' | 'empty' | 'failed';

function describe(error: unknown): string {
  if (error instanceof ApiError) return error.summary;
  return error instanceof Error ? error.message : String(error);
}

const isTyping = (target: EventTarget | null) =>
  target instanceof HTMLElement && (target.isContentEditable || ['INPUT', 'TEXTAREA', 'SELECT'].includes(target.tagName));

/**
 * One animation at a time: the server assigns a task (POST /api/tasks), the
 * rater answers Yes or No (buttons, or Y / N / → / ←) or flags a physics
 * glitch (a No with the flag; G), the next one follows.
 * Imports core's clip and schema entry points only.
 */
export function RatePage() {
  const [phase, setPhase] = useState<Phase>('loading');
  const [task, setTask] = useState<Task | null>(null);
  const [scene, setScene] = useState<Scene | null>(null);
  const [busy, setBusy] = useState(false);
  const [error, setError] = useState<string | null>(null);
  const [votes, setVotes] = useState(readVoteCount);
  const generation = useRef(0);

  const loadTask = useCallback(async () => {
    const mine = ++generation.current;
    setPhase('loading');
    setScene(null);
    try {
      const next = await requestTask();
      if (mine !== generation.current) return;
      if (!next) {
        setTask(null);
        setPhase('empty');
        return;
      }
      setTask(next);
      const loaded = await loadSolutionScene(next.solutionId);
      if (mine !== generation.current) return;
      setScene(loaded);
      setPhase('task');
    } catch (e) {
      if (mine !== generation.current) return;
      setError(describe(e));
      setPhase('failed');
    }
  }, []);

  useEffect(() => {
    void loadTask();
    return () => {
      generation.current++;
    };
  }, [loadTask]);

  const busyRef = useRef(false);
  const cast = useCallback(
    async (value: 0 | 1, glitch = false) => {
      if (!task || busyRef.current || phase !== 'task') return;
      busyRef.current = true;
      setBusy(true);
      setError(null);
      try {
        await vote(task.taskId, value, glitch);
        const count = readVoteCount() + 1;
        writeVoteCount(count);
        setVotes(count);
        await loadTask();
      } catch (e) {
        setError(describe(e));
        // A used or expired task cannot take this vote: move on to a fresh one.
        if (e instanceof ApiError && (e.status === 409 || e.status === 403 || e.status === 404)) await loadTask();
      } finally {
        busyRef.current = false;
        setBusy(false);
      }
    },
    [task, phase, loadTask],
  );

  // A layout effect: the keys work from the very commit that enables the buttons (a passive
  // effect runs a moment later, and a key pressed in between was lost).
  useLayoutEffect(() => {
    if (phase !== 'task') return;
    const onKey = (event: KeyboardEvent) => {
      if (event.defaultPrevented || event.altKey || event.ctrlKey || event.metaKey || isTyping(event.target)) return;
      const key = event.key;
      if (key === 'y' || key === 'Y' || key === 'ArrowRight') {
        event.preventDefault();
        void cast(1);
      } else if (key === 'n' || key === 'N' || key === 'ArrowLeft') {
        event.preventDefault();
        void cast(0);
      } else if (key === 'g' || key === 'G') {
        event.preventDefault();
        void cast(0, true);
      }
    };
    window.addEventListener('keydown', onKey);
    return () => window.removeEventListener('keydown', onKey);
  }, [phase, cast]);

  const canVote = phase === 'task' && !busy;

  return (
    <section className="page rate-page" aria-labelledby="rate-question">
      <h1 id="rate-question">{RATE_QUESTION}</h1>
      <p className="vote-count">Your votes: {votes}</p>
      {error ? (
        <p className="error" role="alert">
          {error}
        </p>
      ) : null}
      {phase === 'empty' ? (
        <div className="empty-state">
          <p className="empty-title">Nothing left to rate</p>
          <p>
            You have seen every animation that still needs votes. Come back later, browse the <Link to="/">gallery</Link>, or evolve new
            motions in the <Link to="/studio">studio</Link>.
          </p>
          <button type="button" onClick={() => void loadTask()}>
            Check again
          </button>
        </div>
      ) : (
        <>
          <ClipPlayer scene={scene} label="Animation to rate" placeholder={phase === 'failed' ? 'Could not load the animation.' : 'Loading…'} />
          {/* Hidden (not removed) until the animation is on screen: nobody rates what they have not seen. */}
          <div className="vote-buttons" style={phase === 'task' ? undefined : { visibility: 'hidden' }}>
            <button type="button" className="vote vote-no" onClick={() => void cast(0)} disabled={!canVote} aria-keyshortcuts="N ArrowLeft">
              No
            </button>
            <button type="button" className="vote vote-yes" onClick={() => void cast(1)} disabled={!canVote} aria-keyshortcuts="Y ArrowRight">
              Yes
            </button>
            <button
              type="button"
              className="vote vote-glitch"
              onClick={() => void cast(0, true)}
              disabled={!canVote}
              aria-keyshortcuts="G"
              aria-label="Glitch: No, and flag a physics exploit"
              title="The motion exploits the physics (flying, jittering through the ground): counts as No and flags it"
            >
              Glitch
            </button>
          </div>
          <p className="hint">
            Keys: <kbd>Y</kbd> or <kbd>→</kbd> for Yes, <kbd>N</kbd> or <kbd>←</kbd> for No, <kbd>G</kbd> for a physics glitch (flying, jittering
            through the ground).
            {phase === 'loading' ? <span className="sr-only"> Loading the next animation.</span> : null}
          </p>
          {phase === 'failed' ? (
            <button
              type="button"
              onClick={() => {
                setError(null);
                void loadTask();
              }}
            >
              Try again
            </button>
          ) : null}
        </>
      )}
    </section>
  );
}
