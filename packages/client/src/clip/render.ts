import type { Scene } from './scene';

const COLOURS = {
  sky: '#eef4fa',
  ground: '#d9cfbd',
  groundLine: '#6b5d48',
  mark: '#6b5d48',
  body: { left: '#9bbbe0', centre: '#1f3a5f', right: '#2f6da3' },
  outline: '#0f2035',
};

/**
 * Draws frame `frame` of a scene on a 2D context whose drawing area is
 * width × height CSS pixels (the caller applies the device pixel ratio).
 * World: metres, y up, ground top at y = 0; the camera follows the pelvis.
 */
export function drawScene(ctx: CanvasRenderingContext2D, width: number, height: number, scene: Scene, frame: number): void {
  const frames = scene.clip.frames;
  const poses = frames[Math.max(0, Math.min(frame, frames.length - 1))];
  const groundY = Math.round(height * 0.8);
  const scale = Math.max(4, Math.min((groundY - 8) / scene.viewHeight, width / 2.5));
  const cameraX = poses?.[scene.pelvis]?.[0] ?? 0;
  const toX = (x: number) => width / 2 + (x - cameraX) * scale;

  ctx.fillStyle = COLOURS.sky;
  ctx.fillRect(0, 0, width, height);
  ctx.fillStyle = COLOURS.ground;
  ctx.fillRect(0, groundY, width, height - groundY);
  ctx.strokeStyle = COLOURS.groundLine;
  ctx.lineWidth = 2;
  ctx.beginPath();
  ctx.moveTo(0, groundY);
  ctx.lineTo(width, groundY);
  ctx.stroke();

  // Distance marks every metre (labels thinned out when zoomed far out).
  const left = cameraX - width / 2 / scale;
  const right = cameraX + width / 2 / scale;
  const labelEvery = scale >= 40 ? 1 : scale >= 12 ? 5 : 10;
  ctx.lineWidth = 1;
  ctx.fillStyle = COLOURS.mark;
  ctx.font = `${Math.max(9, Math.min(12, Math.round(height / 18)))}px system-ui, sans-serif`;
  ctx.textAlign = 'center';
  ctx.textBaseline = 'top';
  for (let m = Math.ceil(left); m <= Math.floor(right); m++) {
    const x = Math.round(toX(m)) + 0.5;
    const major = m % labelEvery === 0;
    ctx.beginPath();
    ctx.moveTo(x, groundY);
    ctx.lineTo(x, groundY + (major ? 8 : 4));
    ctx.stroke();
    if (major && groundY + 10 < height) ctx.fillText(`${m} m`, x, groundY + 10);
  }

  if (!poses) return;
  ctx.lineWidth = 1;
  ctx.strokeStyle = COLOURS.outline;
  for (const b of scene.paintOrder) {
    const pose = poses[b];
    const body = scene.bodies[b];
    if (!pose || !body) continue;
    const [x, y, angle] = pose;
    ctx.save();
    ctx.translate(toX(x), groundY - y * scale);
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

function roundedRect(ctx: CanvasRenderingContext2D, x: number, y: number, w: number, h: number, r: number): void {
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
