import type { DecodedClip } from '../clip/codec.js';
import { bodyOutline, bodySide as side } from '../skeleton/outline.js';
import type { SkeletonSpec } from '../skeleton/spec.js';
import { checkClipSkeleton } from './hierarchy.js';

export interface FrameSvgOptions {
  /** Pixels (default 1200 × 630, the Open Graph image size). */
  width?: number;
  height?: number;
  /** The frame to draw (default: a third of the way in, where a motion is under way). */
  frame?: number;
}

const COLOURS = { sky: '#eef4fa', ground: '#d9cfbd', groundLine: '#6b5d48', left: '#9bbbe0', centre: '#1f3a5f', right: '#2f6da3', outline: '#0f2035' };

const n = (value: number) => (Math.round(value * 100) / 100).toString();

/**
 * One frame of a clip as an SVG image, drawn as the gallery draws it: sky,
 * the ground (the clip's world, else flat), the character centred on its
 * pelvis. For poster images (the server renders it to PNG).
 */
export function clipFrameSvg(clip: DecodedClip, spec: SkeletonSpec, options: FrameSvgOptions = {}): string {
  checkClipSkeleton(clip, spec);
  const width = options.width ?? 1200;
  const height = options.height ?? 630;
  const frame = Math.min(clip.frames.length - 1, Math.max(0, options.frame ?? Math.floor(clip.frames.length / 3)));
  const pelvis = spec.bodies.findIndex((b) => b.name === spec.pelvis);
  const poses = clip.frames[frame]!;
  const [cx] = poses[pelvis]!;
  const ground = clip.world?.ground ?? [{ x0: -50, y0: 0, x1: 2000, y1: 0, bottom: -1 }];
  // The character standing takes 60% of the height, on the ground under its pelvis at 85%.
  const standing = Math.max(...spec.bodies.map((b) => b.position.y)) + 0.3;
  const scale = (height * 0.6) / standing;
  const under = ground.find((p) => p.x0 <= cx && cx <= p.x1);
  const base = under ? under.y0 + ((under.y1 - under.y0) * (cx - under.x0)) / (under.x1 - under.x0 || 1) : 0;
  const toX = (x: number) => width / 2 + (x - cx) * scale;
  const toY = (y: number) => height * 0.85 - (y - base) * scale;
  const parts: string[] = [`<rect width="${width}" height="${height}" fill="${COLOURS.sky}"/>`];

  const left = cx - width / 2 / scale - 1;
  const right = cx + width / 2 / scale + 1;
  for (const piece of ground) {
    if (piece.x1 < left || piece.x0 > right) continue;
    const x0 = Math.max(piece.x0, left);
    const x1 = Math.min(piece.x1, right);
    const at = (x: number) => piece.y0 + ((piece.y1 - piece.y0) * (x - piece.x0)) / (piece.x1 - piece.x0 || 1);
    const bottom = Math.max(toY(piece.bottom), height);
    parts.push(`<polygon points="${n(toX(x0))},${n(bottom)} ${n(toX(x1))},${n(bottom)} ${n(toX(x1))},${n(toY(at(x1)))} ${n(toX(x0))},${n(toY(at(x0)))}" fill="${COLOURS.ground}"/>`);
    parts.push(`<line x1="${n(toX(x0))}" y1="${n(toY(at(x0)))}" x2="${n(toX(x1))}" y2="${n(toY(at(x1)))}" stroke="${COLOURS.groundLine}" stroke-width="3"/>`);
  }

  const order = spec.bodies.map((b, i) => i).sort((a, b) => ({ left: 0, centre: 1, right: 2 })[side(spec.bodies[a]!.name)] - { left: 0, centre: 1, right: 2 }[side(spec.bodies[b]!.name)]);
  for (const i of order) {
    const body = spec.bodies[i]!;
    const [x, y, angle] = poses[i]!;
    const theta = body.angle + angle;
    const c = Math.cos(theta);
    const s = Math.sin(theta);
    const points = bodyOutline(body)
      .map(([lx, ly]) => `${n(toX(x + c * lx - s * ly))},${n(toY(y + s * lx + c * ly))}`)
      .join(' ');
    parts.push(`<polygon points="${points}" fill="${COLOURS[side(body.name)]}" stroke="${COLOURS.outline}" stroke-width="2" stroke-linejoin="round"/>`);
  }
  return `<svg xmlns="http://www.w3.org/2000/svg" width="${width}" height="${height}" viewBox="0 0 ${width} ${height}">${parts.join('')}</svg>`;
}
