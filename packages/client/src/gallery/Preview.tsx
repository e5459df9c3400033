import { useEffect, useRef, useState } from 'react';
import { drawScene, fitCanvas, markCanvas, observeSize } from '../clip/render';
import { loadSolutionScene } from '../clip/load';
import type { Scene } from '../clip/scene';
import { prefersReducedMotion } from '../clip/reduced-motion';
import { onAnimationFrame } from '../clip/ticker';

/**
 * A small looping preview of a solution's clip. The clip is fetched when the
 * card scrolls into view; drawing shares the page's one animation loop and
 * stops while the card is off screen.
 */
export function Preview({ id }: { id: number }) {
  const ref = useRef<HTMLCanvasElement>(null);
  const [visible, setVisible] = useState(typeof IntersectionObserver === 'undefined');
  const [scene, setScene] = useState<Scene | null>(null);
  const [failed, setFailed] = useState(false);

  useEffect(() => {
    const canvas = ref.current;
    if (!canvas || typeof IntersectionObserver === 'undefined') return;
    const observer = new IntersectionObserver((entries) => setVisible(entries.some((e) => e.isIntersecting)), { rootMargin: '200px' });
    observer.observe(canvas);
    return () => observer.disconnect();
  }, []);

  useEffect(() => {
    if (!visible || scene || failed) return;
    const controller = new AbortController();
    loadSolutionScene(id, undefined, controller.signal).then(setScene, (e: unknown) => {
      if ((e as Error).name !== 'AbortError') setFailed(true);
    });
    return () => controller.abort();
  }, [visible, scene, failed, id]);

  useEffect(() => {
    const canvas = ref.current;
    if (!canvas || !scene || !visible) return;
    const frames = scene.clip.frames.length;
    let start: number | undefined;
    let drawn = -1;
    let size = { width: 240, height: 135 };
    const unobserve = observeSize(canvas, size, (next) => {
      size = next;
      drawn = -1;
    });
    // Reduced motion: the card shows the first frame and stays still.
    const still = prefersReducedMotion();
    const stop = onAnimationFrame((now) => {
      start ??= now;
      const frame = frames > 0 && !still ? Math.floor(((now - start) / 1000) * scene.clip.fps) % frames : 0;
      if (frame === drawn) return;
      drawn = frame;
      const ctx = fitCanvas(canvas, size.width, size.height);
      if (ctx) markCanvas(canvas, scene, drawScene(ctx, size.width, size.height, scene, frame));
      canvas.dataset.frame = String(frame);
    });
    return () => {
      stop();
      unobserve();
    };
  }, [scene, visible]);

  return (
    <span className="preview">
      <canvas ref={ref} className="preview-canvas" aria-hidden="true" />
      {failed ? <span className="preview-note">no preview</span> : null}
    </span>
  );
}
