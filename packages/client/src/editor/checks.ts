import { formatPath, skeletonSpecSchema, type SkeletonSpec } from '@crowdanim/core-src/skeleton/spec.js';
import { specOfDoc, type EditorDoc } from './doc';
import { bottomOf } from './geometry';

/** A body may start this far (m) into the ground: the physics pushes it out without a jolt. */
export const GROUND_SLACK_M = 0.005;

/** One of core's skeleton checks, placed at the body or joint it names. */
export interface Check {
  /** What it is about: a body, a joint, or the skeleton as a whole (pelvis, feet, id). */
  target: { kind: 'body' | 'joint'; name: string } | { kind: 'skeleton' };
  /** The spec field, e.g. "joints[2].anchor". */
  path: string;
  message: string;
}

export interface CheckResult {
  /** The parsed spec when every check passes. */
  spec?: SkeletonSpec;
  checks: Check[];
}

/**
 * Runs core's SkeletonSpec validation (the one every config, the server and
 * the batch use) on the doc and places each problem at the body or joint
 * its path names, so the editor can show it there.
 */
export function checkDoc(doc: EditorDoc): CheckResult {
  if (doc.bodies.length === 0) return { checks: [{ target: { kind: 'skeleton' }, path: 'bodies', message: 'draw a body to start: drag on the canvas with the box or capsule tool' }] };
  const below = doc.bodies.filter((b) => bottomOf(b) < -GROUND_SLACK_M).map((b): Check => ({
    target: { kind: 'body', name: b.name },
    path: `bodies[${doc.bodies.indexOf(b)}].position`,
    message: `starts ${(-bottomOf(b)).toFixed(2)} m below the ground: move it up (or use "Stand on the ground")`,
  }));
  const parsed = skeletonSpecSchema.safeParse(specOfDoc(doc));
  if (parsed.success) return below.length === 0 ? { spec: parsed.data, checks: [] } : { checks: below };
  const checks = parsed.error.issues.map((issue): Check => {
    const path = issue.path as (string | number)[];
    const [list, index] = path;
    let target: Check['target'] = { kind: 'skeleton' };
    if (list === 'bodies' && typeof index === 'number' && doc.bodies[index]) target = { kind: 'body', name: doc.bodies[index].name };
    if (list === 'joints' && typeof index === 'number' && doc.joints[index]) target = { kind: 'joint', name: doc.joints[index].name };
    if (list === 'feet' && typeof index === 'number' && doc.feet[index] !== undefined) target = { kind: 'skeleton' };
    return { target, path: formatPath(path), message: issue.message };
  });
  return { checks: [...checks, ...below] };
}

/** The checks about one body or joint. */
export function checksAt(result: CheckResult, kind: 'body' | 'joint', name: string): Check[] {
  return result.checks.filter((c) => c.target.kind === kind && c.target.name === name);
}
