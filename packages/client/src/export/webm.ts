import { drawScene } from '../clip/render';
import type { Scene } from '../clip/scene';
import { ExportCancelled } from './cancel';
import type { ExportFile, ExportProgress } from './job';
import { exportFileNames, type ExportPlan } from './plan';
import type { RunningExport } from './exporter';

/**
 * WebM by the browser's own encoder: the frames are drawn on a page canvas
 * (the players' renderer) whose captureStream(0) feeds a MediaRecorder, one
 * requestFrame() per output frame, paced in real time (MediaRecorder stamps
 * frames with the time they arrive), so a 10 s clip takes 10 s to record.
 * Where the browser has no MediaRecorder for WebM or no canvas capture,
 * webmSupport() says why and the option is not offered.
 */

const TYPES = ['video/webm;codecs=vp9', 'video/webm;codecs=vp8', 'video/webm'];

/** The WebM type this browser records, or the reason it cannot. */
export function webmSupport(): { type: string } | { reason: string } {
  if (typeof MediaRecorder === 'undefined') return { reason: 'this browser has no MediaRecorder' };
  if (typeof HTMLCanvasElement === 'undefined' || typeof HTMLCanvasElement.prototype.captureStream !== 'function') return { reason: 'this browser cannot capture a canvas as video' };
  const type = TYPES.find((t) => MediaRecorder.isTypeSupported(t));
  return type ? { type } : { reason: 'this browser does not record WebM' };
}

export function recordWebm(scene: Scene, plan: ExportPlan, solution: number | string, progress: ExportProgress): RunningExport {
  const support = webmSupport();
  if (!('type' in support)) return { done: Promise.reject(new Error(`WebM: ${support.reason}`)), cancel: () => undefined };
  const { width, height, fps, background } = plan.options;
  const canvas = document.createElement('canvas');
  canvas.width = width;
  canvas.height = height;
  const ctx = canvas.getContext('2d');
  const stream = canvas.captureStream(0);
  const track = stream.getVideoTracks()[0] as CanvasCaptureMediaStreamTrack | undefined;
  if (!ctx || !track) return { done: Promise.reject(new Error('WebM: the canvas gave no video track')), cancel: () => undefined };
  const recorder = new MediaRecorder(stream, { mimeType: support.type, videoBitsPerSecond: Math.round(Math.min(8e6, Math.max(1e6, width * height * fps * 0.12))) });
  const chunks: Blob[] = [];
  let timer: ReturnType<typeof setTimeout> | undefined;
  let cancelled = false;
  const total = plan.frames.length;

  const done = new Promise<ExportFile[]>((resolve, reject) => {
    recorder.addEventListener('dataavailable', (event) => {
      if (event.data.size > 0) chunks.push(event.data);
    });
    recorder.addEventListener('error', () => reject(new Error('WebM: the recorder failed')));
    recorder.addEventListener('stop', () => {
      track.stop();
      if (cancelled) reject(new ExportCancelled());
      else resolve([{ name: exportFileNames(solution, 'webm')[0]!, type: 'video/webm', blob: new Blob(chunks, { type: 'video/webm' }) }]);
    });
    let start: number;
    const step = (i: number) => {
      if (cancelled) return;
      if (i === total) {
        recorder.stop();
        return;
      }
      const planned = plan.frames[i]!;
      drawScene(ctx, width, height, scene, planned.source, { background, trail: planned.trail });
      track.requestFrame();
      progress(i + 1, total);
      // Against the start, so late timers do not add up.
      timer = setTimeout(() => step(i + 1), Math.max(0, start + ((i + 1) * 1000) / fps - performance.now()));
    };
    // The first frame right away: a recorder on a captureStream(0) starts (and fires 'start') only once a frame arrives.
    recorder.start();
    start = performance.now();
    step(0);
  });
  return {
    done,
    cancel: () => {
      cancelled = true;
      clearTimeout(timer);
      if (recorder.state !== 'inactive') recorder.stop();
    },
  };
}
