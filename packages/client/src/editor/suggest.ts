import type { EditorDoc } from './doc';
import { findBody } from './doc';
import { bottomOf, roundTo } from './geometry';

/** Bodies whose lowest point is within this much (m) of the lowest body's count as standing on the ground. */
export const FOOT_TOLERANCE_M = 0.03;
/**
 * The suggested fall height as a share of the pelvis's standing height: the
 * built-ins' ratio (walker-v1's 0.8 m of a 1.29 m pelvis is 0.62).
 */
export const FALL_HEIGHT_SHARE = 0.6;

/** The lowest bodies: those the standing pose puts on the ground. */
export function suggestFeet(doc: EditorDoc): string[] {
  if (doc.bodies.length === 0) return [];
  const bottoms = doc.bodies.map((b) => bottomOf(b));
  const lowest = Math.min(...bottoms);
  return doc.bodies.filter((_, i) => bottoms[i]! <= lowest + FOOT_TOLERANCE_M).map((b) => b.name).slice(0, 8);
}

/** A fall height from the standing pose: FALL_HEIGHT_SHARE of the pelvis centre's height above the feet, to 5 cm. */
export function suggestPelvisMinHeight(doc: EditorDoc): number | undefined {
  const pelvis = findBody(doc, doc.pelvis);
  if (!pelvis) return undefined;
  const ground = Math.min(...doc.bodies.map((b) => bottomOf(b)));
  const height = pelvis.position.y - ground;
  return roundTo(Math.max(0, Math.round((height * FALL_HEIGHT_SHARE) / 0.05) * 0.05), 3);
}

/**
 * How far (m) the standing pose must be lifted for its lowest point to be
 * 1 cm above the ground (negative: lowered), as the built-ins spawn.
 */
export function liftToGround(doc: EditorDoc): number {
  if (doc.bodies.length === 0) return 0;
  return roundTo(0.01 - Math.min(...doc.bodies.map((b) => bottomOf(b))));
}
