import { bytesToGenome, cycleClip, describeGait, findCycle, FITNESS_TERM_IDS, type GaitCycle, parseExperimentConfig, resolveExperiment, WALKING_PRESETS, type FitnessTermId, type SkeletonSpec } from '@crowdanim/core/schema';
import { lazy, Suspense, useEffect, useMemo, useState } from 'react';
import { ApiError, genomeUrl, getGenomeBytes, getSolution } from '../api/client';
import type { SolutionCriticScore, SolutionDetail } from '../api/types';
import { ClipPlayer } from '../clip/ClipPlayer';
import { loadSolutionScene } from '../clip/load';
import type { Scene } from '../clip/scene';
import { downloadBlob } from '../download';
import { SharePanel } from '../export/SharePanel';
import { GaitReportView } from '../gait/GaitReport';
import { Link, navigate } from '../router';
import { formatDateTime, plural } from '../text/plural';
import { Badge, formatAverage, formatComparison, formatFitness, formatTally, formatVotes, formatWeighted, GlitchBadge } from './format';

/** The Export section (its options, plan and the export worker's client) is a chunk of its own: the rating pages never load it. */
const ExportPanel = lazy(() => import('../export/ExportPanel'));

function describe(error: unknown): string {
  if (error instanceof ApiError) return error.summary;
  return error instanceof Error ? error.message : String(error);
}

interface ConfigSummary {
  rows: [string, string][];
  weights: Partial<Record<FitnessTermId, number>>;
  skeleton: SkeletonSpec;
  /** The fitness preset the run optimised. */
  preset: string;
  /** The naturalness critic the config carries (fitness.critic): its model id and the naturalness weight. */
  critic: { id: string; weight: number } | null;
}

function summarise(config: unknown): ConfigSummary | null {
  try {
    const parsed = parseExperimentConfig(config);
    const resolved = resolveExperiment(parsed);
    const critic = parsed.fitness.critic ? { id: parsed.fitness.critic.id, weight: resolved.weights.naturalness ?? 0 } : null;
    return {
      weights: resolved.weights,
      skeleton: resolved.skeleton,
      preset: parsed.fitness.preset,
      critic,
      rows: [
        ['Skeleton', resolved.skeleton.id],
        ['Observation', parsed.observation],
        ['Network', resolved.layout.sizes.join(':')],
        ['Actuation', parsed.control.actuation === 'servo' ? `servo (gain ${parsed.control.servoGain} /s)` : parsed.control.actuation],
        // Only the gait observation reads the clock: elsewhere its value changes nothing.
        ...(parsed.observation === 'gait' ? ([['Clock', `${parsed.control.clockHz} Hz`]] as [string, string][]) : []),
        ['Fitness preset', parsed.fitness.preset],
        ...(critic ? ([['Naturalness critic', critic.id]] as [string, string][]) : []),
        ['Optimizer', `${parsed.optimizer.id} ${JSON.stringify(parsed.optimizer.params)}`],
        ['Noise', parsed.noise],
        ['Seed', String(parsed.seed)],
        ['Population', String(parsed.population)],
        ['Generations', String(parsed.generations)],
        ['Episode', `${parsed.episodeSeconds} s`],
        ['Config version', String(parsed.version)],
      ],
    };
  } catch {
    return null;
  }
}

/** "Critic #3 predicts 71% natural": the newest critic's score of the stored clip. */
export const criticPrediction = (critic: SolutionCriticScore): string => `Critic #${critic.criticId} predicts ${Math.round(critic.score * 100)}% natural`;

/** "Evolved with critic-3 (naturalness weight 0.5)": the critic the config's naturalness term scored with. */
export const evolvedWith = (critic: { id: string; weight: number }): string => `Evolved with ${critic.id} (naturalness weight ${critic.weight})`;

/** "Period 0.88 s, stride 1.05 m, seam 0.017 rad": the gait cycle's line, or why there is none. */
export function cycleLine(cycle: GaitCycle): string {
  if (!cycle.found) return `No gait cycle: ${cycle.message}`;
  const periods = cycle.periods === 1 ? '1 period' : `${cycle.periods} periods`;
  return `Period ${cycle.periodS.toFixed(2)} s, stride ${cycle.strideM.toFixed(2)} m, seam ${cycle.seamErrorRad.toFixed(3)} rad (${periods}, frames ${cycle.startFrame}–${cycle.endFrame})`;
}

/**
 * The scene that plays the cycle in a loop: its frames without the last,
 * which is the first pose again (shifted by the stride), so the wrap shows
 * no repeated frame; the camera follows the pelvis, so the jump back by the
 * stride at the wrap does not show on the character.
 */
function loopScene(scene: Scene, cycle: Extract<GaitCycle, { found: true }>): Scene {
  const frames = cycleClip(scene.clip, cycle, 'root').frames.slice(0, -1);
  return { ...scene, clip: { ...scene.clip, frames } };
}

/** One solution: its player, figures, lineage, downloads and "continue evolving". */
export function SolutionPage({ id }: { id: string }) {
  const [detail, setDetail] = useState<SolutionDetail | null>(null);
  const [scene, setScene] = useState<Scene | null>(null);
  const [error, setError] = useState<string | null>(null);
  const [exportState, setExportState] = useState<string | null>(null);
  const [playCycle, setPlayCycle] = useState(false);

  useEffect(() => {
    const controller = new AbortController();
    setPlayCycle(false);
    setDetail(null);
    setScene(null);
    setError(null);
    setExportState(null);
    (async () => {
      const found = await getSolution(id, controller.signal);
      setDetail(found);
      setScene(await loadSolutionScene(found.id, found.config, controller.signal));
    })().catch((e: unknown) => {
      if ((e as Error).name !== 'AbortError') setError(describe(e));
    });
    return () => controller.abort();
  }, [id]);

  // A data: URL (configs are small), so the link is a real link from the first render.
  const configUrl = useMemo(
    () => (detail ? `data:application/json;charset=utf-8,${encodeURIComponent(`${JSON.stringify(detail.config, null, 2)}\n`)}` : undefined),
    [detail],
  );

  const summary = useMemo(() => (detail ? summarise(detail.config) : null), [detail]);
  const gait = useMemo(() => {
    if (!detail || !scene || !summary || scene.clip.bodyNames.length !== summary.skeleton.bodies.length) return null;
    return describeGait(scene.clip, summary.skeleton, { terms: detail.terms });
  }, [detail, scene, summary]);
  // The same computation as GET /api/solutions/:id/cycle (core's findCycle on the stored clip), done here on the clip the page has.
  const cycle = useMemo(() => {
    if (!detail || !scene || !summary || scene.clip.bodyNames.length !== summary.skeleton.bodies.length) return null;
    return findCycle(scene.clip, summary.skeleton, { fell: (detail.terms.fell ?? 0) > 0 });
  }, [detail, scene, summary]);
  const shown = useMemo(() => (scene && playCycle && cycle?.found ? loopScene(scene, cycle) : scene), [scene, playCycle, cycle]);

  const exportController = async () => {
    if (!detail) return;
    setExportState('Building the tfjs model…');
    try {
      // tfjs is large: it loads only now, in its own chunk.
      const [{ exportController: build }, bytes] = await Promise.all([import('@crowdanim/core'), getGenomeBytes(detail.id)]);
      const layout = resolveExperiment(parseExperimentConfig(detail.config)).layout;
      const weightsFile = `solution-${detail.id}-weights.bin`;
      const exported = await build(layout, bytesToGenome(bytes), weightsFile);
      downloadBlob(`solution-${detail.id}-model.json`, new Blob([JSON.stringify(exported.modelJson)], { type: 'application/json' }));
      downloadBlob(weightsFile, new Blob([exported.weights as Uint8Array<ArrayBuffer>], { type: 'application/octet-stream' }));
      setExportState(`Saved solution-${detail.id}-model.json and ${weightsFile} (load with tf.loadLayersModel).`);
    } catch (e) {
      setExportState(`Export failed: ${describe(e)}`);
    }
  };

  if (error) {
    return (
      <section className="page">
        <h1>Solution {id}</h1>
        <p className="error" role="alert">
          {error}
        </p>
        <p>
          Back to the <Link to="/">gallery</Link>.
        </p>
      </section>
    );
  }

  return (
    <section className="page solution-page" aria-labelledby="solution-title">
      <h1 id="solution-title">Solution {id}</h1>
      {detail ? <p className="lead solution-character">{detail.character}</p> : <p role="status">Loading…</p>}
      <div className="solution-layout">
        <div className="solution-player">
          <ClipPlayer scene={shown} label={`Animation of solution ${id}`} controls info placeholder="Loading the animation…" />
          {cycle ? (
            <div className="cycle-toggle" role="group" aria-label="Play">
              <button type="button" aria-pressed={!playCycle} onClick={() => setPlayCycle(false)}>
                Whole clip
              </button>
              <button type="button" aria-pressed={playCycle} disabled={!cycle.found} onClick={() => setPlayCycle(true)}>
                Gait cycle (loop)
              </button>
            </div>
          ) : null}
        </div>
        {detail ? (
          <div className="solution-facts">
            <p className="rating-line">
              <span>{detail.average === null ? 'Average – (no votes yet)' : `Average ${formatAverage(detail.average)}`}</span>
              <span>{formatVotes(detail.votes)}</span>
              <Badge good={detail.good} />
              {detail.critic ? <span className="critic-prediction">{criticPrediction(detail.critic)}</span> : null}
            </p>
            {summary?.critic ? <p className="critic-evolved">{evolvedWith(summary.critic)}</p> : null}
            {detail.flagged ? (
              <p className="notice notice-warning" role="note">
                Flagged as a physics glitch by {plural(detail.glitchFlags, 'rater')}: it is left out of the gallery&apos;s default views.
              </p>
            ) : null}
            {detail.hidden ? (
              <p className="notice notice-warning" role="note">
                Hidden by an admin: it is not in the gallery and gets no rating tasks.
              </p>
            ) : null}
            <dl className="facts">
              <dt>Weighted estimate</dt>
              <dd>
                {formatWeighted(detail.weighted)}
                <span className="hint"> (votes weighted by each rater&apos;s fitted reliability)</span>
              </dd>
              {detail.comparison ? (
                <>
                  <dt>Pair comparisons</dt>
                  <dd>
                    Score {formatComparison(detail.comparison)} ({formatTally(detail.comparison)})
                    <span className="hint"> (Bradley–Terry, from &ldquo;which of these two looks more natural?&rdquo; votes)</span>
                  </dd>
                </>
              ) : null}
              <dt>Glitch flags</dt>
              <dd>
                {detail.glitchFlags} <GlitchBadge flags={detail.glitchFlags} flagged={detail.flagged} />
              </dd>
              <dt>Fitness</dt>
              <dd>{formatFitness(detail.fitness)}</dd>
              {cycle ? (
                <>
                  <dt>Loop</dt>
                  <dd>{cycleLine(cycle)}</dd>
                </>
              ) : null}
              <dt>Skeleton</dt>
              <dd>{detail.skeleton}</dd>
              <dt>Source</dt>
              <dd>
                {detail.source}
                {detail.generation !== null ? `, generation ${detail.generation}` : ''}
              </dd>
              <dt>Published</dt>
              <dd>
                <time dateTime={detail.createdAt}>{formatDateTime(detail.createdAt)}</time>
              </dd>
              <dt>Lineage</dt>
              <dd>
                {detail.parentId !== null ? (
                  <>
                    <Link to={`/solutions/${detail.parentId}`}>Parent</Link> (solution {detail.parentId})
                  </>
                ) : (
                  'no parent'
                )}
              </dd>
              <dt>Children</dt>
              <dd>
                {detail.children.length === 0 ? (
                  'none yet'
                ) : (
                  <ul className="inline-list" aria-label="Children">
                    {detail.children.map((child) => (
                      <li key={child}>
                        <Link to={`/solutions/${child}`}>Solution {child}</Link>
                      </li>
                    ))}
                  </ul>
                )}
              </dd>
            </dl>
            {gait ? <GaitReportView report={gait} walking={WALKING_PRESETS.has(summary?.preset ?? '')} /> : null}
            <div className="actions">
              <button type="button" className="primary" onClick={() => navigate(`/studio?from=${detail.id}`)}>
                Continue evolving from this
              </button>
              <button type="button" onClick={() => navigate(`/studio?character=${detail.id}`)}>
                Use this character
              </button>
              <button type="button" onClick={() => navigate(`/play/${detail.id}`)}>
                Play live
              </button>
            </div>
            <div className="downloads" role="group" aria-label="Downloads">
              <a className="button" href={configUrl} download={`solution-${detail.id}-config.json`}>
                Download config
              </a>
              <a className="button" href={genomeUrl(detail.id)} download={`solution-${detail.id}-genome.bin`}>
                Download genome
              </a>
              <button type="button" onClick={() => void exportController()}>
                Download controller (tfjs model)
              </button>
            </div>
            {exportState ? (
              <p role="status" aria-label="Export result">
                {exportState}
              </p>
            ) : null}
          </div>
        ) : null}
      </div>
      {detail ? (
        <div className="solution-exports">
          <Suspense fallback={<p className="hint">Loading the export options…</p>}>
            <ExportPanel key={detail.id} scene={scene} solution={detail.id} />
          </Suspense>
          <SharePanel solution={detail.id} cycle={cycle?.found ?? false} />
        </div>
      ) : null}
      {detail ? (
        <div className="solution-details">
          <div className="table-scroll" role="region" aria-label="Fitness terms" tabIndex={0}>
          <table className="terms">
            <caption>Fitness terms</caption>
            <thead>
              <tr>
                <th scope="col">Term</th>
                <th scope="col">Value</th>
                <th scope="col">Weight</th>
                <th scope="col">Contribution</th>
              </tr>
            </thead>
            <tbody>
              {FITNESS_TERM_IDS.filter((t) => t in detail.terms).map((term) => {
                const value = detail.terms[term]!;
                const weight = summary?.weights[term] ?? 0;
                return (
                  <tr key={term}>
                    <th scope="row">{term}</th>
                    <td>{formatFitness(value)}</td>
                    <td>{weight}</td>
                    <td>{weight === 0 ? '–' : formatFitness(weight * value)}</td>
                  </tr>
                );
              })}
            </tbody>
          </table>
          </div>
          <section aria-labelledby="config-title">
            <h2 id="config-title">Configuration</h2>
            {summary ? (
              <dl className="facts">
                {summary.rows.map(([k, v]) => (
                  <div key={k} className="fact">
                    <dt>{k}</dt>
                    <dd>{v}</dd>
                  </div>
                ))}
              </dl>
            ) : null}
            <details>
              <summary>Full configuration (JSON)</summary>
              <pre className="json">{JSON.stringify(detail.config, null, 2)}</pre>
            </details>
          </section>
        </div>
      ) : null}
    </section>
  );
}
