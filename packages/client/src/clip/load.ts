import { decodeClip } from '@crowdanim/core/clip';
import { getClipBytes, getSolution } from '../api/client';
import { customSkeleton } from './custom-skeleton';
import { makeScene, skeletonForClip, specMatchesClip, type Scene } from './scene';

/**
 * A solution's clip as a drawable scene. The skeleton comes from `config`
 * when given; otherwise from the built-ins, and only when the clip's bodies
 * match none of them (a custom skeleton) from the solution's stored config.
 */
export async function loadSolutionScene(id: number | string, config?: unknown, signal?: AbortSignal): Promise<Scene> {
  return sceneOfClipBytes(await getClipBytes(id, signal), id, config, signal);
}

/** The scene of clip bytes already fetched (the rating page starts the fetch before its code has loaded). */
export async function sceneOfClipBytes(bytes: Uint8Array, id: number | string, config?: unknown, signal?: AbortSignal): Promise<Scene> {
  const clip = decodeClip(bytes);
  let spec = skeletonForClip(clip, config, await customSkeleton(config));
  if (!specMatchesClip(spec, clip) && config === undefined) {
    const detail = await getSolution(id, signal);
    spec = skeletonForClip(clip, detail.config, await customSkeleton(detail.config));
  }
  return makeScene(clip, spec);
}
