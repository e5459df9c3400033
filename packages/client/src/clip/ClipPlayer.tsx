import { useCallback, useEffect, useId, useRef, useState } from 'react';
import { drawScene, fitCanvas, markCanvas, observeSize } from './render';
import { distanceAt, type Scene } from './scene';
import { frameAt, LONGEST_STEP_S, Playback, SPEEDS, type SharedClock } from './playback';
import { prefersReducedMotion } from './reduced-motion';
import { onAnimationFrame } from './ticker';

export interface ClipPlayerProps {
  scene: Scene | null;
  /** The canvas's accessible name. */
  label: string;
  /** Play/Pause, Position and Speed controls. */
  controls?: boolean;
  /** The "t = … s" and "distance … m" read-outs. */
  info?: boolean;
  autoplay?: boolean;
  /** large: the page's width at 2:1; small: a gallery card's, 16:9; fill: the viewport at 16:9, letterboxed (the embed). */
  size?: 'large' | 'small' | 'fill';
  /** Shown instead of the canvas content when there is no scene yet. */
  placeholder?: string;
  /** The id of an element describing the motion in words (the canvas's aria-describedby). */
  describedBy?: string;
  /**
   * A clock shared with other players (a pair task's two clips): this player
   * shows the clock's instant instead of keeping its own, and plays while
   * the clock does (its owner renders the one Play/Pause button and re-renders
   * the players when it toggles).
   */
  clock?: SharedClock;
}

/** The performance mark of the first clip frame drawn on the page (the bench's rate_first_clip_ms reads it). */
export const FIRST_FRAME_MARK = 'crowdanim:first-clip-frame';
let firstFrameMarked = false;

/**
 * Replays a clip at real speed (clip.fps frames per second of wall time,
 * times the speed), looping, on a canvas that follows the pelvis.
 */
export function ClipPlayer({ scene, label, controls = false, info = false, autoplay = true, size = 'large', placeholder, describedBy, clock: shared }: ClipPlayerProps) {
  const canvasRef = useRef<HTMLCanvasElement>(null);
  const clockRef = useRef<Playback | null>(null);
  const drawnRef = useRef(-1);
  const sizeRef = useRef(size === 'small' ? { width: 240, height: 135 } : { width: 640, height: 320 });
  const [frame, setFrame] = useState(0);
  // Reduced motion: paused until the user presses Play (read once: a player does not start moving by itself later).
  const [reduced] = useState(prefersReducedMotion);
  const [playing, setPlaying] = useState(autoplay && !reduced);
  const [speed, setSpeed] = useState(1);
  const tracksFrame = controls || info;
  const id = useId();
  const playingRef = useRef(playing);
  const speedRef = useRef(speed);
  playingRef.current = playing;
  speedRef.current = speed;

  const draw = useCallback(
    (f: number) => {
      const canvas = canvasRef.current;
      if (!canvas || !scene) return;
      const { width, height } = sizeRef.current;
      const ctx = fitCanvas(canvas, width, height);
      if (ctx) markCanvas(canvas, scene, drawScene(ctx, width, height, scene, f));
      canvas.dataset.frame = String(f);
      if (!canvas.dataset.firstFrameMs) {
        canvas.dataset.firstFrameMs = performance.now().toFixed(0);
        if (!firstFrameMarked && typeof performance.mark === 'function') {
          firstFrameMarked = true;
          performance.mark(FIRST_FRAME_MARK);
        }
      }
      drawnRef.current = f;
    },
    [scene],
  );

  // A new scene starts a new clock (keeping the play state and speed); a shared clock's instant is drawn as it is.
  useEffect(() => {
    if (!scene) {
      clockRef.current = null;
      return;
    }
    const { frames, fps } = scene.clip;
    const start = shared ? frameAt(shared.time, frames.length, fps) : 0;
    clockRef.current = shared ? null : new Playback(frames.length, fps, playingRef.current);
    if (clockRef.current) clockRef.current.speed = speedRef.current;
    draw(start);
    if (tracksFrame) setFrame(start);
  }, [scene, draw, tracksFrame, shared]);

  const running = shared ? shared.playing : playing;
  useEffect(() => {
    const clock = clockRef.current;
    if (clock) clock.playing = running && clock.frameCount > 1;
    if (!running || !scene) return;
    let last: number | undefined;
    return onAnimationFrame((now) => {
      let f: number;
      if (shared) f = frameAt(shared.at(now), scene.clip.frames.length, scene.clip.fps);
      else {
        const c = clockRef.current;
        if (!c) return;
        if (last !== undefined) c.advance(Math.min(LONGEST_STEP_S, (now - last) / 1000));
        last = now;
        f = c.frame;
      }
      if (f !== drawnRef.current) {
        draw(f);
        if (tracksFrame) setFrame(f);
      }
    });
  }, [running, scene, draw, tracksFrame, shared]);

  useEffect(() => {
    if (clockRef.current) clockRef.current.speed = speed;
  }, [speed]);

  // Track the canvas's size (layout, rotation of a phone) without measuring it every frame.
  useEffect(() => {
    const canvas = canvasRef.current;
    if (!canvas) return;
    return observeSize(canvas, sizeRef.current, (next) => {
      const old = sizeRef.current;
      if (old.width === next.width && old.height === next.height) return;
      sizeRef.current = next;
      draw(Math.max(0, drawnRef.current));
    });
  }, [draw]);

  const frameCount = scene?.clip.frames.length ?? 0;
  const fps = scene?.clip.fps ?? 30;
  const seconds = frame / fps;
  const distance = scene ? distanceAt(scene, frame) : 0;

  const seek = (f: number) => {
    clockRef.current?.seek(f);
    const shown = clockRef.current?.frame ?? 0;
    draw(shown);
    setFrame(shown);
  };

  return (
    <div className={`player player-${size}`}>
      <div className="player-stage">
        <canvas ref={canvasRef} className="player-canvas" role="img" aria-label={label} aria-describedby={describedBy} data-frame="0" />
        {!scene && placeholder ? <p className="player-placeholder">{placeholder}</p> : null}
      </div>
      {info ? (
        <p className="player-info" aria-live="off">
          <span>t = {seconds.toFixed(1)} s</span>
          <span>distance {distance.toFixed(2)} m</span>
        </p>
      ) : null}
      {reduced && !controls && !shared ? (
        <div className="player-controls">
          <button type="button" onClick={() => setPlaying((p) => !p)} disabled={!scene}>
            {playing ? 'Pause' : 'Play'}
          </button>
        </div>
      ) : null}
      {controls ? (
        <div className="player-controls">
          <button type="button" onClick={() => setPlaying((p) => !p)} disabled={!scene}>
            {playing ? 'Pause' : 'Play'}
          </button>
          <label className="player-position" htmlFor={`${id}-pos`}>
            Position
          </label>
          <input
            id={`${id}-pos`}
            type="range"
            min={0}
            max={Math.max(0, frameCount - 1)}
            step={1}
            value={frame}
            aria-valuetext={`t = ${seconds.toFixed(1)} s`}
            onChange={(e) => seek(Number(e.currentTarget.value))}
            disabled={!scene}
          />
          <label htmlFor={`${id}-speed`}>Speed</label>
          <select id={`${id}-speed`} value={String(speed)} onChange={(e) => setSpeed(Number(e.currentTarget.value))}>
            {SPEEDS.map((s) => (
              <option key={s} value={String(s)}>
                {s}
              </option>
            ))}
          </select>
        </div>
      ) : null}
    </div>
  );
}
