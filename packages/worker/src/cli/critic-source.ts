/**
 * Where `pnpm batch --critic` (and `pnpm crowd:loop`) get a naturalness
 * critic: a server (its newest, GET {URL}/api/critic), one stored critic
 * (a URL ending in /api/critic/N), or a JSON file holding a CriticReport
 * (with `model`) or a bare CriticModel. Anything that is not a critic this
 * build can score with is a CriticInputError (the CLI exits with 2).
 */
import { readFileSync } from 'node:fs';
import { criticReportSchema, type CriticReport, type CriticStatus } from '@crowdanim/core/api';
import { criticModelSchema, FEATURE_VERSION, formatZodIssues, type CriticModel, type ExperimentConfig } from '@crowdanim/core/sim';
import { fetchCriticReport, fetchCriticStatus, isServerAnswer } from './server-api.js';

/** The critic given is unusable: not one, of other motion features, unknown, or the server has none yet. */
export class CriticInputError extends Error {
  override readonly name = 'CriticInputError';
}

export interface CriticSummary {
  id: number;
  createdAt: string;
  ratings: number;
  solutions: number;
  metrics: { auc: number | null; accuracy: number };
}

const summaryOf = (report: CriticReport): CriticSummary => ({
  id: report.id,
  createdAt: report.createdAt,
  ratings: report.ratings,
  solutions: report.solutions,
  metrics: { auc: report.metrics.auc, accuracy: report.metrics.accuracy },
});

export interface LoadedCritic {
  model: CriticModel;
  /** The server's report around it (id, metrics, ratings), when it came with one. */
  report: CriticSummary | null;
  /** Where it came from, as given. */
  source: string;
}

/** Checks a model, with a message that names what is wrong (a critic of other motion features first). */
export function parseCriticModel(input: unknown, where: string): CriticModel {
  const version = (input as { featureVersion?: unknown } | null)?.featureVersion;
  if (typeof version === 'number' && version !== FEATURE_VERSION) {
    throw new CriticInputError(`${where}: the critic reads motion features version ${version}, this build computes version ${FEATURE_VERSION} (train a new critic)`);
  }
  const parsed = criticModelSchema.safeParse(input);
  if (!parsed.success) {
    throw new CriticInputError(`${where}: not a critic model (${formatZodIssues(parsed.error)})`);
  }
  return parsed.data;
}

/** A --critic URL as the server base and the report's path: a base URL means the newest (/api/critic); …/api/critic/N one stored critic. */
export function criticUrl(text: string): { base: string; id: number | null } {
  const url = new URL(text);
  const match = /^(.*?)\/api\/critic(?:\/(\d+))?\/?$/.exec(url.pathname);
  const prefix = match ? match[1]! : url.pathname.replace(/\/+$/, '');
  const base = `${url.origin}${prefix}`;
  return { base, id: match?.[2] !== undefined ? Number(match[2]) : null };
}

/** What the server still waits for before its first critic, in words. */
export function missingCriticText(status: CriticStatus): string {
  const r = status.retrain;
  const parts = [
    `${r.labelledSolutions} labelled solutions (${r.minVotes}+ votes each) of the ${r.minSolutions} a critic needs` + (r.solutionsNeeded > 0 ? `: ${r.solutionsNeeded} more` : ''),
    r.enabled ? `${r.ratingsNeeded} more ratings before it retrains by itself (every ${r.everyRatings})` : 'automatic retraining is off (CROWDANIM_CRITIC_RETRAIN_RATINGS=0)',
  ];
  if (r.running) parts.push('a training is under way');
  return parts.join('; ');
}

async function fromServer(text: string): Promise<LoadedCritic> {
  const { base, id } = criticUrl(text);
  let report: CriticReport;
  try {
    report = await fetchCriticReport(base, id);
  } catch (error) {
    if (!isServerAnswer(error) || error.status !== 404) throw error;
    if (id !== null) throw new CriticInputError(`--critic ${text}: the server has no critic ${id} (${error.code}: ${error.message})`);
    let missing = '';
    try {
      missing = `: ${missingCriticText(await fetchCriticStatus(base))}`;
    } catch {
      // An older server without /api/critic/status: say only that there is none.
    }
    throw new CriticInputError(`--critic ${text}: the server has no critic yet${missing}`);
  }
  return { model: parseCriticModel(report.model, `--critic ${text}`), report: summaryOf(report), source: text };
}

function fromFile(path: string, shown: string): LoadedCritic {
  let body: unknown;
  try {
    body = JSON.parse(readFileSync(path, 'utf8'));
  } catch (error) {
    const code = (error as NodeJS.ErrnoException).code;
    throw new CriticInputError(`--critic ${shown}: ${code ? `cannot read the file (${code})` : `not valid JSON (${(error as Error).message})`}`);
  }
  if (body !== null && typeof body === 'object' && 'model' in body) {
    // A saved GET /api/critic answer; a file with only `model` is fine too.
    const report = criticReportSchema.safeParse(body);
    return { model: parseCriticModel(body.model, `--critic ${shown}`), report: report.success ? summaryOf(report.data) : null, source: shown };
  }
  return { model: parseCriticModel(body, `--critic ${shown}`), report: null, source: shown };
}

/** A critic from a server URL or a file (`path` is the file as resolved, `text` as given). */
export async function loadCritic(text: string, path: string = text): Promise<LoadedCritic> {
  return /^https?:\/\//i.test(text) ? fromServer(text) : fromFile(path, text);
}

/**
 * The config with the critic in `fitness.critic` and `naturalness` weighted
 * `weight`; with `fullAt`, the critic's score counts in full only from that
 * many metres on (fitness.naturalnessFullAt).
 */
export function withCritic(config: Record<string, unknown> | ExperimentConfig, model: CriticModel, weight: number, fullAt?: number): Record<string, unknown> {
  const fitness = { ...((config.fitness as Record<string, unknown> | undefined) ?? {}) };
  const weights = { ...((fitness.weights as Record<string, unknown> | undefined) ?? {}), naturalness: weight };
  return { ...config, fitness: { ...fitness, weights, critic: model, ...(fullAt !== undefined ? { naturalnessFullAt: fullAt } : {}) } };
}

/** One line about the critic in use. */
export function describeCritic(critic: LoadedCritic, weight: number): string {
  const r = critic.report;
  const figures = r ? `, 5-fold AUC ${r.metrics.auc === null ? 'n/a' : r.metrics.auc.toFixed(3)}, ${r.solutions} solutions, ${r.ratings} ratings` : '';
  return `critic: ${critic.model.id} from ${critic.source}${figures}; naturalness weight ${weight}`;
}
