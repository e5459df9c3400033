/**
 * `editor_undo_ms`: what one undo costs the skeleton editor on a 30-body
 * skeleton, as the page does it: the history step, core's checks on the new
 * state (parse and tree walk), the canvas's text alternative, and drawing
 * the stage (on a 2D context that records nothing, so the figure is the
 * editor's JavaScript, not the browser's rasterising). Median, 95th
 * percentile and worst of 200 undos after 200 edits of every kind, once
 * warm (the page's code is compiled after a person's first few edits).
 * Goal: ≤ 16 ms (one frame).
 */
import type { Draw2D } from '../src/clip/render';
import { checkDoc } from '../src/editor/checks';
import { addBody, addJoint, moveBody, resizeBody, rotateBody, setJoint } from '../src/editor/commands';
import { describeDoc, EMPTY_DOC, type EditorDoc } from '../src/editor/doc';
import { drawEditor } from '../src/editor/draw';
import { record, redo, startHistory, undo } from '../src/editor/history';
import { mirrorChain } from '../src/editor/mirror';
import { homeView } from '../src/editor/view';

/** A centipede: a trunk of 6 segments, each with a mirrored leg of thigh and shin (6 + 6 × 2 × 2 = 30 bodies). */
function centipede(): EditorDoc {
  let doc = EMPTY_DOC;
  for (let i = 0; i < 6; i++) {
    const x = i * 0.3;
    doc = addBody(doc, 'box', { x: x - 0.15, y: 0.5 }, { x: x + 0.15, y: 0.7 }).doc;
    if (i > 0) doc = addJoint(doc, `box_${i}`, `box_${i + 1}`, { x: x - 0.15, y: 0.6 }).doc;
    const thigh = addBody(doc, 'capsule', { x: x - 0.04, y: 0.3 }, { x: x + 0.04, y: 0.55 });
    doc = addJoint(thigh.doc, `box_${i + 1}`, thigh.name, { x, y: 0.52 }).doc;
    const shin = addBody(doc, 'capsule', { x: x - 0.03, y: 0.01 }, { x: x + 0.03, y: 0.3 });
    doc = addJoint(shin.doc, thigh.name, shin.name, { x, y: 0.29 }).doc;
    doc = mirrorChain(doc, thigh.name).doc;
  }
  return doc;
}

const noopContext = new Proxy({}, { get: (_, key) => (key === 'canvas' ? undefined : () => undefined), set: () => true }) as unknown as Draw2D;

const doc = centipede();
if (doc.bodies.length !== 30) throw new Error(`the bench skeleton has ${doc.bodies.length} bodies, not 30`);
if (checkDoc(doc).checks.length > 0) throw new Error(`the bench skeleton fails its checks: ${JSON.stringify(checkDoc(doc).checks[0])}`);
const view = homeView(1000, 600);
const selection = { kind: 'none' } as const;
const problems = { bodies: new Set<string>(), joints: new Set<string>() };

let history = startHistory(doc);
for (let i = 0; i < 200; i++) {
  const d = history.present;
  const kind = i % 4;
  const body = d.bodies[i % 30]!;
  const next =
    kind === 0
      ? moveBody(d, body.name, 0.01, 0)
      : kind === 1
        ? rotateBody(d, body.name, 0.01 * i)
        : kind === 2
          ? body.shape === 'box'
            ? resizeBody(d, body.name, { width: body.width + 0.001, height: body.height })
            : resizeBody(d, body.name, { radius: body.radius, length: body.length + 0.001 })
          : setJoint(d, d.joints[i % d.joints.length]!.name, { maxTorque: 50 + i });
  history = record(history, next);
}

// Warm-up: the page's code is compiled after a person's first few edits and undos; so is the bench's.
for (let i = 0; i < 200; i++) history = undo(history);
for (let i = 0; i < 200; i++) history = redo(history);
for (let i = 0; i < 50; i++) {
  checkDoc(history.present);
  describeDoc(history.present);
  drawEditor(noopContext, 1000, 600, view, history.present, { selection, problems });
}

const times: number[] = [];
const parts = { undo: 0, check: 0, describe: 0, draw: 0 };
for (let i = 0; i < 200; i++) {
  const started = performance.now();
  history = undo(history);
  const t1 = performance.now();
  checkDoc(history.present);
  const t2 = performance.now();
  describeDoc(history.present);
  const t3 = performance.now();
  drawEditor(noopContext, 1000, 600, view, history.present, { selection, problems });
  const t4 = performance.now();
  parts.undo += t1 - started;
  parts.check += t2 - t1;
  parts.describe += t3 - t2;
  parts.draw += t4 - t3;
  times.push(t4 - started);
}
if (history.present !== doc) throw new Error('200 undos did not return to the start');
times.sort((a, b) => a - b);
console.log(`where 200 undos went (ms): ${Object.entries(parts).map(([k, v]) => `${k} ${v.toFixed(1)}`).join(', ')}`);
console.log(`editor_undo_ms: ${times[100]!.toFixed(3)} (median of 200 undos on a 30-body skeleton; p95 ${times[190]!.toFixed(3)} ms, worst ${times[199]!.toFixed(3)} ms; goal 16)`);
