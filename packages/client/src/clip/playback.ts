/**
 * The clock of a looping clip: real time scaled by the speed, wrapped at the
 * clip's duration. Pure, so tests step it frame by frame without timers.
 */
export const SPEEDS = [0.25, 0.5, 1, 2] as const;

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
    if (this.frameCount === 0) return 0;
    return Math.min(this.frameCount - 1, Math.max(0, Math.floor(this.time * this.fps + 1e-9)));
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
