/**
 * A hidden judge for `--judge` (experiments only) that watches the body's
 * carriage and its contact with the ground, not the legs' rhythm. It is
 * written from the literature on what makes locomotion look physically
 * right, with the literature's constants, not fitted to this project's gaits.
 *
 * - Pozzo, Berthoz & Lefort (1990), "Head stabilization during various
 *   locomotor tasks in humans": walking people hold the head (and with it the
 *   trunk) steady in space, pitching a few degrees at under about 1 rad/s. So:
 *   a steady torso (low angular speed) that stays upright (a small lean).
 * - Saunders, Inman & Eberhart (1953), the determinants of gait, and
 *   Orendurff et al. (2004): the body's centre rises and falls by only 2–5 cm
 *   a step on legs of about a metre, the stance knee nearly straight. So: the
 *   pelvis near its standing height (no crouch), bobbing by a few percent of
 *   the leg length, neither gliding flat nor bouncing.
 * - Kovar, Schreiner & Gleicher (2002), footskate: viewers notice a planted
 *   foot that slides. So: a foot on the ground barely moves along it.
 * - Only the feet meet the ground: a knee, a hand, a tail or the torso on it
 *   is a fall or a crawl (contacts, from the bodies' outlines).
 * - It must go somewhere (moving, from 0.3 m/s up to 0.7 m/s): the carriage
 *   counts in proportion, so a character standing still scores near 0.
 *
 * Lenient: it ignores the legs' phase and rhythm (a steady, upright hop or
 * a shuffle passes) and how fast the limbs swing.
 * The critic is never shown it.
 */
import type { JudgeClip } from '../default-judge.js';

type Body = { name: string; angle?: number; position: { x: number; y: number } } & (
  | { shape: 'box'; width: number; height: number }
  | { shape: 'capsule'; radius: number; length: number }
);

interface BalanceSkeleton {
  bodies: Body[];
  pelvis: string;
  feet?: string[];
}

/** A body is on the ground when its lowest point is this close to it (m); the physics keeps resting bodies about 1 cm up. */
const CONTACT = 0.02;
/** A foot is planted (not skimming the ground in its swing) when its lowest point is this close, now and a frame before. */
const PLANTED = 0.012;
const clamp01 = (x: number) => (x < 0 ? 0 : x > 1 ? 1 : x);

/** A point of a body, in the body's own frame (m). */
type Local = { x: number; y: number };

const toWorld = (body: Body, x: number, y: number, angle: number, p: Local) => {
  const theta = (body.angle ?? 0) + angle;
  const c = Math.cos(theta);
  const s = Math.sin(theta);
  return { x: x + c * p.x - s * p.y, y: y + s * p.x + c * p.y };
};

/** The body's lowest point in a frame, in its own frame: a box's lowest corner, or the bottom of a capsule's lower end circle. */
function lowestLocal(body: Body, angle: number): Local {
  const theta = (body.angle ?? 0) + angle;
  const c = Math.cos(theta);
  const s = Math.sin(theta);
  if (body.shape === 'box') {
    let best: Local = { x: 0, y: 0 };
    let lowestY = Infinity;
    for (const [px, py] of [
      [-1, -1],
      [1, -1],
      [1, 1],
      [-1, 1],
    ] as const) {
      const p = { x: (px * body.width) / 2, y: (py * body.height) / 2 };
      const wy = s * p.x + c * p.y;
      if (wy < lowestY) {
        lowestY = wy;
        best = p;
      }
    }
    return best;
  }
  const half = body.length / 2;
  const end = c * half < c * -half ? half : -half;
  // The world's downward direction in the body's frame is (-sin θ, -cos θ).
  return { x: -s * body.radius, y: end - c * body.radius };
}

export function judge(clip: JudgeClip, skeleton: BalanceSkeleton): number {
  const frames = clip.frames;
  const fps = clip.fps;
  if (frames.length < 3) return 0.05;
  const index = new Map(clip.bodyNames.map((name, i) => [name, i]));
  const pelvis = index.get(skeleton.pelvis) ?? 0;
  const spec = new Map(skeleton.bodies.map((b) => [b.name, b]));
  const standing = spec.get(skeleton.pelvis)?.position.y ?? 1;
  const n = frames.length;

  let spin = 0;
  let lean = 0;
  let height = 0;
  const heights: number[] = [];
  for (let f = 0; f < n; f++) {
    lean += Math.abs(frames[f]![pelvis]![2]);
    height += frames[f]![pelvis]![1];
    heights.push(frames[f]![pelvis]![1]);
    if (f > 0) spin += Math.abs(frames[f]![pelvis]![2] - frames[f - 1]![pelvis]![2]) * fps;
  }
  spin /= Math.max(1, n - 1);
  lean /= n;
  height /= n;
  const mid = heights.reduce((s, h) => s + h, 0) / n;
  const bob = Math.sqrt(heights.reduce((s, h) => s + (h - mid) * (h - mid), 0) / n);

  const steadyHead = Math.exp(-spin / 1.0);
  const upright = clamp01(1 - lean / 0.35);
  const tall = clamp01((height / standing - 0.75) / 0.2);
  // About 3% of the standing height; a factor of 2.5 either way scores half.
  const bobError = Math.log(Math.max(bob, 1e-4) / (0.03 * standing));
  const bobbing = Math.exp(-(bobError * bobError) / (2 * 0.55 * 0.55));

  const feet = new Set(skeleton.feet ?? []);
  let contactFrames = 0;
  let skate = 0;
  let planted = 0;
  for (const [name, b] of index) {
    const body = spec.get(name);
    if (!body) continue;
    for (let f = 0; f < n; f++) {
      const [x, y, angle] = frames[f]![b]!;
      const local = lowestLocal(body, angle);
      const point = toWorld(body, x, y, angle, local);
      const down = point.y <= CONTACT;
      if (down && !feet.has(name)) contactFrames++;
      if (point.y <= PLANTED && feet.has(name) && f > 0) {
        // Where the same material point of the foot was a frame earlier: a foot that rolls over its sole
        // moves its contact point but not that material point; one that slides moves both.
        const [px, py, pa] = frames[f - 1]![b]!;
        const before = toWorld(body, px, py, pa, local);
        if (before.y <= PLANTED) {
          skate += Math.abs(point.x - before.x) * fps;
          planted++;
        }
      }
    }
  }
  const offFeet = contactFrames / n;
  const grounded = Math.exp(-offFeet / 0.05);
  const noSkate = planted === 0 ? 0.5 : Math.exp(-skate / planted / 0.3);

  const seconds = (n - 1) / fps;
  const speed = (frames.at(-1)![pelvis]![0] - frames[0]![pelvis]![0]) / seconds;
  const moves = clamp01((speed - 0.3) / 0.4);

  // The carriage counts only in motion: a character that stands still is not walking, however well it stands.
  const carriage = (1.6 * steadyHead + 1.4 * upright + 1.4 * tall + 0.8 * bobbing + 2 * grounded + 0.8 * noSkate) / 8;
  const z = -4 + 6 * moves * carriage;
  return 1 / (1 + Math.exp(-2 * z));
}
