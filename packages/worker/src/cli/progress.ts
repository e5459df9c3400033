import type { GenerationStats } from '@crowdanim/core/sim';

const BAR_WIDTH = 24;

function duration(seconds: number): string {
  if (!Number.isFinite(seconds)) return '?';
  const s = Math.round(seconds);
  return s >= 3600 ? `${Math.floor(s / 3600)}h${String(Math.floor((s % 3600) / 60)).padStart(2, '0')}m` : s >= 60 ? `${Math.floor(s / 60)}m${String(s % 60).padStart(2, '0')}s` : `${s}s`;
}

/**
 * Progress of a batch: a bar redrawn in place on a terminal, one plain line
 * per generation otherwise (logs, pipes, CI).
 */
export class Progress {
  private readonly started = performance.now();
  private evaluations = 0;

  constructor(
    private readonly stream: NodeJS.WriteStream,
    private readonly totalGenerations: number,
    private readonly firstGeneration: number,
  ) {}

  generation(stats: GenerationStats, evaluationsThisGeneration: number): void {
    this.evaluations += evaluationsThisGeneration;
    const elapsed = (performance.now() - this.started) / 1000;
    const rate = this.evaluations / elapsed;
    const done = stats.generation + 1;
    const eta = ((this.totalGenerations - done) * elapsed) / Math.max(1, done - this.firstGeneration);
    const figures = `best ${stats.best.toFixed(3)}  mean ${stats.mean.toFixed(3)}  ${rate.toFixed(1)} evals/s`;
    if (this.stream.isTTY) {
      const filled = Math.round((done / this.totalGenerations) * BAR_WIDTH);
      const bar = `${'#'.repeat(filled)}${'.'.repeat(BAR_WIDTH - filled)}`;
      this.stream.write(`\r[${bar}] generation ${done}/${this.totalGenerations}  ${figures}  ETA ${duration(eta)}   `);
      if (done === this.totalGenerations) this.stream.write('\n');
    } else {
      this.stream.write(
        `generation ${stats.generation} best ${stats.best} mean ${stats.mean} std ${stats.std} evals_per_s ${rate.toFixed(1)}\n`,
      );
    }
  }

  /** Ends an unfinished bar line before other output. */
  interrupt(): void {
    if (this.stream.isTTY) this.stream.write('\n');
  }
}
