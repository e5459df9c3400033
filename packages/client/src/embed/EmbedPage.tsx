import { useEffect, useLayoutEffect, useState } from 'react';
import { ApiError } from '../api/client';
import { ClipPlayer } from '../clip/ClipPlayer';
import { loadSolutionScene } from '../clip/load';
import type { Scene } from '../clip/scene';

/**
 * /embed/:id, the page an <iframe> shows: only the looping player, filling
 * the frame at 16:9 (letterboxed in a frame of another shape), and a small
 * link to the solution's page in a new tab. No navigation, no header (App
 * renders it alone), a lazy chunk like the studio's: an embed loads the
 * entry (React, the player, core's schema and clip) and this, never the
 * studio, the export code or tfjs.
 */
export function EmbedPage({ id }: { id: string }) {
  const [scene, setScene] = useState<Scene | null>(null);
  const [error, setError] = useState<string | null>(null);

  // The document is the frame: no margins, no scrolling, the letterbox colour (styles.css, .embed-document).
  useLayoutEffect(() => {
    document.documentElement.classList.add('embed-document');
    return () => document.documentElement.classList.remove('embed-document');
  }, []);

  useEffect(() => {
    document.title = `crowdanim solution ${id}`;
    const controller = new AbortController();
    setScene(null);
    setError(null);
    loadSolutionScene(id, undefined, controller.signal).then((loaded) => {
      document.title = `${loaded.character} · crowdanim solution ${id}`;
      setScene(loaded);
    }, (e: unknown) => {
      if ((e as Error).name === 'AbortError') return;
      setError(e instanceof ApiError && e.status === 404 ? `There is no solution ${id}.` : 'The animation could not be loaded.');
    });
    return () => controller.abort();
  }, [id]);

  return (
    <div className="embed">
      <ClipPlayer scene={scene} label={scene ? `Animation of solution ${id}: ${scene.character}` : `Animation of solution ${id}`} size="fill" placeholder={error ?? 'Loading the animation…'} />
      <a className="embed-link" href={`/solutions/${encodeURIComponent(id)}`} target="_blank" rel="noopener">
        crowdanim ↗
      </a>
    </div>
  );
}

export default EmbedPage;
