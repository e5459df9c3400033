import { useCallback, useEffect, useId, useLayoutEffect, useMemo, useRef, useState } from 'react';
import { ApiError, requestTask } from '../api/client';
import type { PairChoice, Task } from '../api/types';
import { ClipPlayer } from '../clip/ClipPlayer';
import type { Scene } from '../clip/scene';
import { describeMotion, motionFacts } from '../clip/summary';
import type { QueuedVote, VoteOutcome } from '../offline/vote-queue';
import { isNetworkFailure } from '../offline/network';
import { voteQueue } from '../offline/votes';
import { Link } from '../router';
import { peekFirstTask, takeFirstTask, type FirstTask } from './first-task';
import { choiceWord, PAIR_QUESTION, pairKeyChoice, pairLayout, useStacked } from './pair';
import { PairClips } from './PairClips';
import { fetchTaskAhead, releasePrefetch, releaseQuietly, stillAnswerable, type Prefetch } from './task-ahead';
import { isPair, loadTaskScenes } from './task-kind';
import type { SwipeVerdict } from './swipe';
import { useSwipe } from './useSwipe';
import { readVoteCount } from './votes';

export const RATE_QUESTION = 'Does this motion look natural and life-like?';

/** How long a swiped vote waits, undoable, before it is sent (a swipe is easily made by mistake). */
export const UNDO_MS = 4000;

/**
 * How long a task is on screen before the next one is fetched ahead (ms).
 * The task ahead holds a lease (a slot of its solution's votes) until it is
 * answered or expires: a visitor who leaves at a glance should not hold two.
 */
export const AHEAD_AFTER_MS = 1500;

/**
 * loading: asking for a task (the last clip, if any, stays on screen: no layout shift);
 * task: votable; held: a swiped vote waits out its undo time; sending: a vote is on its way;
 * offline: votes wait in the queue for the network.
 */
type Phase = 'loading' | 'task' | 'held' | 'sending' | 'offline' | 'empty' | 'failed';

/** A vote as cast, before it is queued: a single task's value (and glitch flag), or a pair task's choice. */
type Answer = { value: 0 | 1; glitch: boolean } | { choice: PairChoice };

interface Held {
  answer: Answer;
  /** How the rater saw the answer ("Yes", "Top"): the undo status says it in their words. */
  word: string;
  until: number;
}

function describe(error: unknown): string {
  if (error instanceof ApiError) return error.summary;
  return error instanceof Error ? error.message : String(error);
}

const isTyping = (target: EventTarget | null) =>
  target instanceof HTMLElement && (target.isContentEditable || ['INPUT', 'TEXTAREA', 'SELECT'].includes(target.tagName));

const answerWord = (value: 0 | 1, glitch: boolean) => (glitch ? 'Glitch' : value === 1 ? 'Yes' : 'No');

/** What the page says when a queued vote settles other than by being counted. */
function settledNotice(outcome: VoteOutcome): string | null {
  if (outcome.kind === 'expired') {
    return 'A vote you cast while offline could not count: the animation was yours to rate for a limited time, and that time ran out before the network came back.';
  }
  if (outcome.kind === 'rejected') return `A vote could not count: ${outcome.message}`;
  return null;
}

/**
 * One task at a time: the server assigns a task (POST /api/tasks?pairs=1).
 * On a single animation the rater answers Yes or No (buttons; Y / N / → /
 * ←; or a swipe, right for Yes, left for No, undoable for a few seconds) or
 * flags a physics glitch (a No with the flag; G). On a pair (two clips of
 * one skeleton on one clock) the rater picks the more natural one or can't
 * tell (buttons; ← L / → R / C, or ↑ T / ↓ B when stacked; or a swipe toward
 * the chosen clip, undoable the same way). The next task follows. Votes go
 * through the offline queue, so one cast without a network is sent, once,
 * when it returns. Imports core's clip entry point and zod-free skeleton
 * data only.
 */
export function RatePage() {
  // The early request's answer when it is already here: the first render shows the clip, with no effect and second render first.
  const [first] = useState(peekFirstTask);
  const [phase, setPhase] = useState<Phase>(first?.kind ?? 'loading');
  const [task, setTask] = useState<Task | null>(first?.kind === 'task' ? first.task : null);
  /** The task's scenes: one, or a pair's two (left first); empty before the first has loaded. */
  const [scenes, setScenes] = useState<Scene[]>(first?.kind === 'task' ? first.scenes : []);
  const [error, setError] = useState<string | null>(null);
  const [notice, setNotice] = useState<string | null>(null);
  const [votes, setVotes] = useState(readVoteCount);
  const [held, setHeld] = useState<Held | null>(null);
  const [waiting, setWaiting] = useState(0);
  const generation = useRef(0);
  /** The task after the current one, with its clip, fetched while the current one plays. */
  const ahead = useRef<Prefetch | null>(null);
  /** Set once the page is unmounted: a task fetched ahead that arrives later is handed back. */
  const unmounted = useRef(false);
  /** The last task a vote was cast on (sent or queued): the one whose successor `ahead` may hold. */
  const answered = useRef<number | null>(null);
  const summaryId = useId();
  const stacked = useStacked();
  const layout = useMemo(() => pairLayout(stacked), [stacked]);

  const showTask = useCallback(async (mine: number, answer: FirstTask) => {
    if (answer.kind === 'offline') {
      setWaiting((await voteQueue.pending()).length);
      if (mine !== generation.current) return;
      setPhase('offline');
      return;
    }
    if (answer.kind === 'empty') {
      setTask(null);
      setScenes([]);
      setPhase('empty');
      return;
    }
    setTask(answer.task);
    setScenes(answer.scenes);
    setPhase('task');
  }, []);

  const loadTask = useCallback(async () => {
    const mine = ++generation.current;
    setPhase('loading');
    try {
      const early = takeFirstTask();
      let answer: FirstTask;
      /** The task fetched ahead, when it is the one about to be shown (handed back if it is not shown after all). */
      let fromAhead: number | null = null;
      if (early) answer = await early;
      // Queued votes go first: the server would otherwise still count the answered task as open.
      else if ((await voteQueue.flush()) === 'offline') answer = { kind: 'offline' };
      else {
        const taken = ahead.current?.after === answered.current ? ahead.current : null;
        if (taken) ahead.current = null;
        const fetched = taken ? await taken.ready : null;
        if (fetched && stillAnswerable(fetched.task)) {
          answer = { kind: 'task', ...fetched };
          fromAhead = fetched.task.taskId;
        } else {
          // Too little of its lease left: handed back first, or the plain request would give that very task again.
          if (fetched) await releaseQuietly(fetched.task.taskId);
          const next = await requestTask();
          answer = next ? { kind: 'task', task: next, scenes: await loadTaskScenes(next) } : { kind: 'empty' };
        }
      }
      if (mine !== generation.current) {
        // Left meanwhile: hand it back. (A newer load on this page asks plainly and is given this same oldest open task.)
        if (fromAhead !== null && unmounted.current) void releaseQuietly(fromAhead);
        return;
      }
      await showTask(mine, answer);
    } catch (e) {
      if (mine !== generation.current) return;
      // No answer at all: the network, not the server; wait for it to come back.
      if (isNetworkFailure(e)) {
        setPhase('offline');
        return;
      }
      setError(describe(e));
      setPhase('failed');
    }
  }, [showTask]);

  useEffect(() => {
    // Shown from the first render already: take it, so a later load asks the server again.
    if (!(first && takeFirstTask())) void loadTask();
    void voteQueue.pending().then((left) => setWaiting(left.length));
    // The counter itself (a ref object, not a DOM node): a load still under way when the page goes sees it moved.
    const loads = generation;
    return () => {
      loads.current++;
    };
  }, [loadTask, first]);

  // Votes settle here or in the background (the network came back on another page): keep the count and say what did not count.
  useEffect(
    () =>
      voteQueue.onSettled((_: QueuedVote, outcome: VoteOutcome) => {
        setVotes(readVoteCount());
        void voteQueue.pending().then((left) => setWaiting(left.length));
        const text = settledNotice(outcome);
        if (text) setError(text);
      }),
    [],
  );

  // Once a task has been watched for a moment, the next one and its clip are fetched (once per task).
  useEffect(() => {
    if (phase !== 'task' || !task || ahead.current?.after === task.taskId) return;
    const timer = window.setTimeout(() => {
      ahead.current = fetchTaskAhead(task.taskId);
    }, AHEAD_AFTER_MS);
    return () => window.clearTimeout(timer);
  }, [phase, task]);

  // Leaving the page (another page of the app, or closing the tab) hands the task fetched ahead back, unseen.
  useEffect(() => {
    const leave = () => {
      const left = ahead.current;
      ahead.current = null;
      if (left) releasePrefetch(left);
    };
    window.addEventListener('pagehide', leave);
    unmounted.current = false;
    return () => {
      unmounted.current = true;
      window.removeEventListener('pagehide', leave);
      leave();
    };
  }, []);

  // Offline: the browser's "online" is the moment to send the queue and ask for a task again.
  useEffect(() => {
    if (phase !== 'offline') return;
    const retry = () => void loadTask();
    window.addEventListener('online', retry);
    return () => window.removeEventListener('online', retry);
  }, [phase, loadTask]);

  const busyRef = useRef(false);
  const commit = useCallback(
    async (answer: Answer) => {
      if (!task || busyRef.current) return;
      busyRef.current = true;
      setPhase('sending');
      setError(null);
      setNotice(null);
      try {
        answered.current = task.taskId;
        await voteQueue.add({ taskId: task.taskId, ...answer, castAt: new Date().toISOString() });
        await loadTask();
      } finally {
        busyRef.current = false;
      }
    },
    [task, loadTask],
  );

  /** A vote on the task on screen: at once, or (swiped) held for its undo time. The answer must be of the task's kind. */
  const cast = useCallback(
    (answer: Answer, swiped = false) => {
      if (phase !== 'task' || !task || isPair(task) !== ('choice' in answer)) return;
      if (!swiped) {
        void commit(answer);
        return;
      }
      const word = 'choice' in answer ? choiceWord(answer.choice, layout) : answerWord(answer.value, answer.glitch);
      setHeld({ answer, word, until: Date.now() + UNDO_MS });
      setPhase('held');
    },
    [phase, task, commit, layout],
  );

  // A held vote is sent when its undo time is over.
  useEffect(() => {
    if (!held) return;
    const timer = window.setTimeout(() => {
      setHeld(null);
      void commit(held.answer);
    }, Math.max(0, held.until - Date.now()));
    return () => window.clearTimeout(timer);
  }, [held, commit]);

  const undo = useCallback(() => {
    if (!held) return;
    setHeld(null);
    setPhase('task');
    setNotice('Vote undone: answer again when you are ready.');
  }, [held]);

  const pair = task !== null && isPair(task);
  // A pair's swipe goes toward the chosen clip: right or left side by side, down or up when stacked ('yes' is the positive direction).
  const onSwipe = useCallback(
    (verdict: SwipeVerdict) => cast(pair ? { choice: verdict === 'yes' ? 'right' : 'left' } : { value: verdict === 'yes' ? 1 : 0, glitch: false }, true),
    [cast, pair],
  );
  const swipe = useSwipe(onSwipe, phase === 'task', pair && stacked ? 'y' : 'x');

  // A layout effect: the keys work from the very commit that enables the buttons (a passive
  // effect runs a moment later, and a key pressed in between was lost).
  useLayoutEffect(() => {
    if (phase !== 'task' && phase !== 'held') return;
    const onKey = (event: KeyboardEvent) => {
      if (event.defaultPrevented || event.altKey || event.ctrlKey || event.metaKey || isTyping(event.target)) return;
      const key = event.key;
      if (phase === 'held') {
        if (key === 'u' || key === 'U') {
          event.preventDefault();
          undo();
        }
        return;
      }
      let answer: Answer | null = null;
      if (pair) {
        const choice = pairKeyChoice(key, layout);
        if (choice) answer = { choice };
      } else if (key === 'y' || key === 'Y' || key === 'ArrowRight') answer = { value: 1, glitch: false };
      else if (key === 'n' || key === 'N' || key === 'ArrowLeft') answer = { value: 0, glitch: false };
      else if (key === 'g' || key === 'G') answer = { value: 0, glitch: true };
      if (answer) {
        event.preventDefault();
        cast(answer);
      }
    };
    window.addEventListener('keydown', onKey);
    return () => window.removeEventListener('keydown', onKey);
  }, [phase, cast, undo, pair, layout]);

  const canVote = phase === 'task';
  const shown = phase === 'task' || phase === 'held' || (scenes.length > 0 && (phase === 'loading' || phase === 'sending'));
  const summaries = useMemo(() => scenes.map((s) => describeMotion(motionFacts(s))), [scenes]);
  const summary = summaries[0] ?? null;
  const lean = swipe.progress;
  // The stage leans with a swipe: sideways (and tilted) for a single clip, along the pair's axis toward the chosen clip.
  const leanStyle =
    lean === 0
      ? undefined
      : { transform: pair ? `translate${stacked ? 'Y' : 'X'}(${(lean * 16).toFixed(1)}px)` : `translateX(${(lean * 24).toFixed(1)}px) rotate(${(lean * 2).toFixed(2)}deg)` };
  const placeholder = phase === 'failed' ? 'Could not load the animation.' : phase === 'offline' ? 'Waiting for the network…' : 'Loading…';
  const castChoice = (choice: PairChoice) => cast({ choice });

  return (
    <section className={`page rate-page${pair ? ' rate-pair' : ''}`} aria-labelledby="rate-question">
      <h1 id="rate-question">{pair ? PAIR_QUESTION : RATE_QUESTION}</h1>
      <p className="vote-count">
        Your votes: {votes}
        {waiting > 0 ? <span className="vote-waiting"> ({waiting} waiting for the network)</span> : null}
      </p>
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
          <div
            className={`rate-stage${phase === 'task' ? '' : ' rate-stage-waiting'}`}
            style={leanStyle}
            data-swipe={lean > 0 ? (pair ? 'right' : 'yes') : lean < 0 ? (pair ? 'left' : 'no') : undefined}
            data-solution-id={task && !pair && (phase === 'task' || phase === 'held') ? task.solutionId : undefined}
            data-left-solution-id={task && pair && (phase === 'task' || phase === 'held') ? task.left : undefined}
            data-right-solution-id={task && pair && (phase === 'task' || phase === 'held') ? task.right : undefined}
            {...swipe.handlers}
          >
            {pair ? null : (
              <p className="rate-character" aria-label="Character">
                {scenes[0] && shown ? scenes[0].character : ' '}
              </p>
            )}
            {pair ? (
              <PairClips scenes={scenes} layout={layout} summaries={summaries} ids={[`${summaryId}l`, `${summaryId}r`]} shown={shown} lean={lean} placeholder={placeholder} />
            ) : (
              <ClipPlayer scene={scenes[0] ?? null} label="Animation to rate" describedBy={summary ? summaryId : undefined} placeholder={placeholder} />
            )}
            {lean !== 0 && !pair ? (
              <span className={`swipe-badge swipe-badge-${lean > 0 ? 'yes' : 'no'}`} style={{ opacity: Math.abs(lean) }} aria-hidden="true">
                {lean > 0 ? 'Yes' : 'No'}
              </span>
            ) : null}
          </div>
          <p className="hint swipe-hint">
            {pair
              ? `Swipe toward the more natural one (${stacked ? 'up or down' : 'left or right'}); a swiped vote can be undone for a few seconds.`
              : 'Swipe the animation right for Yes, left for No; a swiped vote can be undone for a few seconds.'}
          </p>
          {pair ? null : (
            <p id={summaryId} className="motion-summary">
              {summary && shown ? summary : ' '}
            </p>
          )}
          {/* Hidden (not removed) until the animation is on screen: nobody rates what they have not seen; the space stays reserved. */}
          {pair ? (
            // In the order of the clips: the left (top) one's button first, "can't tell" between them.
            <div className="vote-buttons vote-buttons-pair" style={shown ? undefined : { visibility: 'hidden' }}>
              <button type="button" className="vote vote-side" onClick={() => castChoice('left')} disabled={!canVote} aria-keyshortcuts={layout.keys.left}>
                {layout.left}
              </button>
              <button type="button" className="vote vote-tie" onClick={() => castChoice('tie')} disabled={!canVote} aria-keyshortcuts={layout.keys.tie}>
                Can&apos;t tell
              </button>
              <button type="button" className="vote vote-side" onClick={() => castChoice('right')} disabled={!canVote} aria-keyshortcuts={layout.keys.right}>
                {layout.right}
              </button>
            </div>
          ) : (
            <div className="vote-buttons" style={shown ? undefined : { visibility: 'hidden' }}>
              <button type="button" className="vote vote-no" onClick={() => cast({ value: 0, glitch: false })} disabled={!canVote} aria-keyshortcuts="N ArrowLeft">
                No
              </button>
              <button type="button" className="vote vote-yes" onClick={() => cast({ value: 1, glitch: false })} disabled={!canVote} aria-keyshortcuts="Y ArrowRight">
                Yes
              </button>
              <button
                type="button"
                className="vote vote-glitch"
                onClick={() => cast({ value: 0, glitch: true })}
                disabled={!canVote}
                aria-keyshortcuts="G"
                aria-label="Glitch: No, and flag a physics exploit"
                title="The motion exploits the physics (flying, jittering through the ground): counts as No and flags it"
              >
                Glitch
              </button>
            </div>
          )}
          <div className="rate-status">
            <p role="status" className="rate-status-text">
              {held
                ? `You answered ${held.word}. It is sent in a few seconds unless you undo it.`
                : phase === 'offline'
                  ? waiting > 0
                    ? 'No connection: your vote is saved on this device and is sent when the network is back.'
                    : 'No connection: the next animation loads when the network is back.'
                  : phase === 'loading' || phase === 'sending'
                    ? 'Loading the next animation…'
                    : (notice ?? '')}
            </p>
            {held ? (
              <button type="button" className="undo" onClick={undo} aria-keyshortcuts="U">
                Undo
              </button>
            ) : null}
            {phase === 'offline' || phase === 'failed' ? (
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
          </div>
          {error ? (
            <p className="error" role="alert">
              {error}
            </p>
          ) : null}
          <p className="hint keys-hint">
            {pair ? (
              <>
                Keys: {stacked ? <kbd>↑</kbd> : <kbd>←</kbd>} or <kbd>{stacked ? 'T' : 'L'}</kbd> for {layout.left}, {stacked ? <kbd>↓</kbd> : <kbd>→</kbd>} or{' '}
                <kbd>{stacked ? 'B' : 'R'}</kbd> for {layout.right}, <kbd>C</kbd> when you can&apos;t tell, <kbd>U</kbd> to undo a swiped vote.
              </>
            ) : (
              <>
                Keys: <kbd>Y</kbd> or <kbd>→</kbd> for Yes, <kbd>N</kbd> or <kbd>←</kbd> for No, <kbd>G</kbd> for a physics glitch (flying, jittering
                through the ground), <kbd>U</kbd> to undo a swiped vote.
              </>
            )}
          </p>
        </>
      )}
    </section>
  );
}
