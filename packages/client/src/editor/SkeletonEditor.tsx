import { decodeClip } from '@crowdanim/core/clip';
import { builtInSkeletons } from '@crowdanim/core-src/skeleton/registry.js';
import { skeletonTemplates } from '@crowdanim/core-src/skeleton/templates.js';
import type { SkeletonSpec } from '@crowdanim/core-src/skeleton/spec.js';
import { useCallback, useEffect, useId, useMemo, useRef, useState, type ChangeEvent } from 'react';
import { ClipPlayer } from '../clip/ClipPlayer';
import { makeScene, type Scene } from '../clip/scene';
import { downloadBlob } from '../download';
import { readJson, STORAGE_KEYS, writeJson } from '../storage';
import { checkDoc } from './checks';
import { deleteBody, deleteJoint } from './commands';
import { describeDoc, docFromSpec, EditError, EMPTY_DOC, specOfDoc, storedEditorSchema, type EditorDoc } from './doc';
import { fromDropWorkerSchema } from './drop-protocol';
import { EditorCanvas, type Tool } from './EditorCanvas';
import { EditorPanel } from './EditorPanel';
import { canRedo, canUndo, endGesture, record, redo, startHistory, undo, type History } from './history';
import { NOTHING, type Selection } from './selection';

export interface SkeletonEditorProps {
  /** The studio draft's custom skeleton (SkeletonSpec JSON text). */
  specText: string;
  /** Called with the skeleton's JSON after every edit. */
  onSpecText: (text: string) => void;
  /** "Done": back to the studio (the skeleton is already in the draft). */
  onClose: () => void;
}

/** Where a new skeleton can start: an empty canvas, a built-in or a template. */
const STARTS: { id: string; label: string; spec?: SkeletonSpec }[] = [
  { id: '', label: 'Empty canvas' },
  ...Object.values(builtInSkeletons).map((spec) => ({ id: spec.id, label: `${spec.id} (built-in)`, spec })),
  ...Object.values(skeletonTemplates).map((spec) => ({ id: spec.id, label: `${spec.id} (template)`, spec })),
];

const textOf = (doc: EditorDoc) => JSON.stringify(specOfDoc(doc), null, 2);

/** The doc to open with: the stored one when the draft still holds what it wrote, else the draft's skeleton, else an empty canvas. */
/**
 * A doc from SkeletonSpec JSON text, or why not. Only the lists are required
 * here: the drawing opens what it can draw, and core's checks say the rest.
 */
function docFromText(text: string): { doc: EditorDoc } | { error: string } {
  let parsed: unknown;
  try {
    parsed = JSON.parse(text);
  } catch (e) {
    return { error: `not JSON: ${e instanceof Error ? e.message : String(e)}` };
  }
  const spec = parsed as Partial<SkeletonSpec> | null;
  if (!spec || typeof spec !== 'object' || !Array.isArray(spec.bodies) || !Array.isArray(spec.joints)) return { error: 'not a SkeletonSpec: it needs "bodies" and "joints" lists' };
  return { doc: docFromSpec(spec as SkeletonSpec) };
}

function openingDoc(specText: string): EditorDoc {
  const stored = storedEditorSchema.safeParse(readJson(STORAGE_KEYS.editor));
  if (stored.success && stored.data.specText === specText) return stored.data.doc;
  const opened = docFromText(specText);
  if ('doc' in opened) return opened.doc;
  // Not a skeleton yet: start from what was stored, or empty.
  return stored.success ? stored.data.doc : EMPTY_DOC;
}

type Trial = { state: 'idle' } | { state: 'running' } | { state: 'done'; scene: Scene; summary: string; ok: boolean } | { state: 'failed'; message: string };

/**
 * The studio's visual skeleton editor: draw bodies, join them, mirror limbs,
 * choose pelvis and feet, see core's checks at the body they name, drop-test
 * the character, save and load it. It edits the draft's custom skeleton
 * JSON, so everything downstream (validation, Start, publish) is as for a
 * typed one. Loaded on demand (a lazy chunk).
 */
export default function SkeletonEditor({ specText, onSpecText, onClose }: SkeletonEditorProps) {
  const [history, setHistory] = useState<History<EditorDoc>>(() => startHistory(openingDoc(specText)));
  const [selection, setSelection] = useState<Selection>(NOTHING);
  const [tool, setTool] = useState<Tool>('select');
  const [snapping, setSnapping] = useState(true);
  const [message, setMessage] = useState<string | null>(null);
  const [trial, setTrial] = useState<Trial>({ state: 'idle' });
  const [start, setStart] = useState('');
  const uploadId = useId();
  const titleId = useId();
  const doneRef = useRef<HTMLButtonElement | null>(null);
  const doc = history.present;
  const emitted = useRef(textOf(doc));
  const checks = useMemo(() => checkDoc(doc), [doc]);
  const problems = useMemo(
    () => ({
      bodies: new Set(checks.checks.flatMap((c) => (c.target.kind === 'body' ? [c.target.name] : []))),
      joints: new Set(checks.checks.flatMap((c) => (c.target.kind === 'joint' ? [c.target.name] : []))),
    }),
    [checks],
  );
  const description = useMemo(() => describeDoc(doc), [doc]);

  // Every edit goes out as the draft's JSON and into storage (the work survives a reload).
  useEffect(() => {
    const text = textOf(doc);
    writeJson(STORAGE_KEYS.editor, { doc, specText: text });
    if (text !== emitted.current || text !== specText) {
      emitted.current = text;
      if (text !== specText) onSpecText(text);
    }
    // specText is read, not followed: the effect below follows it.
    // eslint-disable-next-line react-hooks/exhaustive-deps
  }, [doc]);

  // The draft's JSON changed elsewhere (typed, uploaded, a solution's character): open it as an edit.
  useEffect(() => {
    if (specText === emitted.current) return;
    // Half-typed JSON: the JSON field shows the error; the drawing waits.
    const opened = docFromText(specText);
    if (!('doc' in opened)) return;
    emitted.current = specText;
    setHistory((h) => record(h, opened.doc));
    setSelection(NOTHING);
  }, [specText]);

  const commit = useCallback((next: EditorDoc, gesture?: string) => {
    setMessage(null);
    setHistory((h) => record(h, next, gesture));
  }, []);
  /** For the panel's fields: the edit's error is thrown back to the field. */
  const edit = useCallback((change: (d: EditorDoc) => EditorDoc, gesture?: string) => commit(change(history.present), gesture), [commit, history.present]);
  const tryEdit = useCallback(
    (change: (d: EditorDoc) => EditorDoc) => {
      try {
        commit(change(history.present));
      } catch (e) {
        if (e instanceof EditError) setMessage(e.message);
        else throw e;
      }
    },
    [commit, history.present],
  );
  const gestureEnd = useCallback(() => setHistory((h) => endGesture(h)), []);
  const doUndo = useCallback(() => setHistory((h) => undo(h)), []);
  const doRedo = useCallback(() => setHistory((h) => redo(h)), []);
  const deleteSelection = useCallback(() => {
    if (selection.kind === 'body') tryEdit((d) => deleteBody(d, selection.name));
    if (selection.kind === 'joint') tryEdit((d) => deleteJoint(d, selection.name));
    setSelection(NOTHING);
  }, [selection, tryEdit]);

  useEffect(() => doneRef.current?.focus(), []);

  // Ctrl/Cmd+Z, Shift+Ctrl/Cmd+Z and Ctrl+Y anywhere but in a text field (which keeps its own undo).
  useEffect(() => {
    const onKey = (e: KeyboardEvent) => {
      const target = e.target as HTMLElement | null;
      if (target && (target.tagName === 'INPUT' || target.tagName === 'TEXTAREA' || target.tagName === 'SELECT')) return;
      if (!(e.ctrlKey || e.metaKey)) return;
      const key = e.key.toLowerCase();
      if (key === 'z' && !e.shiftKey) {
        e.preventDefault();
        doUndo();
      } else if ((key === 'z' && e.shiftKey) || key === 'y') {
        e.preventDefault();
        doRedo();
      }
    };
    document.addEventListener('keydown', onKey);
    return () => document.removeEventListener('keydown', onKey);
  }, [doUndo, doRedo]);

  // The drop test runs in its own worker, made on first use.
  const worker = useRef<Worker | null>(null);
  const requestId = useRef(0);
  useEffect(() => () => worker.current?.terminate(), []);
  const tryIt = () => {
    if (!checks.spec) return;
    const spec = checks.spec;
    if (!worker.current) worker.current = new Worker(new URL('./drop-worker.ts', import.meta.url), { type: 'module' });
    const id = ++requestId.current;
    setTrial({ state: 'running' });
    worker.current.onmessage = (event: MessageEvent<unknown>) => {
      const reply = fromDropWorkerSchema.safeParse(event.data);
      if (!reply.success || reply.data.requestId !== requestId.current) return;
      if (reply.data.type === 'error') setTrial({ state: 'failed', message: reply.data.message });
      else setTrial({ state: 'done', scene: makeScene(decodeClip(reply.data.clip), spec), summary: reply.data.summary, ok: reply.data.standsHeld });
    };
    worker.current.postMessage({ type: 'drop', requestId: id, spec });
  };

  const loadStart = () => {
    const choice = STARTS.find((s) => s.id === start);
    commit(choice?.spec ? docFromSpec(choice.spec) : EMPTY_DOC);
    setSelection(NOTHING);
  };

  const save = () => downloadBlob(`${doc.id}.json`, new Blob([textOf(doc)], { type: 'application/json' }));
  const load = async (e: ChangeEvent<HTMLInputElement>) => {
    const input = e.currentTarget;
    const file = input.files?.[0];
    input.value = '';
    if (!file) return;
    const opened = docFromText(await file.text());
    if ('error' in opened) {
      setMessage(`Could not load ${file.name}: ${opened.error}`);
      return;
    }
    commit(opened.doc);
    setSelection(NOTHING);
  };

  const tools: { id: Tool; label: string; hint: string }[] = [
    { id: 'select', label: 'Select', hint: 'select, move, resize and rotate; drag the background to pan' },
    { id: 'box', label: 'Box', hint: 'drag out a box' },
    { id: 'capsule', label: 'Capsule', hint: 'drag out a capsule along the longer side' },
    { id: 'joint', label: 'Joint', hint: 'drag from one body to another; the joint goes where you let go' },
  ];

  return (
    <div className="skeleton-editor" role="dialog" aria-modal="true" aria-labelledby={titleId}>
      <header className="editor-header">
        <h2 id={titleId}>Skeleton editor</h2>
        <span className={checks.spec ? 'editor-ok' : 'field-error'} role="status" aria-label="Skeleton checks">
          {checks.spec ? `${doc.id}: valid, ${doc.bodies.length} bodies and ${doc.joints.length} joints` : `${checks.checks.length} problem${checks.checks.length === 1 ? '' : 's'} to fix before a run can start`}
        </span>
        <button type="button" ref={doneRef} className="primary" onClick={onClose}>
          Done
        </button>
      </header>
      <div className="toolbar editor-toolbar" role="toolbar" aria-label="Editor tools">
        <div role="radiogroup" aria-label="Tool" className="editor-tools">
          {tools.map((t) => (
            <button key={t.id} type="button" role="radio" aria-checked={tool === t.id} title={t.hint} className={tool === t.id ? 'selected' : ''} onClick={() => setTool(t.id)}>
              {t.label}
            </button>
          ))}
        </div>
        <label className="checkbox-field">
          <input type="checkbox" checked={snapping} onChange={(e) => setSnapping(e.currentTarget.checked)} /> Snap to the 0.1 m grid
        </label>
        <button type="button" onClick={doUndo} disabled={!canUndo(history)} aria-keyshortcuts="Control+Z Meta+Z">
          Undo
        </button>
        <button type="button" onClick={doRedo} disabled={!canRedo(history)} aria-keyshortcuts="Shift+Control+Z Shift+Meta+Z Control+Y">
          Redo
        </button>
        <button type="button" className="primary" onClick={tryIt} disabled={!checks.spec || trial.state === 'running'} title={checks.spec ? 'drop it: 1.5 s with the motors holding the pose, then 1.5 s limp' : 'fix the checks first'}>
          Try it
        </button>
      </div>
      <div className="toolbar editor-files">
        <label>
          Start from{' '}
          <select value={start} onChange={(e) => setStart(e.currentTarget.value)} aria-label="Start from">
            {STARTS.map((s) => (
              <option key={s.id} value={s.id}>
                {s.label}
              </option>
            ))}
          </select>
        </label>
        <button type="button" onClick={loadStart}>
          Open
        </button>
        <button type="button" onClick={save}>
          Save skeleton JSON
        </button>
        <label htmlFor={uploadId} className="button">
          Load skeleton JSON
        </label>
        <input id={uploadId} type="file" accept="application/json,.json" className="file-input" onChange={(e) => void load(e)} />
      </div>
      <p className="editor-message" role="status" aria-label="Editor message">
        {message ?? tools.find((t) => t.id === tool)!.hint}
      </p>
      <div className="editor-layout">
        <EditorCanvas
          doc={doc}
          tool={tool}
          snapping={snapping}
          selection={selection}
          problems={problems}
          description={description}
          onSelect={setSelection}
          onEdit={commit}
          onGestureEnd={gestureEnd}
          onMessage={setMessage}
          onDelete={deleteSelection}
        />
        <EditorPanel doc={doc} selection={selection} checks={checks} onSelect={setSelection} edit={edit} tryEdit={tryEdit} onGestureEnd={gestureEnd} />
      </div>
      {trial.state !== 'idle' ? (
        <section className="editor-trial" aria-label="Drop test">
          <h3>Drop test</h3>
          {trial.state === 'running' ? <p role="status">Dropping it…</p> : null}
          {trial.state === 'failed' ? <p className="error" role="alert">{trial.message}</p> : null}
          {trial.state === 'done' ? (
            <>
              <p role="status" aria-label="Drop test result" className={trial.ok ? 'editor-ok' : 'field-error'}>
                {trial.summary}
              </p>
              <ClipPlayer scene={trial.scene} label="Drop test: 1.5 s held, 1.5 s limp" controls size="small" />
            </>
          ) : null}
        </section>
      ) : null}
    </div>
  );
}
