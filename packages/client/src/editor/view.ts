import type { Vec2Spec } from '@crowdanim/core-src/skeleton/spec.js';

/**
 * The editor canvas's camera: a world point (x, y) in metres, y up, is at
 * canvas (originX + x * scale, originY - y * scale) in CSS pixels.
 */
export interface EditorView {
  originX: number;
  originY: number;
  /** CSS pixels per metre. */
  scale: number;
}

export const MIN_SCALE = 40;
export const MAX_SCALE = 1200;

/** The view that shows a 2.4 m by 1.8 m stage above the ground on a canvas of this size. */
export function homeView(width: number, height: number): EditorView {
  const scale = Math.max(MIN_SCALE, Math.min(MAX_SCALE, Math.min(width / 2.4, (height * 0.85) / 1.8)));
  return { originX: width / 2, originY: height * 0.88, scale };
}

export const toScreen = (v: EditorView, p: Vec2Spec): { x: number; y: number } => ({ x: v.originX + p.x * v.scale, y: v.originY - p.y * v.scale });
export const toWorldPoint = (v: EditorView, x: number, y: number): Vec2Spec => ({ x: (x - v.originX) / v.scale, y: (v.originY - y) / v.scale });

/** Zooms by `factor` keeping the world point under canvas (x, y) where it is. */
export function zoomAt(v: EditorView, x: number, y: number, factor: number): EditorView {
  const scale = Math.max(MIN_SCALE, Math.min(MAX_SCALE, v.scale * factor));
  const k = scale / v.scale;
  return { scale, originX: x - (x - v.originX) * k, originY: y - (y - v.originY) * k };
}

export const panBy = (v: EditorView, dx: number, dy: number): EditorView => ({ ...v, originX: v.originX + dx, originY: v.originY + dy });
