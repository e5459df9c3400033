import { decodeClip } from '@crowdanim/core/clip';
import { afterEach, describe, expect, it, vi } from 'vitest';
import { walkerClip } from '../../test/fixtures';
import { makeScene, skeletonForClip } from '../clip/scene';
import { ExportCancelled } from './cancel';
import { DEFAULT_OPTIONS, planExport, type ExportPlan } from './plan';
import { recordWebm, webmSupport } from './webm';

/**
 * A MediaRecorder like Chromium's on a captureStream(0): it starts (and
 * fires 'start') only once a frame arrives, so the recording must draw its
 * first frame at once, not on 'start'.
 */
class FakeRecorder extends EventTarget {
  static last: FakeRecorder | undefined;
  static isTypeSupported = (type: string) => type === 'video/webm;codecs=vp8';
  state: 'inactive' | 'recording' = 'inactive';
  constructor(
    readonly stream: unknown,
    readonly options: MediaRecorderOptions,
  ) {
    super();
    FakeRecorder.last = this;
  }
  start() {
    this.state = 'recording';
  }
  stop() {
    this.state = 'inactive';
    const data = Object.assign(new Event('dataavailable'), { data: new Blob([new Uint8Array([0x1a, 0x45, 0xdf, 0xa3])]) });
    this.dispatchEvent(data);
    this.dispatchEvent(new Event('stop'));
  }
}

function withRecorder() {
  const requestFrame = vi.fn();
  vi.stubGlobal('MediaRecorder', FakeRecorder);
  Object.defineProperty(HTMLCanvasElement.prototype, 'captureStream', {
    configurable: true,
    value: () => ({ getVideoTracks: () => [{ requestFrame, stop: vi.fn() }] }),
  });
  return requestFrame;
}

const nativeCapture = Object.getOwnPropertyDescriptor(HTMLCanvasElement.prototype, 'captureStream');
afterEach(() => {
  if (nativeCapture) Object.defineProperty(HTMLCanvasElement.prototype, 'captureStream', nativeCapture);
  else delete (HTMLCanvasElement.prototype as { captureStream?: unknown }).captureStream;
  vi.useRealTimers();
});

const planOf = (frames: number): ExportPlan => {
  const result = planExport({ frameCount: frames, fps: 30 }, { ...DEFAULT_OPTIONS, format: 'webm', width: 64, height: 36, fps: 10 });
  if (!result.ok) throw new Error(result.message);
  return result.plan;
};

describe('WebM recording', () => {
  it('says why where the browser cannot record', () => {
    vi.stubGlobal('MediaRecorder', undefined);
    expect(webmSupport()).toEqual({ reason: 'this browser has no MediaRecorder' });
    vi.stubGlobal('MediaRecorder', FakeRecorder);
    Object.defineProperty(HTMLCanvasElement.prototype, 'captureStream', { configurable: true, value: undefined });
    expect(webmSupport()).toEqual({ reason: 'this browser cannot capture a canvas as video' });
    withRecorder();
    expect(webmSupport()).toEqual({ type: 'video/webm;codecs=vp8' });
  });

  it('draws the first frame at once, one frame per 1 / fps after, then stops with the file', async () => {
    vi.useFakeTimers();
    const requestFrame = withRecorder();
    const clip = decodeClip(walkerClip(30));
    const plan = planOf(30);
    expect(plan.frames).toHaveLength(10);
    const progress: number[] = [];
    const job = recordWebm(makeScene(clip, skeletonForClip(clip)), plan, 9, (done) => progress.push(done));
    expect(requestFrame).toHaveBeenCalledTimes(1);
    expect(FakeRecorder.last!.options.mimeType).toBe('video/webm;codecs=vp8');
    await vi.advanceTimersByTimeAsync(450);
    expect(requestFrame).toHaveBeenCalledTimes(5);
    await vi.advanceTimersByTimeAsync(600);
    const files = await job.done;
    expect(requestFrame).toHaveBeenCalledTimes(10);
    expect(progress).toEqual([1, 2, 3, 4, 5, 6, 7, 8, 9, 10]);
    expect(files.map((f) => [f.name, f.type, f.blob.size])).toEqual([['crowdanim-9.webm', 'video/webm', 4]]);
  });

  it('stops on cancel', async () => {
    vi.useFakeTimers();
    withRecorder();
    const clip = decodeClip(walkerClip(30));
    const job = recordWebm(makeScene(clip, skeletonForClip(clip)), planOf(30), 9, () => undefined);
    await vi.advanceTimersByTimeAsync(250);
    job.cancel();
    await expect(job.done).rejects.toBeInstanceOf(ExportCancelled);
    expect(FakeRecorder.last!.state).toBe('inactive');
  });
});
