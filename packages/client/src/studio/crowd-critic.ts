import { criticModelSchema, DEFAULT_NATURALNESS_WEIGHT, type CriticModel, type CriticStatus } from '@crowdanim/core/schema';
import { useCallback, useEffect, useRef, useState } from 'react';
import { ApiError } from '../api/client';
import { getCriticStatus, getNewestCritic, type CrowdCritic } from '../api/critic';
import type { FormDraft } from './form-model';

/**
 * "Naturalness from the crowd": the server's newest critic (trained by the
 * server itself from the crowd's ratings) put into the draft's
 * `fitness.critic`, with `weights.naturalness`. The run's config then
 * carries the critic by id and content, so publishing works as for any
 * config: the server re-simulates with that very model.
 */

/** The naturalness weight the control starts with: core's default, which explains the figure. */
export const CROWD_CRITIC_WEIGHT = String(DEFAULT_NATURALNESS_WEIGHT);

export type CrowdCriticSource =
  | { phase: 'loading' }
  | { phase: 'failed'; message: string }
  | { phase: 'ready'; status: CriticStatus; critic: CrowdCritic | null };

export interface CrowdCriticState {
  source: CrowdCriticSource;
  /** A fetch is under way (the first one, or a Refresh); the last answer stays shown meanwhile. */
  refreshing: boolean;
  refresh(): void;
}

function describe(error: unknown): string {
  if (error instanceof ApiError) return error.summary;
  return error instanceof Error ? error.message : String(error);
}

/** GET /api/critic/status, then GET /api/critic when the status names a critic. */
export async function loadCrowdCritic(signal?: AbortSignal): Promise<CrowdCriticSource> {
  const status = await getCriticStatus(signal);
  const critic = status.critic ? await getNewestCritic(signal) : null;
  return { phase: 'ready', status, critic };
}

/** The crowd's critic as the studio sees it: fetched on mount and on refresh(). */
export function useCrowdCritic(): CrowdCriticState {
  const [source, setSource] = useState<CrowdCriticSource>({ phase: 'loading' });
  const [refreshing, setRefreshing] = useState(true);
  const inFlight = useRef<AbortController | null>(null);

  const refresh = useCallback(() => {
    inFlight.current?.abort();
    const controller = new AbortController();
    inFlight.current = controller;
    setRefreshing(true);
    loadCrowdCritic(controller.signal).then(
      (next) => {
        if (controller.signal.aborted) return;
        setSource(next);
        setRefreshing(false);
      },
      (error: unknown) => {
        if (controller.signal.aborted) return;
        setSource({ phase: 'failed', message: describe(error) });
        setRefreshing(false);
      },
    );
  }, []);

  useEffect(() => {
    refresh();
    return () => inFlight.current?.abort();
  }, [refresh]);

  return { source, refreshing, refresh };
}

/** A critic value's model id ("critic-3"), when it has one. */
export function criticIdOf(critic: unknown): string | undefined {
  const id = critic !== null && typeof critic === 'object' ? (critic as { id?: unknown }).id : undefined;
  return typeof id === 'string' ? id : undefined;
}

/** Whether a draft's critic is this model: the same id and the same content (what the config would carry). */
export function sameCritic(critic: unknown, model: CriticModel): boolean {
  const parsed = criticModelSchema.safeParse(critic);
  if (!parsed.success) return false;
  const key = (m: CriticModel) => JSON.stringify([m.format, m.featureVersion, m.id, m.hidden, m.mean, m.scale, m.weights]);
  return key(parsed.data) === key(model);
}

/** The draft with the crowd's critic and `weights.naturalness` = weight. */
export function withCrowdCritic(draft: FormDraft, model: CriticModel, weight: string): FormDraft {
  return { ...draft, critic: model, weights: { ...draft.weights, naturalness: weight } };
}

/** The draft without a critic and with the naturalness weight back to the preset's (blank). */
export function withoutCritic(draft: FormDraft): FormDraft {
  return { ...draft, critic: undefined, weights: { ...draft.weights, naturalness: '' } };
}

const plural = (n: number, one: string, many = `${one}s`) => `${n} ${n === 1 ? one : many}`;

/** "just now", "40 seconds ago", "4 minutes ago", "2 hours ago", "3 days ago"; "at an unknown time" for a bad date. */
export function ageInWords(iso: string, now: number): string {
  const then = Date.parse(iso);
  if (Number.isNaN(then)) return 'at an unknown time';
  const seconds = Math.max(0, Math.floor((now - then) / 1000));
  if (seconds < 10) return 'just now';
  if (seconds < 60) return `${plural(seconds, 'second')} ago`;
  const minutes = Math.floor(seconds / 60);
  if (minutes < 60) return `${plural(minutes, 'minute')} ago`;
  const hours = Math.floor(minutes / 60);
  if (hours < 24) return `${plural(hours, 'hour')} ago`;
  return `${plural(Math.floor(hours / 24), 'day')} ago`;
}

const percent = (x: number) => `${Math.round(x * 100)}%`;

/** "Critic #3 (critic-3): held-out AUC 0.85, accuracy 78% (5 folds), from 240 ratings of 31 solutions; trained 4 minutes ago." */
export function criticFigures(critic: CrowdCritic, now: number): string {
  const { auc, accuracy, folds } = critic.metrics;
  const aucText = auc === null ? 'held-out AUC – (the crowd gave one class only)' : `held-out AUC ${auc.toFixed(2)}`;
  return (
    `Critic #${critic.id} (${critic.model.id}): ${aucText}, accuracy ${percent(accuracy)} (${plural(folds, 'fold')}), ` +
    `from ${plural(critic.ratings, 'rating')} of ${plural(critic.solutions, 'solution')}; trained ${ageInWords(critic.createdAt, now)}.`
  );
}

/** When the server retrains next, or why it will not. */
export function retrainText(retrain: CriticStatus['retrain']): string {
  if (retrain.running) return 'The server is training a critic now.';
  if (!retrain.enabled) return 'Automatic retraining is off on this server (an admin can start one).';
  if (retrain.solutionsNeeded > 0) {
    return `${plural(retrain.solutionsNeeded, 'more solution')} need${retrain.solutionsNeeded === 1 ? 's' : ''} ${plural(retrain.minVotes, 'vote')} each first.`;
  }
  return retrain.ratingsNeeded > 0 ? `It retrains by itself after ${plural(retrain.ratingsNeeded, 'more new rating')}.` : 'It retrains with the next rating.';
}

/**
 * Why there is no critic to use yet, from the status's retraining figures, e.g.
 * "No critic yet: 12 more solutions need 3 votes each; the server trains one by itself after 200 new ratings (150 to go)."
 */
export function noCriticText(status: CriticStatus): string {
  const r = status.retrain;
  const last = status.lastTraining;
  const lastText =
    last && (last.outcome === 'rejected' || last.outcome === 'failed') ? ` The last training ${last.outcome === 'failed' ? 'failed' : 'was rejected'}${last.reason ? `: ${last.reason}` : ''}.` : '';
  if (r.running) return 'No critic yet: the server is training one now.';
  const parts: string[] = [];
  if (r.solutionsNeeded > 0) {
    parts.push(`${plural(r.solutionsNeeded, 'more solution')} need${r.solutionsNeeded === 1 ? 's' : ''} ${plural(r.minVotes, 'vote')} each`);
  } else {
    parts.push(`${plural(r.labelledSolutions, 'solution')} ${r.labelledSolutions === 1 ? 'has' : 'have'} ${plural(r.minVotes, 'vote')} or more`);
  }
  if (!r.enabled) parts.push('automatic training is off on this server (an admin can start one)');
  else if (r.ratingsNeeded > 0) parts.push(`the server trains one by itself after ${plural(r.everyRatings, 'new rating')} (${r.ratingsNeeded} to go)`);
  else parts.push(r.solutionsNeeded > 0 ? `the server trains one by itself once they have` : 'the server trains one with the next rating');
  return `No critic yet: ${parts.join('; ')}.${lastText}`;
}
