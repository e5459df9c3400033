import { clipFrameSvg } from '@crowdanim/core/export';
import { decodeClip, parseExperimentConfig, skeletonSpecOf } from '@crowdanim/core/sim';
import { Resvg } from '@resvg/resvg-js';
import type { SolutionService } from './solutions.js';

/** Poster size: the Open Graph image size, so a shared link's preview is sharp. */
export const POSTER = { width: 1200, height: 630 } as const;

/** A solution's poster image: one frame of its stored clip (core's SVG) rendered to PNG by resvg. */
export class PosterService {
  private readonly cache = new Map<number, Buffer>();

  constructor(private readonly solutions: SolutionService) {}

  async png(id: number): Promise<Buffer> {
    const cached = this.cache.get(id);
    if (cached) return cached;
    const detail = await this.solutions.get(id);
    const clip = decodeClip(new Uint8Array(await this.solutions.clip(id)));
    const svg = clipFrameSvg(clip, skeletonSpecOf(parseExperimentConfig(detail.config)), POSTER);
    const png = new Resvg(svg, { fitTo: { mode: 'original' }, font: { loadSystemFonts: false } }).render().asPng();
    // A stored solution never changes; a few hundred posters are a few MB.
    if (this.cache.size >= 256) this.cache.delete(this.cache.keys().next().value!);
    this.cache.set(id, png);
    return png;
  }
}
