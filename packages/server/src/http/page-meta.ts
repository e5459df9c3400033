import { ApiError } from '../errors.js';
import type { SolutionService } from '../services/solutions.js';
import { POSTER } from '../services/poster.js';

const escape = (text: string) => text.replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;').replace(/>/g, '&gt;');

/**
 * Open Graph and Twitter card tags for a page that shows one solution
 * (/solutions/:id, /embed/:id), so a shared link previews the motion with
 * its poster. Undefined for any other page or an unknown solution (the
 * client then says "not found" itself).
 */
export async function solutionPageMeta(solutions: SolutionService, path: string, origin: string): Promise<string | undefined> {
  const match = /^\/(solutions|embed)\/([1-9][0-9]{0,14})\/?$/.exec(path);
  if (!match) return undefined;
  const id = Number(match[2]);
  let detail;
  try {
    detail = await solutions.get(id);
  } catch (error) {
    if (error instanceof ApiError && error.status === 404) return undefined;
    throw error;
  }
  if (detail.hidden) return undefined;
  const distance = detail.terms.distance;
  const motion = typeof distance === 'number' ? `${distance.toFixed(1)} m forward` : `fitness ${detail.fitness.toFixed(2)}`;
  const crowd = detail.votes === 0 || detail.average === null ? 'not rated yet' : `${Math.round(detail.average * 100)}% of ${detail.votes} rater${detail.votes === 1 ? '' : 's'} call it natural`;
  const title = `crowdanim solution ${id}: ${detail.skeleton}`;
  const description = `A physically simulated ${detail.skeleton.replace(/-v\d+$/, '')}, evolved: ${motion}; ${crowd}.`;
  const url = `${origin}/solutions/${id}`;
  const image = `${origin}/api/solutions/${id}/poster.png`;
  const tags: [string, string, string][] = [
    ['property', 'og:type', 'website'],
    ['property', 'og:site_name', 'crowdanim'],
    ['property', 'og:title', title],
    ['property', 'og:description', description],
    ['property', 'og:url', url],
    ['property', 'og:image', image],
    ['property', 'og:image:width', String(POSTER.width)],
    ['property', 'og:image:height', String(POSTER.height)],
    ['property', 'og:image:alt', `One frame of the ${detail.skeleton} solution's motion`],
    ['name', 'twitter:card', 'summary_large_image'],
    ['name', 'twitter:title', title],
    ['name', 'twitter:description', description],
    ['name', 'twitter:image', image],
  ];
  return tags.map(([attribute, key, value]) => `<meta ${attribute}="${key}" content="${escape(value)}" />`).join('\n    ');
}
