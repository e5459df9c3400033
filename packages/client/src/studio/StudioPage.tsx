import { decodeClip } from '@crowdanim/core/clip';
import { describeCrowdSeeds, describeGait, parseExperimentConfig, resolveExperiment, WALKING_PRESETS } from '@crowdanim/core/schema';
import { memo, useCallback, useEffect, useMemo, useState, useSyncExternalStore, type ChangeEvent } from 'react';
import { ApiError, publishSolution } from '../api/client';
import { ClipPlayer } from '../clip/ClipPlayer';
import { makeScene, type Scene } from '../clip/scene';
import { downloadJson } from '../download';
import { GaitReportView } from '../gait/GaitReport';
import { Link, navigate, useLocation } from '../router';
import { readJson, STORAGE_KEYS, writeJson } from '../storage';
import { bestEpisodeFacts, bestSummary, scenarioLines } from './best-summary';
import { BestFiles } from './BestFiles';
import { readResultFile, replayInWorker, type OpenedResult } from './opened-result';
import type { BestSource } from './run-files';
import { RunCharts as PlainRunCharts } from './Charts';
import { ConfigForm as PlainConfigForm } from './ConfigForm';
import { crowdSeededPopulation, fetchCrowdSeeds, fetchSolutionCharacter, fetchSolutionSeed } from './crowd';
import { useCrowdCritic, type CrowdCriticState } from './crowd-critic';
import { CUSTOM, defaultDraft, draftFromConfig, evaluateDraft, type FormDraft } from './form-model';
import { StudioRunner, type RunSnapshot } from './runner';

/** One runner per page load: a run goes on while the user visits the gallery, and is restored after a reload. */
const runner = new StudioRunner();
runner.restore();
if (typeof window !== 'undefined') window.addEventListener('pagehide', () => runner.flush());

const CROWD_SEEDS = 8;

// Per-generation updates re-render only what changed: the form and the charts are memoised.
const ConfigForm = memo(PlainConfigForm);
const RunCharts = memo(PlainRunCharts);

function describe(error: unknown): string {
  if (error instanceof ApiError) return error.summary;
  return error instanceof Error ? error.message : String(error);
}

function initialDraft(): FormDraft {
  const stored = readJson<unknown>(STORAGE_KEYS.studioConfig);
  return stored ? draftFromConfig(stored) : defaultDraft();
}

type PublishState = { kind: 'none' } | { kind: 'pending' } | { kind: 'ok'; id: number } | { kind: 'rejected'; text: string } | { kind: 'failed'; text: string };

function statusText(s: RunSnapshot, fallbackGenerations: number | undefined): string {
  const total = s.status === 'idle' ? (fallbackGenerations ?? 0) : s.generations;
  return `Generation ${s.generation} of ${total} — ${s.status}`;
}

function useBestScene(s: RunSnapshot): Scene | null {
  return useMemo(() => {
    if (!s.bestClip || !s.config) return null;
    try {
      return makeScene(decodeClip(s.bestClip), resolveExperiment(s.config).skeleton);
    } catch {
      return null;
    }
  }, [s.bestClip, s.config]);
}

/** The optimisation studio (a lazily loaded chunk: core/sim, the worker pool, uPlot). */
export default function StudioPage() {
  const snapshot = useSyncExternalStore(runner.subscribe, runner.getSnapshot);
  const { search } = useLocation();
  const from = search.get('from');
  const character = search.get('character');
  const [draft, setDraft] = useState<FormDraft>(initialDraft);
  const [parentId, setParentId] = useState<number | null>(null);
  const [notice, setNotice] = useState<string | null>(null);
  const [problem, setProblem] = useState<string | null>(null);
  // Loading ?from=<id> disables the form, so nothing typed meanwhile is overwritten.
  const [busy, setBusy] = useState(() => Boolean(from) || Boolean(character));
  const [publish, setPublish] = useState<PublishState>({ kind: 'none' });
  const evaluated = useMemo(() => evaluateDraft(draft), [draft]);
  const scene = useBestScene(snapshot);
  const bestTerms = snapshot.best?.terms;
  const gait = useMemo(() => {
    if (!scene || !snapshot.config || !bestTerms) return null;
    const skeleton = resolveExperiment(snapshot.config).skeleton;
    return scene.clip.bodyNames.length === skeleton.bodies.length ? describeGait(scene.clip, skeleton, { terms: bestTerms }) : null;
  }, [scene, snapshot.config, bestTerms]);
  // "Naturalness from the crowd": the server's newest critic, asked for when the studio opens (and on Refresh).
  const { source: criticSource, refreshing: criticRefreshing, refresh: refreshCritic } = useCrowdCritic();
  const crowdCritic = useMemo<CrowdCriticState>(
    () => ({ source: criticSource, refreshing: criticRefreshing, refresh: refreshCritic }),
    [criticSource, criticRefreshing, refreshCritic],
  );

  // Workers load while the user edits the form, so Start answers at once.
  useEffect(() => {
    const id = setTimeout(() => runner.warm(), 0);
    return () => clearTimeout(id);
  }, []);

  // The last valid configuration survives a reload.
  useEffect(() => {
    if (evaluated.config) writeJson(STORAGE_KEYS.studioConfig, evaluated.config);
  }, [evaluated]);

  // /studio?from=<id>: that solution's config, with its genome in the initial population.
  useEffect(() => {
    if (!from) return;
    let cancelled = false;
    setBusy(true);
    setNotice(`Loading solution ${from}…`);
    fetchSolutionSeed(from).then(
      (seed) => {
        if (cancelled) return;
        setDraft(draftFromConfig(seed.config));
        setParentId(seed.id);
        setNotice(`Continuing from solution ${seed.id}: its genome is in the initial population. Press Start to evolve it further.`);
        setBusy(false);
      },
      (e: unknown) => {
        if (cancelled) return;
        setProblem(`Could not load solution ${from}: ${describe(e)}`);
        setNotice(null);
        setBusy(false);
      },
    );
    return () => {
      cancelled = true;
    };
  }, [from]);

  // /studio?character=<id>: that solution's skeleton as this draft's custom skeleton, the rest of the draft as it was.
  useEffect(() => {
    if (!character || from) return;
    let cancelled = false;
    setBusy(true);
    setNotice(`Loading the character of solution ${character}…`);
    fetchSolutionCharacter(character).then(
      (found) => {
        if (cancelled) return;
        setDraft((d) => ({ ...d, skeleton: CUSTOM, customSkeleton: found.skeletonJson, initialPopulation: [] }));
        setParentId(null);
        setNotice(`Using the character of solution ${found.id} (${found.name}). Open the skeleton editor to change it, or press Start.`);
        setBusy(false);
      },
      (e: unknown) => {
        if (cancelled) return;
        setProblem(`Could not load solution ${character}: ${describe(e)}`);
        setNotice(null);
        setBusy(false);
      },
    );
    return () => {
      cancelled = true;
    };
  }, [character, from]);

  const changeDraft = useCallback((next: FormDraft) => {
    if (next.initialPopulation.length === 0) setParentId(null);
    setDraft(next);
  }, []);

  const running = snapshot.status === 'running';
  const paused = snapshot.status === 'paused';
  const active = running || paused;
  const canStart = Boolean(evaluated.config) && !snapshot.live && !busy;

  const start = () => {
    if (!evaluated.config || snapshot.live) return;
    setProblem(null);
    setPublish({ kind: 'none' });
    try {
      runner.start(evaluated.config, { parentId });
    } catch (e) {
      setProblem(describe(e));
    }
  };

  const seedFromCrowd = async () => {
    const config = evaluated.config;
    if (!config || snapshot.live) return;
    setBusy(true);
    setProblem(null);
    setPublish({ kind: 'none' });
    setNotice('Asking the server for the top-rated solutions of this skeleton and network…');
    try {
      const seeds = await fetchCrowdSeeds(config, Math.min(CROWD_SEEDS, config.population));
      // The crowd's genomes first (best rated first), then the config's own, so a full population keeps the crowd's.
      const merged = crowdSeededPopulation(config, seeds);
      const seeded = parseExperimentConfig({ ...config, initialPopulation: merged });
      setDraft((d) => ({ ...d, initialPopulation: merged }));
      const own = new Set(config.initialPopulation);
      const added = merged.filter((genome) => !own.has(genome)).length;
      const note =
        seeds.ids.length > 0
          ? `Seeded from the crowd: ${added} distinct genome${added === 1 ? '' : 's'} from the top-rated solutions ${seeds.ids.join(', ')}, placed first (${describeCrowdSeeds(seeds)}).`
          : `No compatible solutions on the server yet (${describeCrowdSeeds(seeds)}): the run starts from random genomes.`;
      setNotice(note);
      runner.start(seeded, { parentId, note });
    } catch (e) {
      setNotice(null);
      setProblem(`Seed from crowd failed: ${describe(e)}`);
    } finally {
      setBusy(false);
    }
  };

  const publishBest = async () => {
    const best = snapshot.best;
    const config = snapshot.config;
    if (!best || !config) return;
    setPublish({ kind: 'pending' });
    try {
      const result = await publishSolution({
        config: { ...config, initialPopulation: [] },
        genome: best.genome,
        fitness: best.fitness,
        generation: best.generation,
        source: 'browser',
        ...(snapshot.parentId !== null ? { parentId: snapshot.parentId } : {}),
      });
      setPublish({ kind: 'ok', id: result.id });
    } catch (e) {
      if (e instanceof ApiError && e.status >= 400 && e.status < 500) setPublish({ kind: 'rejected', text: `Rejected: ${e.code}: ${e.message}` });
      else setPublish({ kind: 'failed', text: `Publishing failed: ${describe(e)}` });
    }
  };

  const saveConfiguration = () => downloadJson('crowdanim-config.json', evaluated.config ?? evaluated.input);

  // The live run's best, as files (its clip once the evaluation workers have recorded this best's).
  const liveSource = useMemo<BestSource | null>(() => {
    const { best, config, bestClip, bestClipGenome, history } = snapshot;
    if (!best || !config || !bestClip || bestClipGenome !== best.genome) return null;
    return { config, best, history: [...history], top: [best], clip: bestClip, gait, name: `crowdanim-studio-${resolveExperiment(config).skeleton.id}-seed${config.seed}` };
  }, [snapshot, gait]);

  // "Open a run result": a result file's config in the form (its best in the initial population), its best replayed in a worker.
  const [opened, setOpened] = useState<OpenedResult | null>(null);
  const openResult = async (e: ChangeEvent<HTMLInputElement>) => {
    const input = e.currentTarget;
    const file = input.files?.[0];
    if (!file) return;
    const text = await file.text();
    input.value = '';
    const read = readResultFile(text, file.name);
    if ('error' in read) {
      setProblem(`Open a run result: ${read.error}.`);
      return;
    }
    setProblem(null);
    setNotice(`Replaying the best of ${file.name}…`);
    try {
      const { clip, fitness } = await replayInWorker(read.config, read.result.best.genome);
      setOpened({ fileName: file.name, config: read.config, result: read.result, clip });
      setParentId(null);
      setDraft(draftFromConfig({ ...read.config, initialPopulation: [read.result.best.genome] }));
      const same = fitness === read.result.best.fitness;
      setNotice(
        `Opened ${file.name}: its best (generation ${read.result.best.generation}, fitness ${read.result.best.fitness.toFixed(3)}) plays below${same ? ', replayed to the same fitness' : `; replayed here it scores ${fitness.toFixed(3)} (the file says ${read.result.best.fitness.toFixed(3)})`}. Its config is in the form, its best in the initial population.`,
      );
    } catch (error) {
      setNotice(null);
      setProblem(`Open a run result: ${file.name}: its best could not be replayed: ${(error as Error).message}.`);
    }
  };
  const openedScene = useMemo(() => (opened ? makeScene(decodeClip(opened.clip), resolveExperiment(opened.config).skeleton) : null), [opened]);
  const openedSource = useMemo<BestSource | null>(
    () =>
      opened
        ? {
            config: opened.config,
            best: opened.result.best,
            history: opened.result.history,
            top: opened.result.top,
            clip: opened.clip,
            gait: (opened.result.gait ?? null) as BestSource['gait'],
            name: opened.fileName.replace(/(-result)?\.json$/i, ''),
          }
        : null,
    [opened],
  );

  const loadConfiguration = async (e: ChangeEvent<HTMLInputElement>) => {
    const input = e.currentTarget;
    const file = input.files?.[0];
    if (!file) return;
    const content = await file.text();
    input.value = '';
    let value: unknown;
    try {
      value = JSON.parse(content);
    } catch (error) {
      setProblem(`Load configuration: ${file.name} is not JSON (${(error as Error).message}).`);
      return;
    }
    // A batch result or checkpoint file holds its config under "config".
    const candidate = value as { config?: unknown; skeleton?: unknown };
    const config = candidate && typeof candidate === 'object' && candidate.config && candidate.skeleton === undefined ? candidate.config : value;
    setProblem(null);
    setParentId(null);
    setDraft(draftFromConfig(config));
    setNotice(`Loaded ${file.name}.`);
  };

  const last = snapshot.history[snapshot.history.length - 1];
  const bestInWords = snapshot.best && snapshot.config ? bestSummary(bestEpisodeFacts(snapshot.best, snapshot.bestEpisode, snapshot.config)) : null;
  const perScenario = snapshot.config ? scenarioLines(snapshot.config, snapshot.best, snapshot.bestScenarios) : null;
  const invalidCount = Object.values(evaluated.errors).reduce((n, list) => n + (list?.length ?? 0), 0);

  return (
    <section className="page studio-page" aria-labelledby="studio-title">
      <h1 id="studio-title">Studio</h1>
      <div className="toolbar" role="group" aria-label="Run controls">
        <button type="button" className="primary" onClick={start} disabled={!canStart} aria-describedby={evaluated.config ? undefined : 'start-blocked'}>
          Start
        </button>
        <button type="button" onClick={() => runner.pause()} disabled={!running}>
          Pause
        </button>
        <button type="button" onClick={() => runner.resume()} disabled={!paused || !snapshot.resumable}>
          Resume
        </button>
        <button type="button" onClick={() => runner.stop()} disabled={!active}>
          Stop
        </button>
        <button type="button" onClick={() => void seedFromCrowd()} disabled={!canStart}>
          Seed from crowd
        </button>
        <button type="button" onClick={() => void publishBest()} disabled={!snapshot.best || publish.kind === 'pending'}>
          Publish best
        </button>
        <button
          type="button"
          disabled={!snapshot.best || running}
          title={running ? 'pause or stop the run first' : undefined}
          onClick={() => {
            // The play page reads the run from storage: write the newest state first.
            runner.flush();
            navigate('/play/studio');
          }}
        >
          Play live
        </button>
      </div>
      <p className="run-status" role="status" aria-label="Run status">
        {statusText(snapshot, evaluated.config?.generations)}
      </p>
      {!evaluated.config ? (
        <p className="hint" id="start-blocked">
          {invalidCount} field{invalidCount === 1 ? '' : 's'} to fix before a run can start
          {evaluated.errors.customSkeleton?.[0] ? `; the skeleton: ${evaluated.errors.customSkeleton[0]}` : ''}.
        </p>
      ) : null}
      {notice || snapshot.note ? (
        <p className="notice" role="status" aria-label="Studio message">
          {notice ?? snapshot.note}
        </p>
      ) : null}
      {problem || snapshot.error ? (
        <p className="error" role="alert">
          {problem ?? `The run failed: ${snapshot.error}`}
        </p>
      ) : null}

      <div className="studio-grid">
        <div className="studio-results">
          <ClipPlayer scene={scene} label="Best animation" info placeholder="The best animation appears after the first generation." />
          <dl className="facts run-facts">
            <div className="fact">
              <dt>What the best did</dt>
              <dd data-testid="best-summary">{bestInWords ?? '–'}</dd>
            </div>
            {gait ? (
              <div className="fact">
                <dt>Gait of the best</dt>
                <dd>
                  <GaitReportView report={gait} walking={WALKING_PRESETS.has(snapshot.config?.fitness.preset ?? '')} label="Gait of the best" />
                </dd>
              </div>
            ) : null}
            {snapshot.config?.scenarios ? (
              <div className="fact">
                <dt>Per scenario</dt>
                <dd>
                  {perScenario ? (
                    <ul className="scenario-results" aria-label="Per-scenario fitness">
                      {perScenario.map((line, i) => (
                        <li key={i}>{line}</li>
                      ))}
                    </ul>
                  ) : snapshot.best ? (
                    'replaying the best in each scenario…'
                  ) : (
                    '–'
                  )}
                </dd>
              </div>
            ) : null}
            <div className="fact">
              <dt>Best fitness</dt>
              <dd>{snapshot.best ? snapshot.best.fitness.toFixed(3) : '–'}</dd>
            </div>
            <div className="fact">
              <dt>Mean (last generation)</dt>
              <dd>{last ? last.mean.toFixed(3) : '–'}</dd>
            </div>
            <div className="fact">
              <dt>Evaluations</dt>
              <dd>{last ? last.evaluations : 0}</dd>
            </div>
            <div className="fact">
              <dt>Workers</dt>
              <dd>{snapshot.workers}</dd>
            </div>
          </dl>
          <p className="publish-result" role="status" aria-label="Publish result">
            {publish.kind === 'pending' ? 'Publishing: the server re-simulates the best…' : null}
            {publish.kind === 'ok' ? (
              <>
                Published as <Link to={`/solutions/${publish.id}`}>solution {publish.id}</Link>
              </>
            ) : null}
            {publish.kind === 'rejected' || publish.kind === 'failed' ? publish.text : null}
          </p>
          <BestFiles source={liveSource} />
          {opened && openedScene ? (
            <section className="opened-result" aria-labelledby="opened-result-title">
              <h2 id="opened-result-title">Opened run result: {opened.fileName}</h2>
              <ClipPlayer scene={openedScene} label="Best of the opened run result" controls />
              <p className="hint">
                {openedScene.character}: generation {opened.result.best.generation}, fitness {opened.result.best.fitness.toFixed(3)}, {opened.result.history.length} generations in the file.
              </p>
              <BestFiles source={openedSource} label="Files of the opened result" />
            </section>
          ) : null}
          <RunCharts history={snapshot.history} population={snapshot.population} rates={snapshot.rates} />
        </div>

        <div className="studio-config">
          <h2>Configuration</h2>
          <div className="file-actions">
            <button type="button" onClick={saveConfiguration}>
              Save configuration
            </button>
            <label className="button" htmlFor="load-configuration">
              Load configuration
            </label>
            <input id="load-configuration" type="file" accept="application/json,.json" className="file-input" onChange={(e) => void loadConfiguration(e)} />
            <label className="button" htmlFor="open-run-result">
              Open a run result
            </label>
            <input id="open-run-result" type="file" accept="application/json,.json" className="file-input" onChange={(e) => void openResult(e)} />
          </div>
          {active ? <p className="hint">The run uses the configuration it started with; changes here apply to the next run.</p> : null}
          <ConfigForm draft={draft} errors={evaluated.errors} onChange={changeDraft} disabled={busy} crowdCritic={crowdCritic} />
        </div>
      </div>
    </section>
  );
}
