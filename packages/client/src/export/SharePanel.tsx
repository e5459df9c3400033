import { useId, useRef, useState } from 'react';
import { animationUrl, posterUrl } from '../api/client';

/** The iframe that embeds a solution's player (the /embed/:id route), 480 × 270 by default. */
export function embedSnippet(origin: string, solution: number | string, width = 480, height = 270): string {
  return `<iframe src="${origin}/embed/${solution}" width="${width}" height="${height}" title="crowdanim solution ${solution}" style="border:0" loading="lazy" allowfullscreen></iframe>`;
}

/**
 * The solution page's "Animation files and embedding": the server's skinned
 * glTF 2.0, BVH and DragonBones JSON of the clip (for Blender, three.js,
 * game engines and 2D tools; the glTF and DragonBones files also hold the
 * gait cycle's animations), with `cycle` also the files that start with
 * its gait cycle (root motion, or in place for engines that move the
 * character themselves), its poster, and the embed code with a copy button.
 */
export function SharePanel({ solution, cycle = false }: { solution: number; cycle?: boolean }) {
  const id = useId();
  const snippet = embedSnippet(window.location.origin, solution);
  const area = useRef<HTMLTextAreaElement>(null);
  const [copied, setCopied] = useState<string | null>(null);

  const copy = async () => {
    try {
      await navigator.clipboard.writeText(snippet);
      setCopied('Copied the embed code.');
    } catch {
      // No clipboard access (an insecure origin, a denied permission): the text is selected for Ctrl+C.
      area.current?.select();
      setCopied('Selected: press Ctrl+C (⌘C) to copy.');
    }
  };

  return (
    <section className="share" aria-labelledby={`${id}-title`}>
      <h2 id={`${id}-title`}>Animation files and embedding</h2>
      <p className="hint">
        The motion as glTF 2.0 or BVH, for Blender and game engines, or as DragonBones JSON for 2D engines{cycle ? ', whole or as its seamless gait cycle (with its forward travel, or in place)' : ''}; the poster image; the
        player for another page.
      </p>
      <div className="downloads" role="group" aria-label="Animation files">
        <a className="button" href={animationUrl(solution, 'gltf')} download={`crowdanim-${solution}.gltf`}>
          Download animation.gltf
        </a>
        <a className="button" href={animationUrl(solution, 'bvh')} download={`crowdanim-${solution}.bvh`}>
          Download animation.bvh
        </a>
        <a className="button" href={animationUrl(solution, 'dragonbones')} download={`crowdanim-${solution}_ske.json`}>
          Download DragonBones (_ske.json)
        </a>
        {cycle
          ? (['root', 'inplace'] as const).flatMap((variant) =>
              (['gltf', 'bvh'] as const).map((format) => (
                <a key={`${variant}-${format}`} className="button" href={animationUrl(solution, format, variant)} download={`crowdanim-${solution}-cycle-${variant}.${format}`}>
                  {variant === 'root' ? 'Gait cycle' : 'Gait cycle in place'} .{format}
                </a>
              )),
            )
          : null}
        <a className="button" href={posterUrl(solution)} download={`crowdanim-${solution}-poster.png`}>
          Poster (PNG, 1200 × 630)
        </a>
      </div>
      <div className="field">
        <label htmlFor={`${id}-embed`}>Embed code</label>
        <textarea id={`${id}-embed`} ref={area} readOnly rows={3} value={snippet} onFocus={(e) => e.currentTarget.select()} />
      </div>
      <div className="actions">
        <button type="button" onClick={() => void copy()}>
          Copy embed code
        </button>
        <a href={`/embed/${solution}`} target="_blank" rel="noopener">
          Open the embedded player ↗
        </a>
      </div>
      <p role="status" aria-label="Copy result" className="hint">
        {copied}
      </p>
    </section>
  );
}
