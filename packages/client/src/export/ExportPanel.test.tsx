import { decodeClip } from '@crowdanim/core/clip';
import { act, fireEvent, render, screen, within } from '@testing-library/react';
import { describe, expect, it, vi } from 'vitest';
import { walkerClip } from '../../test/fixtures';
import { makeScene, skeletonForClip } from '../clip/scene';
import { ExportPanel } from './ExportPanel';
import { toExportWorkerSchema } from './protocol';
import { embedSnippet, SharePanel } from './SharePanel';

/** A stand-in for the export worker: records what the page sends, answers when the test says. */
class FakeWorker extends EventTarget {
  static made: FakeWorker[] = [];
  sent: unknown[] = [];
  terminated = false;
  constructor(
    readonly url: URL | string,
    readonly options?: WorkerOptions,
  ) {
    super();
    FakeWorker.made.push(this);
  }
  postMessage(message: unknown) {
    this.sent.push(message);
  }
  terminate() {
    this.terminated = true;
  }
  answer(data: unknown) {
    act(() => {
      this.dispatchEvent(new MessageEvent('message', { data }));
    });
  }
}

function withWorker() {
  FakeWorker.made = [];
  vi.stubGlobal('Worker', FakeWorker);
  vi.stubGlobal('OffscreenCanvas', class {});
}

const scene = () => {
  const clip = decodeClip(walkerClip(300));
  return makeScene(clip, skeletonForClip(clip));
};

describe('the Export section', () => {
  it('runs a GIF export in the worker: progress, then a download link named after the solution', async () => {
    withWorker();
    const created = vi.spyOn(URL, 'createObjectURL').mockReturnValue('blob:gif');
    render(<ExportPanel scene={scene()} solution={12} />);
    expect(screen.getByLabelText('Export plan').textContent).toContain('150 frames of 480 × 270 at 15 fps (10 s).');
    fireEvent.change(screen.getByLabelText('Size'), { target: { value: '320x180' } });
    fireEvent.change(screen.getByLabelText('Frame rate'), { target: { value: '10' } });
    fireEvent.change(screen.getByLabelText('Loop'), { target: { value: 'count' } });
    fireEvent.change(screen.getByLabelText('Plays'), { target: { value: '3' } });
    fireEvent.change(screen.getByLabelText('Trail (earlier poses)'), { target: { value: '2' } });
    expect(screen.getByLabelText('Export plan').textContent).toContain('100 frames of 320 × 180 at 10 fps (10 s).');
    fireEvent.click(screen.getByRole('button', { name: 'Export' }));

    expect(FakeWorker.made).toHaveLength(1);
    const worker = FakeWorker.made[0]!;
    expect(worker.options).toMatchObject({ type: 'module' });
    const start = toExportWorkerSchema.parse(worker.sent[0]);
    expect(start.solution).toBe(12);
    expect(start.options).toEqual({ format: 'gif', width: 320, height: 180, fps: 10, background: 'sky', plays: 3, trail: 2, columns: null, posterTime: null });
    expect((screen.getByRole('button', { name: 'Export' }) as HTMLButtonElement).disabled).toBe(true);

    worker.answer({ type: 'progress', done: 40, total: 100 });
    const bar = screen.getByRole('progressbar', { name: 'Export progress' });
    expect(bar.getAttribute('value')).toBe('40');
    expect(bar.getAttribute('max')).toBe('100');

    worker.answer({ type: 'done', files: [{ name: 'crowdanim-12.gif', type: 'image/gif', blob: new Blob([new Uint8Array(2048)], { type: 'image/gif' }) }] });
    const link = await screen.findByRole('link', { name: 'Download crowdanim-12.gif' });
    expect(link.getAttribute('download')).toBe('crowdanim-12.gif');
    expect(link.getAttribute('href')).toBe('blob:gif');
    expect(screen.getByRole('status', { name: 'Export status' }).textContent).toMatch(/^Exported crowdanim-12\.gif \(2 kB\) in \d+\.\d s\.$/);
    expect(worker.terminated).toBe(true);
    expect(created).toHaveBeenCalledTimes(1);
    expect(screen.queryByRole('progressbar')).toBeNull();
  });

  it('refuses an export over the cap before any work: the message, no Export, no worker', () => {
    withWorker();
    render(<ExportPanel scene={scene()} solution={12} />);
    fireEvent.change(screen.getByLabelText('Size'), { target: { value: '1920x1080' } });
    fireEvent.change(screen.getByLabelText('Frame rate'), { target: { value: '30' } });
    expect(screen.getByRole('alert', { name: 'Export refused' }).textContent).toContain(
      'Too large: 300 frames of 1920 × 1080 is 622 million pixels; the limit is 100 million (at most 48 frames at this size). Choose a smaller size or a lower frame rate.',
    );
    const button = screen.getByRole('button', { name: 'Export' }) as HTMLButtonElement;
    expect(button.disabled).toBe(true);
    fireEvent.click(button);
    expect(FakeWorker.made).toHaveLength(0);
    // A custom size out of bounds says which field.
    fireEvent.change(screen.getByLabelText('Size'), { target: { value: 'custom' } });
    fireEvent.change(screen.getByLabelText('Width (px)'), { target: { value: '5000' } });
    expect(screen.getByRole('alert', { name: 'Export refused' }).textContent).toContain('Width: a whole number of pixels from 32 to 1920.');
  });

  it('sets each format\'s defaults, offers transparency for PNGs only, and passes worker errors on', async () => {
    withWorker();
    render(<ExportPanel scene={scene()} solution={7} />);
    const background = () => within(screen.getByLabelText('Background')).getAllByRole('option').map((o) => o.textContent);
    expect(background()).toEqual(['Sky (as the player)']);
    fireEvent.change(screen.getByLabelText('Format'), { target: { value: 'sprites' } });
    expect(background()).toEqual(['Sky (as the player)', 'Transparent']);
    expect(screen.getByLabelText('Export plan').textContent).toContain('100 frames of 240 × 135 at 10 fps (10 s) on a 8 × 13 sheet of 1920 × 1755 px.');
    fireEvent.change(screen.getByLabelText('Columns'), { target: { value: '10' } });
    expect(screen.getByLabelText('Export plan').textContent).toContain('on a 10 × 10 sheet of 2400 × 1350 px.');
    fireEvent.change(screen.getByLabelText('Format'), { target: { value: 'poster' } });
    expect(screen.getByLabelText('Export plan').textContent).toContain('One frame of 1200 × 630 (clip frame 100, t = 3.333333 s).');
    fireEvent.click(screen.getByRole('button', { name: 'Export' }));
    FakeWorker.made[0]!.answer({ type: 'error', message: 'this browser cannot draw 2D on an OffscreenCanvas in a worker' });
    const failed = await screen.findByText('Export failed: this browser cannot draw 2D on an OffscreenCanvas in a worker');
    expect(failed.getAttribute('aria-label')).toBe('Export status');
  });

  it('hides WebM with a note where the browser cannot record it', () => {
    withWorker();
    vi.stubGlobal('MediaRecorder', undefined);
    render(<ExportPanel scene={scene()} solution={7} />);
    const formats = within(screen.getByLabelText('Format')).getAllByRole('option').map((o) => o.textContent);
    expect(formats).toEqual(['Animated GIF', 'PNG sprite sheet + JSON', 'PNG poster frame']);
    expect(screen.getByText('No WebM here: this browser has no MediaRecorder.').tagName).toBe('SPAN');
  });

  it('cancels a running export: the worker is terminated', () => {
    withWorker();
    render(<ExportPanel scene={scene()} solution={7} />);
    fireEvent.click(screen.getByRole('button', { name: 'Export' }));
    FakeWorker.made[0]!.answer({ type: 'progress', done: 3, total: 150 });
    fireEvent.click(screen.getByRole('button', { name: 'Cancel' }));
    expect(FakeWorker.made[0]!.terminated).toBe(true);
    expect(screen.queryByRole('progressbar')).toBeNull();
    expect((screen.getByRole('button', { name: 'Export' }) as HTMLButtonElement).disabled).toBe(false);
  });
});

describe('animation files and embedding', () => {
  it('links the server\'s glTF, BVH, DragonBones and poster, and copies the iframe snippet', async () => {
    const writeText = vi.fn(async () => undefined);
    vi.stubGlobal('navigator', { ...navigator, clipboard: { writeText } });
    render(<SharePanel solution={12} />);
    expect(screen.getByRole('link', { name: 'Download animation.gltf' }).getAttribute('href')).toBe('/api/solutions/12/animation.gltf');
    expect(screen.getByRole('link', { name: 'Download animation.bvh' }).getAttribute('href')).toBe('/api/solutions/12/animation.bvh');
    const dragonbones = screen.getByRole('link', { name: 'Download DragonBones (_ske.json)' });
    expect([dragonbones.getAttribute('href'), dragonbones.getAttribute('download')]).toEqual(['/api/solutions/12/animation.dragonbones', 'crowdanim-12_ske.json']);
    expect(screen.getByRole('link', { name: 'Poster (PNG, 1200 × 630)' }).getAttribute('href')).toBe('/api/solutions/12/poster.png');
    const snippet = embedSnippet(window.location.origin, 12);
    expect(snippet).toBe(`<iframe src="${window.location.origin}/embed/12" width="480" height="270" title="crowdanim solution 12" style="border:0" loading="lazy" allowfullscreen></iframe>`);
    expect((screen.getByLabelText('Embed code') as HTMLTextAreaElement).value).toBe(snippet);
    fireEvent.click(screen.getByRole('button', { name: 'Copy embed code' }));
    expect((await screen.findByText('Copied the embed code.')).getAttribute('aria-label')).toBe('Copy result');
    expect(writeText).toHaveBeenCalledWith(snippet);
    // No cycle: no cycle files.
    expect(screen.queryByRole('link', { name: /Gait cycle/ })).toBeNull();
  });

  it('links the gait cycle\'s files, with root motion and in place, when the motion has one', () => {
    render(<SharePanel solution={7} cycle />);
    expect(screen.getByRole('link', { name: 'Gait cycle .gltf' }).getAttribute('href')).toBe('/api/solutions/7/animation.gltf?cycle=root');
    expect(screen.getByRole('link', { name: 'Gait cycle .bvh' }).getAttribute('href')).toBe('/api/solutions/7/animation.bvh?cycle=root');
    expect(screen.getByRole('link', { name: 'Gait cycle in place .gltf' }).getAttribute('href')).toBe('/api/solutions/7/animation.gltf?cycle=inplace');
    expect(screen.getByRole('link', { name: 'Gait cycle in place .bvh' }).getAttribute('download')).toBe('crowdanim-7-cycle-inplace.bvh');
  });
});
