import { describe, expect, it } from 'vitest';
import { skeletonSpecSchema } from '@crowdanim/core-src/skeleton/spec.js';
import { walkerV1 } from '@crowdanim/core-src/skeleton/walker.js';
import { checkDoc, checksAt } from './checks';
import {
  addBody,
  addJoint,
  deleteBody,
  deleteJoint,
  moveBody,
  renameBody,
  resizeBody,
  rotateBody,
  setBodyMaterial,
  setBodyShape,
  setFoot,
  setJoint,
  setPelvis,
  setPelvisMinHeight,
} from './commands';
import { disconnectedBodies, docFromSpec, EditError, EMPTY_DOC, findBody, findJoint, linkedTwin, specOfDoc, type EditorDoc } from './doc';
import { snap } from './geometry';
import { canRedo, canUndo, endGesture, HISTORY_LIMIT, record, redo, startHistory, undo } from './history';
import { linkBody, mirrorChain, unlinkBody } from './mirror';
import { suggestFeet, suggestPelvisMinHeight } from './suggest';

/** A torso and one thigh hanging from it at the hip. */
function torsoAndThigh(): EditorDoc {
  let doc = addBody(EMPTY_DOC, 'box', { x: -0.15, y: 0.9 }, { x: 0.15, y: 1.5 }).doc;
  doc = renameBody(doc, 'box_1', 'torso');
  doc = addBody(doc, 'capsule', { x: -0.05, y: 0.4 }, { x: 0.05, y: 1.0 }).doc;
  doc = renameBody(doc, 'capsule_1', 'thigh');
  return addJoint(doc, 'torso', 'thigh', { x: 0, y: 0.95 }).doc;
}

describe('snapping', () => {
  it('rounds to the 0.1 m grid without binary noise', () => {
    expect(snap(0.2999)).toBe(0.3);
    expect(snap(0.1 + 0.2)).toBe(0.3);
    expect(snap(-0.04)).toBe(0);
    expect(Object.is(snap(-0.04), -0)).toBe(false);
    expect(snap(1.26, 0.05)).toBe(1.25);
  });
});

describe('bodies', () => {
  it('drags out a box and a capsule along the longer side; the first body is the pelvis', () => {
    const box = addBody(EMPTY_DOC, 'box', { x: 0.2, y: 1 }, { x: -0.2, y: 0.5 });
    const body = findBody(box.doc, box.name)!;
    expect(body).toMatchObject({ shape: 'box', width: 0.4, height: 0.5, position: { x: 0, y: 0.75 }, angle: 0 });
    expect(box.doc.pelvis).toBe('box_1');
    const lying = addBody(box.doc, 'capsule', { x: 0, y: 0 }, { x: 0.6, y: 0.1 });
    expect(findBody(lying.doc, lying.name)).toMatchObject({ shape: 'capsule', radius: 0.05, length: 0.5, angle: 1.570796 });
    expect(lying.doc.pelvis).toBe('box_1');
    expect(() => addBody(EMPTY_DOC, 'box', { x: 0, y: 0 }, { x: 0.01, y: 1 })).toThrow(EditError);
  });

  it('moves a body with everything hanging below it, and the joint it hangs from', () => {
    const doc = torsoAndThigh();
    const moved = moveBody(doc, 'torso', 0.5, 0.1);
    expect(findBody(moved, 'torso')!.position).toEqual({ x: 0.5, y: 1.3 });
    expect(findBody(moved, 'thigh')!.position).toEqual({ x: 0.5, y: 0.8 });
    expect(moved.joints[0]!.anchor).toEqual({ x: 0.5, y: 1.05 });
    const thighOnly = moveBody(doc, 'thigh', 0.1, 0);
    expect(findBody(thighOnly, 'torso')!.position).toEqual({ x: 0, y: 1.2 });
    expect(thighOnly.joints[0]!.anchor).toEqual({ x: 0.1, y: 0.95 });
    expect(doc.joints[0]!.anchor).toEqual({ x: 0, y: 0.95 }); // the old doc is unchanged
  });

  it('rotates, resizes, changes shape and material', () => {
    let doc = torsoAndThigh();
    doc = rotateBody(doc, 'thigh', 0.3);
    expect(findBody(doc, 'thigh')!.angle).toBe(0.3);
    doc = resizeBody(doc, 'thigh', { radius: 0.07, length: 0.3 });
    expect(findBody(doc, 'thigh')).toMatchObject({ radius: 0.07, length: 0.3 });
    expect(() => resizeBody(doc, 'thigh', { width: 1, height: 1 })).toThrow(/capsule/);
    expect(() => resizeBody(doc, 'thigh', { radius: 0, length: 1 })).toThrow(/greater than 0/);
    doc = setBodyShape(doc, 'thigh', 'box');
    expect(findBody(doc, 'thigh')).toMatchObject({ shape: 'box', width: 0.14, height: 0.44 });
    doc = setBodyMaterial(doc, 'thigh', { density: 300, friction: 1.5 });
    expect(findBody(doc, 'thigh')).toMatchObject({ density: 300, friction: 1.5 });
    expect(() => setBodyMaterial(doc, 'thigh', { density: -1 })).toThrow(/density/);
    expect(() => setBodyMaterial(doc, 'thigh', { friction: 11 })).toThrow(/friction/);
  });

  it('renames a body everywhere it is named, and refuses bad or taken names', () => {
    let doc = setFoot(torsoAndThigh(), 'thigh', true);
    doc = renameBody(doc, 'thigh', 'leg');
    expect(doc.joints[0]).toMatchObject({ parent: 'torso', child: 'leg' });
    expect(doc.feet).toEqual(['leg']);
    doc = renameBody(doc, 'torso', 'trunk');
    expect(doc.pelvis).toBe('trunk');
    expect(() => renameBody(doc, 'leg', 'Leg')).toThrow(/lower-case/);
    expect(() => renameBody(doc, 'leg', 'trunk')).toThrow(/taken/);
  });

  it('deletes a body with its joints; what hung from it is marked unconnected', () => {
    let doc = torsoAndThigh();
    doc = addBody(doc, 'capsule', { x: -0.05, y: 0 }, { x: 0.05, y: 0.5 }).doc;
    doc = addJoint(doc, 'thigh', 'capsule_1', { x: 0, y: 0.45 }).doc;
    const gone = deleteBody(doc, 'thigh');
    expect(gone.bodies.map((b) => b.name)).toEqual(['torso', 'capsule_1']);
    expect(gone.joints).toEqual([]);
    expect([...disconnectedBodies(gone)]).toEqual(['capsule_1']);
    expect(checksAt(checkDoc(gone), 'body', 'capsule_1')[0]!.message).toMatch(/not connected to the pelvis/);
    expect(deleteBody(gone, 'torso').pelvis).toBe('capsule_1');
  });
});

describe('joints', () => {
  it('places a joint only where both bodies are', () => {
    const doc = torsoAndThigh();
    expect(() => addJoint(deleteJoint(doc, doc.joints[0]!.name), 'torso', 'thigh', { x: 0, y: 1.3 })).toThrow(/on both bodies/);
  });

  it('hangs the body farther from the pelvis from the nearer one, whichever way the drag went', () => {
    let doc = torsoAndThigh();
    doc = addBody(doc, 'capsule', { x: -0.05, y: 0 }, { x: 0.05, y: 0.5 }).doc;
    const { doc: joined, name } = addJoint(doc, 'capsule_1', 'thigh', { x: 0, y: 0.45 });
    expect(findJoint(joined, name)).toMatchObject({ parent: 'thigh', child: 'capsule_1' });
    expect(() => addJoint(joined, 'thigh', 'capsule_1', { x: 0, y: 0.45 })).toThrow(/already hangs/);
    expect(() => addJoint(joined, 'torso', 'torso', { x: 0, y: 1 })).toThrow(/one body to another/);
  });

  it('edits limits and torque, and refuses limits the wrong way round', () => {
    const doc = torsoAndThigh();
    const name = doc.joints[0]!.name;
    const edited = setJoint(doc, name, { lowerAngle: -0.5, upperAngle: 1.2, maxTorque: 150 });
    expect(findJoint(edited, name)).toMatchObject({ lowerAngle: -0.5, upperAngle: 1.2, maxTorque: 150 });
    expect(() => setJoint(doc, name, { lowerAngle: 1.5, upperAngle: 1 })).toThrow(/lower limit/);
    expect(() => setJoint(doc, name, { upperAngle: 4 })).toThrow(/π/);
    expect(() => setJoint(doc, name, { maxTorque: 0 })).toThrow(/torque/);
  });

  it('chooses the pelvis, feet and fall height', () => {
    let doc = torsoAndThigh();
    expect(() => setPelvis(doc, 'thigh')).toThrow(/hangs from a joint/);
    doc = setFoot(doc, 'thigh', true);
    expect(doc.feet).toEqual(['thigh']);
    expect(setFoot(doc, 'thigh', false).feet).toEqual([]);
    expect(setPelvisMinHeight(doc, 0.75).pelvisMinHeight).toBe(0.75);
    expect(() => setPelvisMinHeight(doc, -1)).toThrow(EditError);
  });
});

describe('mirroring', () => {
  it('adds the other side of a chain, named and linked, and edits both together', () => {
    let doc = torsoAndThigh();
    doc = addBody(doc, 'capsule', { x: -0.05, y: 0 }, { x: 0.05, y: 0.5 }).doc;
    doc = renameBody(doc, 'capsule_1', 'shin');
    doc = addJoint(doc, 'thigh', 'shin', { x: 0, y: 0.45 }).doc;
    doc = setFoot(doc, 'shin', true);
    const { doc: mirrored, twinRoot } = mirrorChain(doc, 'thigh');
    expect(twinRoot).toBe('thigh_right');
    expect(mirrored.bodies.map((b) => b.name)).toEqual(['torso', 'thigh_left', 'shin_left', 'thigh_right', 'shin_right']);
    expect(mirrored.joints.map((j) => `${j.parent}>${j.child}`)).toEqual(['torso>thigh_left', 'thigh_left>shin_left', 'torso>thigh_right', 'thigh_right>shin_right']);
    expect(mirrored.feet).toEqual(['shin_left', 'shin_right']);
    expect(linkedTwin(mirrored, 'shin_right')).toBe('shin_left');
    expect(checkDoc(mirrored).checks).toEqual([]);

    const bent = setJoint(mirrored, mirrored.joints[1]!.name, { lowerAngle: -2 });
    expect(bent.joints[3]!.lowerAngle).toBe(-2);
    const resized = resizeBody(bent, 'shin_right', { radius: 0.04, length: 0.45 });
    expect(findBody(resized, 'shin_left')).toMatchObject({ radius: 0.04, length: 0.45 });

    const unlinked = unlinkBody(resized, 'shin_left');
    const apart = resizeBody(unlinked, 'shin_left', { radius: 0.03, length: 0.45 });
    expect(findBody(apart, 'shin_right')).toMatchObject({ radius: 0.04 });
    const relinked = linkBody(apart, 'shin_left');
    expect(findBody(relinked, 'shin_right')).toMatchObject({ radius: 0.03 });
    expect(() => mirrorChain(mirrored, 'thigh_left')).toThrow(/already has its other side/);
    expect(() => mirrorChain(mirrored, 'torso')).toThrow(/pelvis/);
  });

  it('names a new body so that it can get its other side too', () => {
    let doc = torsoAndThigh();
    doc = renameBody(doc, 'thigh', 'capsule_1');
    doc = mirrorChain(doc, 'capsule_1').doc;
    const { doc: more, name } = addBody(doc, 'capsule', { x: -0.05, y: 0.4 }, { x: 0.05, y: 1 });
    expect(name).toBe('capsule_2');
    const joined = addJoint(more, 'torso', name, { x: 0, y: 0.95 }).doc;
    expect(mirrorChain(joined, name).twinRoot).toBe('capsule_2_right');
  });

  it('links twins by name when a skeleton is loaded, and keeps its spec exactly', () => {
    const doc = docFromSpec(walkerV1);
    expect(doc.links).toEqual([
      ['thigh_left', 'thigh_right'],
      ['shin_left', 'shin_right'],
    ]);
    expect(skeletonSpecSchema.parse(specOfDoc(doc))).toEqual(skeletonSpecSchema.parse(walkerV1));
    expect(deleteBody(doc, 'thigh_left').bodies.map((b) => b.name)).toEqual(['torso', 'shin_left', 'shin_right']);
  });
});

describe('checks', () => {
  it("places core's errors at the body or joint they name", () => {
    let doc = torsoAndThigh();
    doc = { ...doc, joints: doc.joints.map((j) => ({ ...j, anchor: { x: 2, y: 2 } })) };
    const result = checkDoc(doc);
    expect(result.spec).toBeUndefined();
    expect(checksAt(result, 'joint', doc.joints[0]!.name)[0]!.message).toMatch(/outside both/);
    const sunk = moveBody(torsoAndThigh(), 'torso', 0, -1);
    expect(checksAt(checkDoc(sunk), 'body', 'thigh')[0]!.message).toMatch(/below the ground/);
    expect(checkDoc(EMPTY_DOC).checks[0]!.message).toMatch(/draw a body/);
  });

  it('suggests the lowest bodies as feet and a fall height from the standing pose', () => {
    const doc = docFromSpec(walkerV1);
    expect(suggestFeet(doc)).toEqual(['shin_left', 'shin_right']);
    expect(suggestPelvisMinHeight(doc)).toBe(0.7);
  });
});

describe('undo and redo', () => {
  it('steps back and forth over every edit, a drag being one step', () => {
    let h = startHistory(EMPTY_DOC);
    h = record(h, addBody(h.present, 'box', { x: 0, y: 0 }, { x: 0.3, y: 0.3 }).doc);
    for (let i = 1; i <= 5; i++) h = record(h, moveBody(h.present, 'box_1', 0.1, 0), 'drag-1');
    h = endGesture(h);
    h = record(h, moveBody(h.present, 'box_1', 0, 0.1), 'drag-1');
    expect(h.past).toHaveLength(3);
    expect(findBody(h.present, 'box_1')!.position).toEqual({ x: 0.65, y: 0.25 });
    h = undo(h);
    expect(findBody(h.present, 'box_1')!.position).toEqual({ x: 0.65, y: 0.15 });
    h = undo(h);
    expect(findBody(h.present, 'box_1')!.position).toEqual({ x: 0.15, y: 0.15 });
    h = undo(h);
    expect(h.present).toBe(EMPTY_DOC);
    expect(canUndo(h)).toBe(false);
    h = redo(redo(h));
    expect(findBody(h.present, 'box_1')!.position).toEqual({ x: 0.65, y: 0.15 });
    h = record(h, deleteBody(h.present, 'box_1'));
    expect(canRedo(h)).toBe(false);
    expect(record(h, h.present)).toBe(h);
  });

  it(`keeps the last ${HISTORY_LIMIT} steps`, () => {
    let h = startHistory(addBody(EMPTY_DOC, 'box', { x: 0, y: 0 }, { x: 0.3, y: 0.3 }).doc);
    for (let i = 0; i < HISTORY_LIMIT + 20; i++) h = record(h, moveBody(h.present, 'box_1', 0.01, 0));
    expect(h.past).toHaveLength(HISTORY_LIMIT);
    for (let i = 0; i < HISTORY_LIMIT; i++) h = undo(h);
    expect(findBody(h.present, 'box_1')!.position.x).toBeCloseTo(0.15 + 0.2, 9);
    expect(canUndo(h)).toBe(false);
  });
});
