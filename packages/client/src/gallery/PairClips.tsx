import { useMemo, useRef, useState } from 'react';
import { ClipPlayer } from '../clip/ClipPlayer';
import { SharedClock } from '../clip/playback';
import { prefersReducedMotion } from '../clip/reduced-motion';
import type { Scene } from '../clip/scene';
import type { PairLayout } from './pair';

export interface PairClipsProps {
  /** The pair's two scenes, left (top) first; empty before the first pair has loaded. */
  scenes: Scene[];
  layout: PairLayout;
  /** Each clip's motion in words (its canvas's description), and the ids of their paragraphs. */
  summaries: string[];
  ids: [string, string];
  /** The clips can be looked at (the summaries show only then, like the single task's). */
  shown: boolean;
  /** A swipe's progress, −1 (toward the left / top clip) … 1 (the right / bottom one). */
  lean: number;
  placeholder: string;
}

const SIDES = ['left', 'right'] as const;

/**
 * A pair task's two clips on one clock (SharedClock): the same instant of
 * both motions in the same animation frame, looping together, so the rater
 * compares like with like. Side by side on a wide screen, stacked on an
 * upright phone (styles.css, the STACKED_QUERY rule). Under reduced motion
 * both start paused, with one Play button for the two.
 */
export function PairClips({ scenes, layout, summaries, ids, shown, lean, placeholder }: PairClipsProps) {
  const [reduced] = useState(prefersReducedMotion);
  const [playing, setPlaying] = useState(!reduced);
  // A new pair keeps the play state (as a single player keeps it across clips).
  const playingRef = useRef(playing);
  playingRef.current = playing;
  const clock = useMemo(() => new SharedClock(Math.max(0, ...scenes.map((s) => s.clip.frames.length / s.clip.fps)), playingRef.current), [scenes]);
  const toggle = () => {
    clock.playing = !clock.playing;
    setPlaying(clock.playing);
  };
  return (
    <>
      <div className="pair-clips">
        {SIDES.map((side, i) => (
          <div key={side} className="pair-side">
            <ClipPlayer scene={scenes[i] ?? null} label={`${layout[side]} animation`} describedBy={summaries[i] ? ids[i] : undefined} clock={clock} placeholder={placeholder} />
            {(i === 0 ? lean < 0 : lean > 0) ? (
              <span className="swipe-badge swipe-badge-pick" style={{ opacity: Math.abs(lean) }} aria-hidden="true">
                {layout[side]}
              </span>
            ) : null}
            <p id={ids[i]} className="motion-summary pair-summary">
              {shown ? (summaries[i] ?? ' ') : ' '}
            </p>
          </div>
        ))}
      </div>
      {reduced ? (
        <div className="player-controls">
          <button type="button" onClick={toggle} disabled={scenes.length < 2}>
            {playing ? 'Pause both' : 'Play both'}
          </button>
        </div>
      ) : null}
    </>
  );
}
