import { buildGround, scenarioSchema, schedulePushes, terrainSchema, type Ground, type SkeletonSpec } from '@crowdanim/core/schema';
import { pieceHeightAt, piecesInView } from '../clip/world';

/**
 * The studio's terrain preview: a scenario's ground (core's buildGround,
 * geometry only, no simulation) with the character at its spawn pose and
 * the pushes on a time line, as the user edits, before any run.
 */

/** A push as the preview marks it: when, which way, how hard (N·s), on which body. */
export interface PreviewPush {
  time: number;
  x: number;
  y: number;
  body: string;
}

export interface Preview {
  ground: Ground;
  spec: SkeletonSpec | null;
  pushes: PreviewPush[];
  seconds: number;
}

export type PreviewResult = { ok: true; preview: Preview } | { ok: false; reason: string };

/**
 * The preview of a scenario's config input (scenario-model's scenarioInput):
 * its ground when its terrain is valid; its pushes (the seeded random ones
 * drawn as core draws them) when the whole scenario is, else its explicit
 * pushes that are.
 */
export function previewOf(input: Record<string, unknown>, spec: SkeletonSpec | null, seconds: number): PreviewResult {
  const terrain = terrainSchema.safeParse(input.terrain ?? { kind: 'flat' });
  if (!terrain.success) return { ok: false, reason: 'The preview shows once the terrain’s fields are valid.' };
  const ground = buildGround(terrain.data);
  let pushes: PreviewPush[] = [];
  const scenario = scenarioSchema.safeParse(input);
  if (scenario.success && spec) {
    try {
      pushes = schedulePushes(scenario.data, spec).map((p) => ({ time: p.time, x: p.x, y: p.y, body: p.bodyName }));
    } catch {
      // A push names a body the skeleton lacks: its field says so; the preview shows the rest.
      pushes = scenario.data.pushes.filter((p) => spec.bodies.some((b) => b.name === p.body)).map((p) => ({ time: p.time, x: p.impulse.x, y: p.impulse.y, body: p.body }));
    }
  }
  return { ok: true, preview: { ground, spec, pushes, seconds } };
}

/** Canvas pixels below the ground for the time line of pushes. */
export const TIMELINE_PX = 22;
const PAD = 4;

/** A body of the spawn pose, in world metres. */
export interface SpawnBody {
  x: number;
  y: number;
  angle: number;
  width: number;
  height: number;
  radius: number;
}

export interface PreviewLayout {
  /** World (x, y) is at canvas (originX + x * scale, originY - y * scale), CSS pixels. */
  originX: number;
  originY: number;
  scale: number;
  /** The metres shown. */
  xMin: number;
  xMax: number;
  /** The ground pieces in view, cut at its edges. */
  pieces: { x0: number; y0: number; x1: number; y1: number; bottom: number }[];
  spawn: SpawnBody[];
  /** The time line, 0 s at x0 to `seconds` at x1 (canvas pixels), at height y. */
  timeline: { x0: number; x1: number; y: number; seconds: number };
  /** Each push on the time line: its place (canvas) and its direction (a unit vector, canvas y down). */
  markers: { x: number; time: number; dx: number; dy: number; body: string }[];
}

/**
 * Where everything goes on a width × height canvas: the metres from 1 m
 * behind the spawn point to 1 m past the terrain's last feature (at least
 * 4 m, at most 40 m), at one scale for x and y (the view is true to shape),
 * high enough for the character and the lowest ground in view.
 */
export function previewLayout(preview: Preview, width: number, height: number): PreviewLayout {
  const { ground, spec, pushes, seconds } = preview;
  const pieces = ground.pieces;
  const lastFeature = pieces.length > 1 ? pieces[pieces.length - 1]!.x0 : 3;
  const xMin = -1;
  const xMax = Math.max(4, Math.min(40, lastFeature + 1));
  const [first, end] = piecesInView(pieces, xMin, xMax);
  const cut = pieces.slice(first, end).map((piece) => {
    const x0 = Math.max(piece.x0, xMin);
    const x1 = Math.min(piece.x1, xMax);
    return { x0, y0: pieceHeightAt(piece, x0), x1, y1: pieceHeightAt(piece, x1), bottom: piece.bottom };
  });
  const spawn: SpawnBody[] = (spec?.bodies ?? []).map((b) =>
    b.shape === 'box'
      ? { x: b.position.x, y: b.position.y, angle: b.angle, width: b.width, height: b.height, radius: 0 }
      : { x: b.position.x, y: b.position.y, angle: b.angle, width: 2 * b.radius, height: b.length + 2 * b.radius, radius: b.radius },
  );
  let low = 0;
  let high = 0;
  for (const piece of cut) {
    low = Math.min(low, piece.y0, piece.y1);
    high = Math.max(high, piece.y0, piece.y1);
  }
  for (const body of spawn) high = Math.max(high, body.y + Math.max(body.width, body.height) / 2);
  const top = high + 0.15;
  const bottom = low - 0.3;
  const areaHeight = Math.max(10, height - TIMELINE_PX - PAD);
  const scale = Math.max(1, Math.min((width - 2 * PAD) / (xMax - xMin), areaHeight / (top - bottom)));
  const originX = PAD - xMin * scale;
  const originY = PAD + top * scale;
  const timeline = { x0: 8, x1: Math.max(9, width - 8), y: height - 7, seconds };
  const markers = pushes.flatMap((push) => {
    const size = Math.hypot(push.x, push.y);
    if (!(size > 0) || !(seconds > 0)) return [];
    const t = Math.max(0, Math.min(1, push.time / seconds));
    return [{ x: timeline.x0 + t * (timeline.x1 - timeline.x0), time: push.time, dx: push.x / size, dy: -push.y / size, body: push.body }];
  });
  return { originX, originY, scale, xMin, xMax, pieces: cut, spawn, timeline, markers };
}
