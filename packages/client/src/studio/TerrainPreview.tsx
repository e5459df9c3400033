import type { SkeletonSpec } from '@crowdanim/core/schema';
import { useEffect, useMemo, useRef, useState } from 'react';
import { drawGround, fitCanvas, observeSize } from '../clip/render';
import { previewLayout, previewOf, TIMELINE_PX, type Preview } from './terrain-preview';

const SIZE = { width: 320, height: 120 };
const COLOURS = { sky: '#eef4fa', line: '#6b5d48', body: '#2f6da3', outline: '#0f2035', push: '#d9480f', text: '#4a4a4a' };

function draw(ctx: CanvasRenderingContext2D, width: number, height: number, preview: Preview): void {
  const layout = previewLayout(preview, width, height);
  const { originX, originY, scale } = layout;
  const toX = (x: number) => originX + x * scale;
  const toY = (y: number) => originY - y * scale;
  ctx.fillStyle = COLOURS.sky;
  ctx.fillRect(0, 0, width, height);

  // The ground down to the time line's strip, then the strip itself.
  const floor = (originY - (height - TIMELINE_PX)) / scale;
  drawGround(ctx, layout.pieces, layout.xMin, layout.xMax, floor, toX, toY);
  ctx.fillStyle = COLOURS.sky;
  ctx.fillRect(0, height - TIMELINE_PX, width, TIMELINE_PX);

  // The character at its spawn pose.
  ctx.fillStyle = COLOURS.body;
  ctx.strokeStyle = COLOURS.outline;
  ctx.lineWidth = 0.5;
  for (const body of layout.spawn) {
    ctx.save();
    ctx.translate(toX(body.x), toY(body.y));
    ctx.rotate(-body.angle);
    ctx.beginPath();
    ctx.rect((-body.width / 2) * scale, (-body.height / 2) * scale, body.width * scale, body.height * scale);
    ctx.fill();
    ctx.stroke();
    ctx.restore();
  }

  // Metres along the top, the time line of pushes along the bottom.
  ctx.fillStyle = COLOURS.text;
  ctx.font = '10px system-ui, sans-serif';
  ctx.textBaseline = 'top';
  ctx.textAlign = 'left';
  ctx.fillText(`${layout.xMin} m`, 2, 2);
  ctx.textAlign = 'right';
  ctx.fillText(`${Number(layout.xMax.toFixed(1))} m`, width - 2, 2);
  const { timeline } = layout;
  ctx.strokeStyle = COLOURS.line;
  ctx.lineWidth = 1;
  ctx.beginPath();
  ctx.moveTo(timeline.x0, timeline.y);
  ctx.lineTo(timeline.x1, timeline.y);
  ctx.stroke();
  ctx.textBaseline = 'bottom';
  ctx.textAlign = 'left';
  ctx.fillText('0 s', timeline.x0, timeline.y - 2);
  ctx.textAlign = 'right';
  ctx.fillText(`${timeline.seconds} s`, timeline.x1, timeline.y - 2);
  ctx.strokeStyle = COLOURS.push;
  ctx.fillStyle = COLOURS.push;
  ctx.lineWidth = 2;
  for (const m of layout.markers) {
    const y = timeline.y - 8;
    ctx.beginPath();
    ctx.moveTo(m.x - m.dx * 6, y - m.dy * 6);
    ctx.lineTo(m.x + m.dx * 6, y + m.dy * 6);
    ctx.stroke();
    ctx.beginPath();
    ctx.arc(m.x + m.dx * 6, y + m.dy * 6, 2, 0, 2 * Math.PI);
    ctx.fill();
  }
}

export interface TerrainPreviewProps {
  /** The scenario's config input. */
  scenario: Record<string, unknown>;
  spec: SkeletonSpec | null;
  seconds: number;
  label: string;
}

/**
 * A small canvas drawing a scenario's ground, the character at its spawn
 * pose and its pushes on a time line; redrawn as the scenario is edited.
 * `data-terrain`, `data-ground-pieces` (all of the ground's) and
 * `data-pushes` (the scheduled pushes, random ones included) say what it
 * shows.
 */
export function TerrainPreview({ scenario, spec, seconds, label }: TerrainPreviewProps) {
  const ref = useRef<HTMLCanvasElement>(null);
  const [size, setSize] = useState(SIZE);
  // The scenario's input is a new object on every render of the form: its text decides when to redraw.
  const key = JSON.stringify(scenario);
  const result = useMemo(() => previewOf(JSON.parse(key) as Record<string, unknown>, spec, seconds), [key, spec, seconds]);

  useEffect(() => {
    const canvas = ref.current;
    if (!canvas) return;
    return observeSize(canvas, SIZE, (next) => setSize((old) => (old.width === next.width && old.height === next.height ? old : next)));
  }, []);

  useEffect(() => {
    const canvas = ref.current;
    if (!canvas) return;
    const ctx = fitCanvas(canvas, size.width, size.height);
    if (!ctx) return;
    if (result.ok) draw(ctx, size.width, size.height, result.preview);
    else {
      ctx.fillStyle = COLOURS.sky;
      ctx.fillRect(0, 0, size.width, size.height);
    }
  }, [result, size]);

  const preview = result.ok ? result.preview : null;
  return (
    <div className="terrain-preview">
      <canvas
        ref={ref}
        className="terrain-preview-canvas"
        role="img"
        aria-label={label}
        data-terrain={preview?.ground.kind ?? ''}
        data-ground-pieces={preview ? String(preview.ground.pieces.length) : '0'}
        data-pushes={preview ? String(preview.pushes.length) : '0'}
      />
      {!result.ok ? <p className="hint">{result.reason}</p> : null}
    </div>
  );
}
