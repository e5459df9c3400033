import { useEffect, useRef, useState, type KeyboardEvent, type PointerEvent as ReactPointerEvent } from 'react';
import type { Vec2Spec } from '@crowdanim/core-src/skeleton/spec.js';
import { addBody, addJoint, moveBody, resizeBody, rotateBody, setJoint, type BodySize } from './commands';
import { EditError, findBody, findJoint, type EditorDoc } from './doc';
import { drawEditor, type Overlay } from './draw';
import { angleFromUp, GRID_M, MIN_SIZE_M, pointOnBody, roundTo, snap, toLocal } from './geometry';
import { hitTest, limitAngleAt } from './hit';
import type { Selection } from './selection';
import { homeView, panBy, toWorldPoint, zoomAt, type EditorView } from './view';

export type Tool = 'select' | 'box' | 'capsule' | 'joint';

/** Snapping steps besides the grid: sizes and joint points to half the grid, angles to 15° (bodies) and 5° (limits). */
const SIZE_STEP = GRID_M / 2;
const BODY_ANGLE_STEP = Math.PI / 12;
const LIMIT_STEP = Math.PI / 36;

type Drag =
  | { kind: 'rectangle'; shape: 'box' | 'capsule'; a: Vec2Spec; b: Vec2Spec }
  | { kind: 'link'; from: string; start: Vec2Spec; to: Vec2Spec }
  | { kind: 'move'; name: string; start: Vec2Spec; base: EditorDoc; gesture: string }
  | { kind: 'resize' | 'rotate'; name: string; base: EditorDoc; gesture: string }
  | { kind: 'limit'; name: string; which: 'lower' | 'upper'; base: EditorDoc; gesture: string }
  | { kind: 'anchor'; name: string; start: Vec2Spec; base: EditorDoc; gesture: string }
  | { kind: 'pan'; x: number; y: number };

export interface EditorCanvasProps {
  doc: EditorDoc;
  tool: Tool;
  snapping: boolean;
  selection: Selection;
  problems: Overlay['problems'];
  /** A text alternative: the bodies and joints in words. */
  description: string;
  onSelect: (selection: Selection) => void;
  /** An edit; edits with the same gesture key replace each other (one undo step per drag). */
  onEdit: (next: EditorDoc, gesture?: string) => void;
  onGestureEnd: () => void;
  onMessage: (message: string) => void;
  onDelete: () => void;
}

let gestures = 0;

/** The editor's stage: draw, select, move, resize, rotate, join and limit with the pointer; pan and zoom. */
export function EditorCanvas(props: EditorCanvasProps) {
  const { doc, tool, snapping, selection, problems } = props;
  const canvasRef = useRef<HTMLCanvasElement | null>(null);
  const [size, setSize] = useState({ width: 640, height: 400 });
  const [view, setView] = useState<EditorView>(() => homeView(640, 400));
  const [drag, setDrag] = useState<Drag | null>(null);

  // Follow the element's size.
  useEffect(() => {
    const canvas = canvasRef.current;
    if (!canvas || typeof ResizeObserver === 'undefined') return;
    const observer = new ResizeObserver(([entry]) => {
      if (!entry) return;
      const width = Math.max(200, Math.round(entry.contentRect.width));
      const height = Math.max(200, Math.round(entry.contentRect.height));
      setSize((old) => {
        if (old.width === width && old.height === height) return old;
        setView((v) => (old.width === 640 && old.height === 400 && v.scale === homeView(640, 400).scale ? homeView(width, height) : v));
        return { width, height };
      });
    });
    observer.observe(canvas);
    return () => observer.disconnect();
  }, []);

  // Draw whenever anything shown changes.
  useEffect(() => {
    const canvas = canvasRef.current;
    const ctx = canvas?.getContext('2d');
    if (!canvas || !ctx) return;
    const ratio = typeof devicePixelRatio === 'number' ? devicePixelRatio : 1;
    canvas.width = size.width * ratio;
    canvas.height = size.height * ratio;
    ctx.setTransform(ratio, 0, 0, ratio, 0, 0);
    const overlay: Overlay = { selection, problems };
    if (drag?.kind === 'rectangle') overlay.preview = { kind: 'rectangle', shape: drag.shape, a: drag.a, b: drag.b };
    if (drag?.kind === 'link') overlay.preview = { kind: 'link', from: drag.start, to: drag.to };
    drawEditor(ctx, size.width, size.height, view, doc, overlay);
  }, [doc, view, size, selection, problems, drag]);

  // Wheel zoom (a non-passive listener, so the page does not scroll).
  useEffect(() => {
    const canvas = canvasRef.current;
    if (!canvas) return;
    const onWheel = (e: WheelEvent) => {
      e.preventDefault();
      const rect = canvas.getBoundingClientRect();
      setView((v) => zoomAt(v, e.clientX - rect.left, e.clientY - rect.top, Math.exp(-e.deltaY * 0.0015)));
    };
    canvas.addEventListener('wheel', onWheel, { passive: false });
    return () => canvas.removeEventListener('wheel', onWheel);
  }, []);

  const local = (e: { clientX: number; clientY: number }) => {
    const rect = canvasRef.current!.getBoundingClientRect();
    return { x: e.clientX - rect.left, y: e.clientY - rect.top };
  };
  const gridPoint = (p: Vec2Spec, step = GRID_M): Vec2Spec => (snapping ? { x: snap(p.x, step), y: snap(p.y, step) } : { x: roundTo(p.x, 4), y: roundTo(p.y, 4) });
  const attempt = (edit: () => EditorDoc, gesture?: string): boolean => {
    try {
      props.onEdit(edit(), gesture);
      return true;
    } catch (e) {
      if (e instanceof EditError) props.onMessage(e.message);
      else throw e;
      return false;
    }
  };

  const onPointerDown = (e: ReactPointerEvent<HTMLCanvasElement>) => {
    if (e.button !== 0) return;
    e.currentTarget.setPointerCapture?.(e.pointerId);
    e.currentTarget.focus();
    const p = local(e);
    const world = toWorldPoint(view, p.x, p.y);
    const gesture = `g${++gestures}`;
    if (tool === 'box' || tool === 'capsule') {
      const a = gridPoint(world);
      setDrag({ kind: 'rectangle', shape: tool, a, b: a });
      return;
    }
    const hit = hitTest(doc, view, selection, p.x, p.y);
    if (tool === 'joint') {
      if (hit.kind === 'body' || hit.kind === 'resize' || hit.kind === 'rotate') setDrag({ kind: 'link', from: hit.name, start: world, to: world });
      else props.onMessage('drag from one body to another to join them');
      return;
    }
    switch (hit.kind) {
      case 'resize':
      case 'rotate':
        setDrag({ kind: hit.kind, name: hit.name, base: doc, gesture });
        return;
      case 'limit':
        setDrag({ kind: 'limit', name: hit.name, which: hit.which, base: doc, gesture });
        return;
      case 'joint':
        props.onSelect({ kind: 'joint', name: hit.name });
        setDrag({ kind: 'anchor', name: hit.name, start: world, base: doc, gesture });
        return;
      case 'body':
        props.onSelect({ kind: 'body', name: hit.name });
        setDrag({ kind: 'move', name: hit.name, start: world, base: doc, gesture });
        return;
      default:
        props.onSelect({ kind: 'none' });
        setDrag({ kind: 'pan', x: p.x, y: p.y });
    }
  };

  const onPointerMove = (e: ReactPointerEvent<HTMLCanvasElement>) => {
    if (!drag) return;
    const p = local(e);
    const world = toWorldPoint(view, p.x, p.y);
    switch (drag.kind) {
      case 'rectangle':
        setDrag({ ...drag, b: gridPoint(world) });
        return;
      case 'link':
        setDrag({ ...drag, to: world });
        return;
      case 'pan':
        setView((v) => panBy(v, p.x - drag.x, p.y - drag.y));
        setDrag({ ...drag, x: p.x, y: p.y });
        return;
      case 'move': {
        const dx = world.x - drag.start.x;
        const dy = world.y - drag.start.y;
        attempt(() => moveBody(drag.base, drag.name, snapping ? snap(dx) : roundTo(dx, 4), snapping ? snap(dy) : roundTo(dy, 4)), drag.gesture);
        return;
      }
      case 'anchor': {
        const joint = findJoint(drag.base, drag.name);
        if (!joint) return;
        const to = gridPoint({ x: joint.anchor.x + world.x - drag.start.x, y: joint.anchor.y + world.y - drag.start.y }, SIZE_STEP);
        attempt(() => setJoint(drag.base, drag.name, { anchor: to }), drag.gesture);
        return;
      }
      case 'resize': {
        const body = findBody(drag.base, drag.name);
        if (!body) return;
        const at = toLocal(body, world);
        const q = (v: number) => Math.max(MIN_SIZE_M, snapping ? Math.max(SIZE_STEP, snap(v, SIZE_STEP)) : roundTo(v, 4));
        const sized: BodySize =
          body.shape === 'box'
            ? { width: q(2 * Math.abs(at.x)), height: q(2 * Math.abs(at.y)) }
            : (() => {
                const radius = q(Math.abs(at.x));
                return { radius, length: Math.max(MIN_SIZE_M, q(2 * Math.abs(at.y)) - 2 * radius) };
              })();
        attempt(() => resizeBody(drag.base, drag.name, sized), drag.gesture);
        return;
      }
      case 'rotate': {
        const body = findBody(drag.base, drag.name);
        if (!body) return;
        const raw = angleFromUp(body.position, world);
        attempt(() => rotateBody(drag.base, drag.name, snapping ? Math.round(raw / BODY_ANGLE_STEP) * BODY_ANGLE_STEP : raw), drag.gesture);
        return;
      }
      case 'limit': {
        const raw = limitAngleAt(drag.base, view, drag.name, p.x, p.y);
        const joint = findJoint(drag.base, drag.name);
        if (raw === undefined || !joint) return;
        const angle = snapping ? Math.round(raw / LIMIT_STEP) * LIMIT_STEP : raw;
        const change = drag.which === 'lower' ? { lowerAngle: Math.min(angle, joint.upperAngle) } : { upperAngle: Math.max(angle, joint.lowerAngle) };
        attempt(() => setJoint(drag.base, drag.name, change), drag.gesture);
        return;
      }
    }
  };

  const onPointerUp = (e: ReactPointerEvent<HTMLCanvasElement>) => {
    if (!drag) return;
    const p = local(e);
    const world = toWorldPoint(view, p.x, p.y);
    setDrag(null);
    if (drag.kind === 'rectangle') {
      const b = gridPoint(world);
      if (Math.abs(b.x - drag.a.x) < MIN_SIZE_M && Math.abs(b.y - drag.a.y) < MIN_SIZE_M) return; // a click, not a drag
      try {
        const added = addBody(doc, drag.shape, drag.a, b);
        props.onEdit(added.doc);
        props.onSelect({ kind: 'body', name: added.name });
      } catch (err) {
        if (err instanceof EditError) props.onMessage(err.message);
        else throw err;
      }
      return;
    }
    if (drag.kind === 'link') {
      const hit = hitTest(doc, view, { kind: 'none' }, p.x, p.y);
      const target = hit.kind === 'body' ? hit.name : doc.bodies.find((b) => b.name !== drag.from && pointOnBody(b, world, 2 / view.scale))?.name;
      if (target === undefined || target === drag.from) {
        props.onMessage('drop the joint on another body, where the two overlap');
        return;
      }
      // The grid point nearest the drop, when it still lies on both bodies.
      const a = findBody(doc, drag.from)!;
      const b = findBody(doc, target)!;
      const snapped = gridPoint(world, SIZE_STEP);
      const anchor = snapping && pointOnBody(a, snapped) && pointOnBody(b, snapped) ? snapped : { x: roundTo(world.x, 3), y: roundTo(world.y, 3) };
      try {
        const joined = addJoint(doc, drag.from, target, anchor);
        props.onEdit(joined.doc);
        props.onSelect({ kind: 'joint', name: joined.name });
      } catch (err) {
        if (err instanceof EditError) props.onMessage(err.message);
        else throw err;
      }
      return;
    }
    props.onGestureEnd();
  };

  const onKeyDown = (e: KeyboardEvent<HTMLCanvasElement>) => {
    if (e.key === 'Delete' || e.key === 'Backspace') {
      e.preventDefault();
      props.onDelete();
      return;
    }
    if (e.key === 'Escape') {
      props.onSelect({ kind: 'none' });
      return;
    }
    const arrows: Record<string, [number, number]> = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] };
    const arrow = arrows[e.key];
    if (arrow && selection.kind === 'body') {
      e.preventDefault();
      const step = e.altKey ? 0.01 : GRID_M;
      attempt(() => moveBody(doc, selection.name, arrow[0] * step, arrow[1] * step));
    } else if (arrow) {
      e.preventDefault();
      setView((v) => panBy(v, -arrow[0] * 40, arrow[1] * 40));
    } else if (e.key === '+' || e.key === '=') setView((v) => zoomAt(v, size.width / 2, size.height / 2, 1.25));
    else if (e.key === '-') setView((v) => zoomAt(v, size.width / 2, size.height / 2, 0.8));
  };

  return (
    <div className="editor-stage">
      <canvas
        ref={canvasRef}
        className={`editor-canvas tool-${tool}`}
        tabIndex={0}
        role="img"
        aria-label={`Skeleton drawing. ${props.description}`}
        data-scale={view.scale}
        data-origin={`${view.originX},${view.originY}`}
        onPointerDown={onPointerDown}
        onPointerMove={onPointerMove}
        onPointerUp={onPointerUp}
        onPointerCancel={() => {
          setDrag(null);
          props.onGestureEnd();
        }}
        onKeyDown={onKeyDown}
      />
      <div className="editor-zoom" role="group" aria-label="Zoom">
        <button type="button" aria-label="Zoom in" onClick={() => setView((v) => zoomAt(v, size.width / 2, size.height / 2, 1.25))}>
          +
        </button>
        <button type="button" aria-label="Zoom out" onClick={() => setView((v) => zoomAt(v, size.width / 2, size.height / 2, 0.8))}>
          −
        </button>
        <button type="button" onClick={() => setView(homeView(size.width, size.height))}>
          Fit
        </button>
      </div>
    </div>
  );
}
