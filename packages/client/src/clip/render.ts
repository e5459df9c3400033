import type { GroundPiece } from '@crowdanim/core/schema';
import { groundHeightAt } from '@crowdanim/core-src/scenario/ground-height.js';
import type { Scene } from './scene';
import { pieceHeightAt, piecesInView, pushArrow, pushesShownAt } from './world';

const COLOURS = {
  sky: '#eef4fa',
  ground: '#d9cfbd',
  groundLine: '#6b5d48',
  mark: '#6b5d48',
  body: { left: '#9bbbe0', centre: '#1f3a5f', right: '#2f6da3' },
  outline: '#0f2035',
  push: '#d9480f',
};

/**
 * What drawScene uses of a 2D context: a page canvas's
 * (CanvasRenderingContext2D) or an OffscreenCanvas's (the export worker
 * draws with the same code, src/export).
 */
export type Draw2D = CanvasState &
  CanvasTransform &
  CanvasCompositing &
  CanvasFillStrokeStyles &
  CanvasRect &
  CanvasDrawPath &
  CanvasPath &
  CanvasPathDrawingStyles &
  CanvasText &
  CanvasTextDrawingStyles;

/** How a frame is drawn beyond its scene and frame (the exports' options; the players use the defaults). */
export interface DrawOptions {
  /** 'sky' (the default) fills the sky; 'transparent' leaves the canvas as it is there (clear it first). */
  background?: 'sky' | 'transparent';
  /**
   * Earlier frames whose poses are drawn faded behind the frame's own
   * (onion skin), oldest first: the oldest faintest (trailAlpha). The
   * camera stays the frame's own.
   */
  trail?: readonly number[];
}

/** The opacity of the k-th of n trail poses, oldest (k = 0) faintest: (k + 1) / (n + 1) * 0.5. */
export const trailAlpha = (k: number, n: number): number => (0.5 * (k + 1)) / (n + 1);

/**
 * How a drawn frame maps the world to the canvas, and what it showed: a
 * world point (x, y) is at canvas (originX + x * scale, originY - y * scale)
 * in CSS pixels.
 */
export interface FrameView {
  originX: number;
  originY: number;
  scale: number;
  /** Ground pieces drawn (0 for the plain flat ground of a clip without a world). */
  groundDrawn: number;
  /** Push arrows drawn. */
  pushesShown: number;
}

/**
 * Draws frame `frame` of a scene on a 2D context whose drawing area is
 * width × height CSS pixels (the caller applies the device pixel ratio).
 * World: metres, y up; the camera follows the pelvis. A clip without a world
 * gets the flat ground (top at y = 0) as always; one with a world gets its
 * ground pieces, the camera's height following the ground the character is
 * on (world.ts, cameraBase), and an arrow at each pushed body for
 * PUSH_SHOW_S after the push.
 */
export function drawScene(ctx: Draw2D, width: number, height: number, scene: Scene, frame: number, options: DrawOptions = {}): FrameView {
  const frames = scene.clip.frames;
  const index = Math.max(0, Math.min(frame, frames.length - 1));
  const poses = frames[index];
  const world = scene.world;
  const groundY = Math.round(height * 0.8);
  const scale = Math.max(4, Math.min((groundY - 8) / scene.viewHeight, width / 2.5));
  const cameraX = poses?.[scene.pelvis]?.[0] ?? 0;
  const base = world?.base[index] ?? 0;
  const toX = (x: number) => width / 2 + (x - cameraX) * scale;
  const toY = (y: number) => groundY - (y - base) * scale;
  const left = cameraX - width / 2 / scale;
  const right = cameraX + width / 2 / scale;
  const surface = world ? (x: number) => groundHeightAt(world.ground, x) : () => 0;

  if (options.background !== 'transparent') {
    ctx.fillStyle = COLOURS.sky;
    ctx.fillRect(0, 0, width, height);
  }
  let groundDrawn = 0;
  if (world) groundDrawn = drawGround(ctx, world.ground.pieces, left, right, base - (height - groundY) / scale - 0.1, toX, toY);
  else {
    ctx.fillStyle = COLOURS.ground;
    ctx.fillRect(0, groundY, width, height - groundY);
    ctx.strokeStyle = COLOURS.groundLine;
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.moveTo(0, groundY);
    ctx.lineTo(width, groundY);
    ctx.stroke();
  }

  // Distance marks every metre, on the ground's top (labels thinned out when zoomed far out).
  const labelEvery = scale >= 40 ? 1 : scale >= 12 ? 5 : 10;
  ctx.lineWidth = 1;
  ctx.strokeStyle = COLOURS.groundLine;
  ctx.fillStyle = COLOURS.mark;
  ctx.font = `${Math.max(9, Math.min(12, Math.round(height / 18)))}px system-ui, sans-serif`;
  ctx.textAlign = 'center';
  ctx.textBaseline = 'top';
  for (let m = Math.ceil(left); m <= Math.floor(right); m++) {
    const x = Math.round(toX(m)) + 0.5;
    const y = world ? toY(surface(m)) : groundY;
    const major = m % labelEvery === 0;
    ctx.beginPath();
    ctx.moveTo(x, y);
    ctx.lineTo(x, y + (major ? 8 : 4));
    ctx.stroke();
    if (major && y + 10 < height) ctx.fillText(`${m} m`, x, y + 10);
  }

  const view: FrameView = { originX: toX(0), originY: toY(0), scale, groundDrawn, pushesShown: 0 };
  if (!poses) return view;
  const trail = options.trail ?? [];
  trail.forEach((f, k) => {
    const ghost = frames[Math.max(0, Math.min(f, frames.length - 1))];
    if (!ghost) return;
    ctx.save();
    ctx.globalAlpha = trailAlpha(k, trail.length);
    drawCharacter(ctx, scene, ghost, toX, toY, scale);
    ctx.restore();
  });
  drawCharacter(ctx, scene, poses, toX, toY, scale);

  if (world && world.pushes.length > 0) view.pushesShown = drawPushes(ctx, scene, poses, index / scene.clip.fps, toX, toY, scale);
  return view;
}

/** The character in one pose: every body, the far side first. */
function drawCharacter(
  ctx: Draw2D,
  scene: Scene,
  poses: readonly (readonly [number, number, number])[],
  toX: (x: number) => number,
  toY: (y: number) => number,
  scale: number,
): void {
  ctx.lineWidth = 1;
  ctx.strokeStyle = COLOURS.outline;
  for (const b of scene.paintOrder) {
    const pose = poses[b];
    const body = scene.bodies[b];
    if (!pose || !body) continue;
    const [x, y, angle] = pose;
    ctx.save();
    ctx.translate(toX(x), toY(y));
    // Canvas y points down, so a counter-clockwise world angle is a negative canvas rotation.
    ctx.rotate(-(body.spawnAngle + angle));
    const w = body.width * scale;
    const h = body.height * scale;
    ctx.fillStyle = COLOURS.body[body.side];
    ctx.beginPath();
    if (body.shape === 'capsule') roundedRect(ctx, -w / 2, -h / 2, w, h, body.radius * scale);
    else ctx.rect(-w / 2, -h / 2, w, h);
    ctx.fill();
    ctx.stroke();
    ctx.restore();
  }
}

/**
 * Fills the ground pieces in view, each the polygon (x0, bottom), (x1,
 * bottom), (x1, y1), (x0, y0), in one path (no seams between neighbours),
 * then strokes their tops joined into one line (risers and pit walls are
 * the joins). Pieces reaching far outside the view are cut at its edges,
 * and a bottom above the view's bottom (`floor`) is taken down to it: a
 * piece is 1 m thick, and a tall step seen from below would otherwise
 * float in the sky. Returns how many pieces it drew.
 */
export function drawGround(
  ctx: Draw2D,
  pieces: readonly GroundPiece[],
  left: number,
  right: number,
  floor: number,
  toX: (x: number) => number,
  toY: (y: number) => number,
): number {
  const [first, end] = piecesInView(pieces, left, right);
  if (first >= end) return 0;
  const cut = (piece: GroundPiece) => {
    const xa = Math.max(piece.x0, left - 1);
    const xb = Math.min(piece.x1, right + 1);
    return { xa, xb, ya: pieceHeightAt(piece, xa), yb: pieceHeightAt(piece, xb) };
  };
  ctx.fillStyle = COLOURS.ground;
  ctx.beginPath();
  for (let i = first; i < end; i++) {
    const piece = pieces[i]!;
    const { xa, xb, ya, yb } = cut(piece);
    const bottom = Math.min(piece.bottom, floor);
    ctx.moveTo(toX(xa), toY(bottom));
    ctx.lineTo(toX(xb), toY(bottom));
    ctx.lineTo(toX(xb), toY(yb));
    ctx.lineTo(toX(xa), toY(ya));
    ctx.closePath();
  }
  ctx.fill();
  ctx.strokeStyle = COLOURS.groundLine;
  ctx.lineWidth = 2;
  ctx.beginPath();
  for (let i = first; i < end; i++) {
    const { xa, xb, ya, yb } = cut(pieces[i]!);
    if (i === first) ctx.moveTo(toX(xa), toY(ya));
    else ctx.lineTo(toX(xa), toY(ya));
    ctx.lineTo(toX(xb), toY(yb));
  }
  ctx.stroke();
  return end - first;
}

/** An arrow at each body pushed within the last PUSH_SHOW_S, fading as it ages; returns how many it drew. */
function drawPushes(
  ctx: Draw2D,
  scene: Scene,
  poses: readonly (readonly [number, number, number])[],
  time: number,
  toX: (x: number) => number,
  toY: (y: number) => number,
  scale: number,
): number {
  let drawn = 0;
  for (const { push, age } of pushesShownAt(scene.world!.pushes, time)) {
    const pose = poses[push.body];
    const body = scene.bodies[push.body];
    if (!pose || !body) continue;
    const arrow = pushArrow(push.x, push.y, pose[0], pose[1], Math.min(body.width, body.height) / 2);
    if (!arrow) continue;
    const x0 = toX(arrow.tailX);
    const y0 = toY(arrow.tailY);
    const x1 = toX(arrow.tipX);
    const y1 = toY(arrow.tipY);
    const head = Math.max(6, Math.min(14, 0.12 * scale));
    const angle = Math.atan2(y1 - y0, x1 - x0);
    ctx.save();
    ctx.globalAlpha = 1 - 0.6 * age;
    ctx.strokeStyle = COLOURS.push;
    ctx.fillStyle = COLOURS.push;
    ctx.lineWidth = Math.max(2, Math.min(5, 0.03 * scale));
    ctx.lineCap = 'round';
    ctx.beginPath();
    ctx.moveTo(x0, y0);
    ctx.lineTo(x1 - Math.cos(angle) * head * 0.8, y1 - Math.sin(angle) * head * 0.8);
    ctx.stroke();
    ctx.beginPath();
    ctx.moveTo(x1, y1);
    ctx.lineTo(x1 - Math.cos(angle - 0.45) * head, y1 - Math.sin(angle - 0.45) * head);
    ctx.lineTo(x1 - Math.cos(angle + 0.45) * head, y1 - Math.sin(angle + 0.45) * head);
    ctx.closePath();
    ctx.fill();
    ctx.restore();
    drawn++;
  }
  return drawn;
}

/**
 * Writes what a drawn frame shows onto the canvas's data attributes, for
 * tests and tools that cannot read pixels back: `data-terrain` (the clip's
 * terrain, "flat" without a world), `data-ground-pieces` (the pieces the
 * clip carries, 0 without a world), `data-ground-drawn` (pieces drawn in
 * this frame), `data-pushes-shown` (arrows drawn) and `data-world-view`
 * ("originX originY scale": world (x, y) is at canvas CSS pixel
 * (originX + x * scale, originY - y * scale)).
 */
export function markCanvas(canvas: HTMLCanvasElement, scene: Scene, view: FrameView): void {
  const data = canvas.dataset;
  // Written only when they change: an attribute write, even of the same value, makes the page recompute style, and this runs every frame.
  const set = (key: 'terrain' | 'groundPieces' | 'groundDrawn' | 'pushesShown' | 'worldView', value: string) => {
    if (data[key] !== value) data[key] = value;
  };
  set('terrain', scene.world?.terrain ?? 'flat');
  set('groundPieces', String(scene.world?.ground.pieces.length ?? 0));
  set('groundDrawn', String(view.groundDrawn));
  set('pushesShown', String(view.pushesShown));
  set('worldView', `${view.originX.toFixed(2)} ${view.originY.toFixed(2)} ${view.scale.toFixed(4)}`);
}

function roundedRect(ctx: Draw2D, x: number, y: number, w: number, h: number, r: number): void {
  const radius = Math.min(r, w / 2, h / 2);
  ctx.moveTo(x + radius, y);
  ctx.arcTo(x + w, y, x + w, y + h, radius);
  ctx.arcTo(x + w, y + h, x, y + h, radius);
  ctx.arcTo(x, y + h, x, y, radius);
  ctx.arcTo(x, y, x + w, y, radius);
  ctx.closePath();
}

/**
 * Sizes a canvas's backing store to a CSS size and the device pixel ratio
 * and sets the transform. Callers pass the size they track (a
 * ResizeObserver), so drawing a frame never forces a layout.
 */
export function fitCanvas(canvas: HTMLCanvasElement, width: number, height: number): CanvasRenderingContext2D | null {
  const dpr = Math.min(2, (typeof window !== 'undefined' && window.devicePixelRatio) || 1);
  const w = Math.max(1, Math.round(width * dpr));
  const h = Math.max(1, Math.round(height * dpr));
  if (canvas.width !== w) canvas.width = w;
  if (canvas.height !== h) canvas.height = h;
  const ctx = canvas.getContext('2d');
  ctx?.setTransform(dpr, 0, 0, dpr, 0, 0);
  return ctx;
}

/** Tracks an element's CSS box size (ResizeObserver; measured once at the start). */
export function observeSize(element: HTMLElement, fallback: { width: number; height: number }, onChange: (size: { width: number; height: number }) => void): () => void {
  const rect = element.getBoundingClientRect();
  onChange({ width: Math.round(rect.width) || fallback.width, height: Math.round(rect.height) || fallback.height });
  if (typeof ResizeObserver === 'undefined') return () => undefined;
  const observer = new ResizeObserver((entries) => {
    const box = entries[entries.length - 1]?.contentRect;
    if (box && box.width > 0 && box.height > 0) onChange({ width: Math.round(box.width), height: Math.round(box.height) });
  });
  observer.observe(element);
  return () => observer.disconnect();
}
