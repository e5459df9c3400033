import { decodeClip } from '@crowdanim/core/clip';
import { getClipBytes, getSolution } from '../api/client';
import { makeScene, skeletonForClip, specMatchesClip, type Scene } from './scene';

/**
 * A solution's clip as a drawable scene. The skeleton comes from `config`
 * when given; otherwise from the built-ins, and only when the clip's bodies
 * match none of them (a custom skeleton) from the solution's stored config.
 */
export async function loadSolutionScene(id: number | string, config?: unknown, signal?: AbortSignal): Promise<Scene> {
  const clip = decodeClip(await getClipBytes(id, signal));
  let spec = skeletonForClip(clip, config);
  if (!specMatchesClip(spec, clip) && config === undefined) {
    const detail = await getSolution(id, signal);
    spec = skeletonForClip(clip, detail.config);
  }
  return makeScene(clip, spec);
}
