import type { BodySpec, JointSpec } from '@crowdanim/core-src/skeleton/spec.js';
import { useId } from 'react';
import type { CheckResult } from './checks';
import { checksAt } from './checks';
import {
  deleteBody,
  deleteJoint,
  placeBody,
  renameBody,
  renameJoint,
  resizeBody,
  rotateBody,
  setBodyMaterial,
  setBodyShape,
  setFoot,
  setIdentity,
  setJoint,
  setPelvis,
  setPelvisMinHeight,
  setFeet,
  moveBody,
} from './commands';
import { disconnectedBodies, findBody, findJoint, linkedTwin, parentJointOf, sideOf, twinName, type EditorDoc } from './doc';
import { linkBody, mirrorChain, unlinkBody } from './mirror';
import { NumberField } from './NumberField';
import type { Selection } from './selection';
import { liftToGround, suggestFeet, suggestPelvisMinHeight } from './suggest';

export interface EditorPanelProps {
  doc: EditorDoc;
  selection: Selection;
  checks: CheckResult;
  onSelect: (selection: Selection) => void;
  /** Applies an edit; throws the edit's EditError (fields show it). Same gesture key: one undo step. */
  edit: (change: (doc: EditorDoc) => EditorDoc, gesture?: string) => void;
  /** As edit, but shows a refused edit's reason in the editor's message line instead of throwing. */
  tryEdit: (change: (doc: EditorDoc) => EditorDoc) => void;
  onGestureEnd: () => void;
}

const DEG = 180 / Math.PI;

/** The editor's side panel: the selected body or joint, the skeleton's pelvis, feet and fall height, the tree, the checks. */
export function EditorPanel(props: EditorPanelProps) {
  const { doc, selection } = props;
  const body = selection.kind === 'body' ? findBody(doc, selection.name) : undefined;
  const joint = selection.kind === 'joint' ? findJoint(doc, selection.name) : undefined;
  return (
    <div className="editor-panel">
      {body ? <BodyPanel {...props} body={body} /> : null}
      {joint ? <JointPanel {...props} joint={joint} /> : null}
      {!body && !joint ? <p className="hint">Select a body or a joint on the canvas or in the list to edit it.</p> : null}
      <SkeletonPanel {...props} />
      <TreeList {...props} />
      <ChecksList {...props} />
    </div>
  );
}

function Problems({ checks, kind, name }: { checks: CheckResult; kind: 'body' | 'joint'; name: string }) {
  const here = checksAt(checks, kind, name);
  if (here.length === 0) return null;
  return (
    <ul className="editor-problems" aria-label={`Problems with ${name}`}>
      {here.map((c) => (
        <li key={c.path + c.message} className="field-error">
          {c.message}
        </li>
      ))}
    </ul>
  );
}

function NameField({ label, value, onRename }: { label: string; value: string; onRename: (name: string) => void }) {
  const id = useId();
  return (
    <div className="field">
      <label htmlFor={id}>{label}</label>
      <input
        id={id}
        key={value}
        defaultValue={value}
        autoComplete="off"
        spellCheck={false}
        onKeyDown={(e) => {
          if (e.key === 'Enter') e.currentTarget.blur();
        }}
        onBlur={(e) => {
          const next = e.currentTarget.value.trim();
          if (next !== value) onRename(next);
        }}
      />
    </div>
  );
}

function BodyPanel({ doc, body, checks, edit, tryEdit, onSelect, onGestureEnd }: EditorPanelProps & { body: BodySpec }) {
  const name = body.name;
  const gesture = (field: string) => `panel:${name}:${field}`;
  const twin = linkedTwin(doc, name);
  const isFoot = doc.feet.includes(name);
  const footId = useId();
  return (
    <fieldset className="editor-section" aria-label={`Body ${name}`}>
      <legend>Body {name}</legend>
      <Problems checks={checks} kind="body" name={name} />
      <NameField
        label="Name"
        value={name}
        onRename={(next) =>
          tryEdit((d) => {
            const renamed = renameBody(d, name, next);
            onSelect({ kind: 'body', name: next });
            return renamed;
          })
        }
      />
      <div className="field">
        <label htmlFor={`${footId}-shape`}>Shape</label>
        <select id={`${footId}-shape`} value={body.shape} onChange={(e) => tryEdit((d) => setBodyShape(d, name, e.currentTarget.value as 'box' | 'capsule'))}>
          <option value="box">box</option>
          <option value="capsule">capsule</option>
        </select>
      </div>
      <div className="editor-row">
        <NumberField label="x" unit="m" value={body.position.x} onValue={(x) => edit((d) => placeBody(d, name, { x, y: findBody(d, name)!.position.y }), gesture('x'))} onDone={onGestureEnd} />
        <NumberField label="y" unit="m" value={body.position.y} onValue={(y) => edit((d) => placeBody(d, name, { x: findBody(d, name)!.position.x, y }), gesture('y'))} onDone={onGestureEnd} />
        <NumberField label="Angle" unit="°" step={1} value={Math.round(body.angle * DEG * 10) / 10} onValue={(deg) => edit((d) => rotateBody(d, name, deg / DEG), gesture('angle'))} onDone={onGestureEnd} />
      </div>
      {body.shape === 'box' ? (
        <div className="editor-row">
          <NumberField label="Width" unit="m" value={body.width} onValue={(width) => edit((d) => resizeBody(d, name, { width, height: body.height }), gesture('w'))} onDone={onGestureEnd} />
          <NumberField label="Height" unit="m" value={body.height} onValue={(height) => edit((d) => resizeBody(d, name, { width: body.width, height }), gesture('h'))} onDone={onGestureEnd} />
        </div>
      ) : (
        <div className="editor-row">
          <NumberField label="Radius" unit="m" value={body.radius} onValue={(radius) => edit((d) => resizeBody(d, name, { radius, length: body.length }), gesture('r'))} onDone={onGestureEnd} />
          <NumberField label="Length" unit="m" value={body.length} onValue={(length) => edit((d) => resizeBody(d, name, { radius: body.radius, length }), gesture('l'))} onDone={onGestureEnd} />
        </div>
      )}
      <div className="editor-row">
        <NumberField label="Density" unit="kg/m²" step={10} value={body.density} onValue={(density) => edit((d) => setBodyMaterial(d, name, { density }), gesture('density'))} onDone={onGestureEnd} />
        <NumberField label="Friction" step={0.1} value={body.friction} onValue={(friction) => edit((d) => setBodyMaterial(d, name, { friction }), gesture('friction'))} onDone={onGestureEnd} />
      </div>
      <div className="field checkbox-field">
        <input id={footId} type="checkbox" checked={isFoot} onChange={(e) => tryEdit((d) => setFoot(d, name, e.currentTarget.checked))} />
        <label htmlFor={footId}>A foot (may touch the ground)</label>
      </div>
      <div className="toolbar">
        <button type="button" disabled={doc.pelvis === name} onClick={() => tryEdit((d) => setPelvis(d, name))}>
          Make it the pelvis
        </button>
        {twin === undefined && sideOf(name) === undefined ? (
          <button
            type="button"
            onClick={() =>
              tryEdit((d) => {
                const mirrored = mirrorChain(d, name);
                onSelect({ kind: 'body', name: mirrored.twinRoot });
                return mirrored.doc;
              })
            }
          >
            Add the other side
          </button>
        ) : null}
        {twin === undefined && sideOf(name) !== undefined && findBody(doc, twinName(name)) ? (
          <button type="button" onClick={() => tryEdit((d) => linkBody(d, name))}>
            Link with the other side
          </button>
        ) : null}
        {twin === undefined && sideOf(name) !== undefined && !findBody(doc, twinName(name)) && parentJointOf(doc, name) ? (
          <button type="button" onClick={() => tryEdit((d) => mirrorChain(d, name).doc)}>
            Add the other side
          </button>
        ) : null}
        {twin !== undefined ? (
          <button type="button" onClick={() => tryEdit((d) => unlinkBody(d, name))}>
            Unlink from {twin}
          </button>
        ) : null}
        <button
          type="button"
          className="danger"
          onClick={() => {
            tryEdit((d) => deleteBody(d, name));
            onSelect({ kind: 'none' });
          }}
        >
          Delete body{twin ? 's' : ''}
        </button>
      </div>
      {twin !== undefined ? <p className="hint">Linked with {twin}: edits apply to both sides.</p> : null}
    </fieldset>
  );
}

function JointPanel({ doc, joint, checks, edit, tryEdit, onSelect, onGestureEnd }: EditorPanelProps & { joint: JointSpec }) {
  const name = joint.name;
  const gesture = (field: string) => `panel:${name}:${field}`;
  return (
    <fieldset className="editor-section" aria-label={`Joint ${name}`}>
      <legend>Joint {name}</legend>
      <p className="hint">
        {joint.parent} → {joint.child}
      </p>
      <Problems checks={checks} kind="joint" name={name} />
      <NameField
        label="Name"
        value={name}
        onRename={(next) =>
          tryEdit((d) => {
            const renamed = renameJoint(d, name, next);
            onSelect({ kind: 'joint', name: next });
            return renamed;
          })
        }
      />
      <div className="editor-row">
        <NumberField label="Lower limit" unit="rad" value={joint.lowerAngle} onValue={(lowerAngle) => edit((d) => setJoint(d, name, { lowerAngle }), gesture('lower'))} onDone={onGestureEnd} />
        <NumberField label="Upper limit" unit="rad" value={joint.upperAngle} onValue={(upperAngle) => edit((d) => setJoint(d, name, { upperAngle }), gesture('upper'))} onDone={onGestureEnd} />
      </div>
      <div className="editor-row">
        <NumberField label="Max torque" unit="N·m" step={10} value={joint.maxTorque} onValue={(maxTorque) => edit((d) => setJoint(d, name, { maxTorque }), gesture('torque'))} onDone={onGestureEnd} />
        <NumberField label="Anchor x" unit="m" value={joint.anchor.x} onValue={(x) => edit((d) => setJoint(d, name, { anchor: { x, y: joint.anchor.y } }), gesture('ax'))} onDone={onGestureEnd} />
        <NumberField label="Anchor y" unit="m" value={joint.anchor.y} onValue={(y) => edit((d) => setJoint(d, name, { anchor: { x: joint.anchor.x, y } }), gesture('ay'))} onDone={onGestureEnd} />
      </div>
      <div className="toolbar">
        <button
          type="button"
          className="danger"
          onClick={() => {
            tryEdit((d) => deleteJoint(d, name));
            onSelect({ kind: 'none' });
          }}
        >
          Delete joint
        </button>
      </div>
      {doc.joints.length > 0 ? <p className="hint">Drag the two orange handles on the canvas to set the limits.</p> : null}
    </fieldset>
  );
}

function SkeletonPanel({ doc, edit, tryEdit, onGestureEnd }: EditorPanelProps) {
  const id = useId();
  const feet = suggestFeet(doc);
  const height = suggestPelvisMinHeight(doc);
  const lift = liftToGround(doc);
  return (
    <fieldset className="editor-section" aria-label="Skeleton">
      <legend>Skeleton</legend>
      <div className="editor-row">
        <div className="field">
          <label htmlFor={`${id}-id`}>Id</label>
          <input
            id={`${id}-id`}
            key={doc.id}
            defaultValue={doc.id}
            autoComplete="off"
            spellCheck={false}
            onBlur={(e) => {
              const next = e.currentTarget.value.trim();
              if (next !== doc.id) tryEdit((d) => setIdentity(d, { id: next }));
            }}
          />
        </div>
        <div className="field wide">
          <label htmlFor={`${id}-description`}>Description (its name in the gallery)</label>
          <input
            id={`${id}-description`}
            key={`d:${doc.description}`}
            defaultValue={doc.description}
            maxLength={500}
            onBlur={(e) => {
              const next = e.currentTarget.value;
              if (next !== doc.description) tryEdit((d) => setIdentity(d, { description: next }));
            }}
          />
        </div>
      </div>
      <div className="field">
        <label htmlFor={`${id}-pelvis`}>Pelvis</label>
        <select id={`${id}-pelvis`} value={doc.pelvis} onChange={(e) => tryEdit((d) => setPelvis(d, e.currentTarget.value))}>
          {doc.bodies.map((b) => (
            <option key={b.name} value={b.name} disabled={parentJointOf(doc, b.name) !== undefined}>
              {b.name}
            </option>
          ))}
        </select>
      </div>
      <p className="hint">
        Feet: {doc.feet.length > 0 ? doc.feet.join(', ') : 'none'}.{' '}
        {feet.length > 0 && feet.join() !== doc.feet.join() ? (
          <button type="button" className="link-button" onClick={() => tryEdit((d) => setFeet(d, feet))}>
            Use the lowest bodies: {feet.join(', ')}
          </button>
        ) : null}
      </p>
      <NumberField label="Falls below (pelvis height)" unit="m" value={doc.pelvisMinHeight} onValue={(h) => edit((d) => setPelvisMinHeight(d, h), 'panel:fall')} onDone={onGestureEnd} />
      <div className="toolbar">
        {height !== undefined && height !== doc.pelvisMinHeight ? (
          <button type="button" onClick={() => tryEdit((d) => setPelvisMinHeight(d, height))}>
            Suggest a fall height ({height} m)
          </button>
        ) : null}
        {doc.bodies.length > 0 && Math.abs(lift) > 0.0005 ? (
          <button
            type="button"
            onClick={() =>
              tryEdit((d) => {
                // Every root (the pelvis and any unconnected body) moves; what hangs below follows.
                const roots = d.bodies.filter((b) => !parentJointOf(d, b.name)).map((b) => b.name);
                return roots.reduce((acc, root) => moveBody(acc, root, 0, lift), d);
              })
            }
          >
            Stand on the ground
          </button>
        ) : null}
      </div>
    </fieldset>
  );
}

function TreeList({ doc, selection, onSelect }: EditorPanelProps) {
  const disconnected = disconnectedBodies(doc);
  const rows: { name: string; depth: number; joint?: string }[] = [];
  const visit = (name: string, depth: number, joint?: string) => {
    rows.push(joint === undefined ? { name, depth } : { name, depth, joint });
    for (const j of doc.joints.filter((x) => x.parent === name)) visit(j.child, depth + 1, j.name);
  };
  if (findBody(doc, doc.pelvis)) visit(doc.pelvis, 0);
  for (const b of doc.bodies) if (disconnected.has(b.name)) rows.push({ name: b.name, depth: 0 });
  return (
    <section className="editor-section" aria-label="Bodies and joints">
      <h3>Bodies and joints</h3>
      {rows.length === 0 ? <p className="hint">No bodies yet.</p> : null}
      <ul className="editor-tree">
        {rows.map((row) => (
          <li key={row.name} style={{ paddingLeft: `${row.depth * 1.1}rem` }}>
            {row.joint ? (
              <button type="button" className={`link-button${selection.kind === 'joint' && selection.name === row.joint ? ' selected' : ''}`} aria-pressed={selection.kind === 'joint' && selection.name === row.joint} onClick={() => onSelect({ kind: 'joint', name: row.joint! })}>
                {row.joint}
              </button>
            ) : null}
            {row.joint ? ' → ' : ''}
            <button type="button" className={`link-button${selection.kind === 'body' && selection.name === row.name ? ' selected' : ''}`} aria-pressed={selection.kind === 'body' && selection.name === row.name} onClick={() => onSelect({ kind: 'body', name: row.name })}>
              {row.name}
            </button>
            {row.name === doc.pelvis ? <span className="tag"> pelvis</span> : null}
            {doc.feet.includes(row.name) ? <span className="tag"> foot</span> : null}
            {disconnected.has(row.name) && doc.bodies.length > 1 ? <span className="tag problem"> not connected to the pelvis</span> : null}
          </li>
        ))}
      </ul>
    </section>
  );
}

function ChecksList({ checks, onSelect }: EditorPanelProps) {
  if (checks.checks.length === 0) return <p className="editor-ok" role="status">The skeleton passes every check.</p>;
  return (
    <section className="editor-section" aria-label="Checks">
      <h3>To fix before a run</h3>
      <ul className="editor-checks">
        {checks.checks.map((c) => (
          <li key={c.path + c.message}>
            {c.target.kind === 'skeleton' ? (
              <span>{c.path}: </span>
            ) : (
              <button type="button" className="link-button" onClick={() => onSelect(c.target.kind === 'skeleton' ? { kind: 'none' } : { kind: c.target.kind, name: c.target.name })}>
                {c.target.name}
              </button>
            )}{' '}
            <span className="field-error">{c.message}</span>
          </li>
        ))}
      </ul>
    </section>
  );
}
