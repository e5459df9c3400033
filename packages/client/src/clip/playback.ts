/**
 * The clock of a looping clip: real time scaled by the speed, wrapped at the
 * clip's duration. Pure, so tests step it frame by frame without timers.
 */
export const SPEEDS = [0.25, 0.5, 1, 2] as const;

/** The longest step a clock takes at once (s): a tab that was hidden resumes where it was, not seconds later. */
export const LONGEST_STEP_S = 0.1;

/** The frame shown at `time` s into a clip: held at the last frame past its end. */
export const frameAt = (time: number, frameCount: number, fps: number): number =>
  frameCount === 0 ? 0 : Math.min(frameCount - 1, Math.max(0, Math.floor(time * fps + 1e-9)));

export class Playback {
  time = 0;
  speed = 1;
  playing: boolean;

  constructor(
    readonly frameCount: number,
    readonly fps: number,
    playing = true,
  ) {
    this.playing = playing && frameCount > 1;
  }

  get duration(): number {
    return this.frameCount / this.fps;
  }

  get frame(): number {
    return frameAt(this.time, this.frameCount, this.fps);
  }

  /** Moves the clock by `seconds` of real time (when playing); loops at the end. */
  advance(seconds: number): void {
    if (!this.playing || this.frameCount < 2 || !(seconds > 0)) return;
    this.time += seconds * this.speed;
    if (this.time >= this.duration) this.time %= this.duration;
  }

  seek(frame: number): void {
    const f = Math.max(0, Math.min(this.frameCount - 1, Math.round(frame)));
    this.time = f / this.fps;
  }
}

/**
 * One clock for clips compared side by side (a pair task): a single time
 * for every player that shares it, so both show the same instant of their
 * motion in the same animation frame, and loop together. It advances once
 * per animation frame, on the first player's call for that frame (the
 * ticker hands every player the same timestamp); the others read the time
 * it set. It loops at the longest clip's end: a shorter clip holds its last
 * pose until both start again together (clips of one skeleton usually last
 * the same episode).
 */
export class SharedClock {
  time = 0;
  private stamp: number | undefined;
  private running: boolean;

  constructor(
    /** Seconds: the longest clip's. */
    readonly duration: number,
    playing = true,
  ) {
    this.running = playing;
  }

  get playing(): boolean {
    return this.running;
  }

  /** Pausing forgets the last frame's timestamp: resuming continues from the paused instant, not from the time away. */
  set playing(on: boolean) {
    this.running = on;
    this.stamp = undefined;
  }

  /** The time (s) at the animation frame of timestamp `now` (ms), advancing on the first call for a new `now`. */
  at(now: number): number {
    if (now !== this.stamp) {
      if (this.stamp !== undefined && this.running && this.duration > 0) this.time = (this.time + Math.min(LONGEST_STEP_S, Math.max(0, now - this.stamp) / 1000)) % this.duration;
      this.stamp = now;
    }
    return this.time;
  }
}
