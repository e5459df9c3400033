import { spawn } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { createServer as createHttpServer } from 'node:http';
import { createServer, type AddressInfo } from 'node:net';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { bytesToBase64, DEFAULT_NATURALNESS_WEIGHT, encodeGenome, FEATURE_COUNT } from '@crowdanim/core/sim';
import { afterAll, afterEach, describe, expect, it } from 'vitest';
import { judge as coinJudge } from '../../test/fixtures/coin-judge.js';
import { createPublisher } from '../cli/server-api.js';
import { loadCrowdLoop, newCrowdLoop, runCrowdLoop, takeCritic, type CrowdLoopSettings, type CrowdLoopState } from './loop.js';
import { startCrowdServer, type CrowdServer } from './server-process.js';
import { simulateCrowd } from './simulate.js';

const PACKAGE_DIR = new URL('../..', import.meta.url).pathname;
const LOOP_CLI = new URL('./loop-cli.ts', import.meta.url).pathname;
const EXPERIMENT = new URL('./experiment.ts', import.meta.url).pathname;
const CROWD_CLI = new URL('./crowd-cli.ts', import.meta.url).pathname;
const COIN_JUDGE = new URL('../../test/fixtures/coin-judge.ts', import.meta.url).pathname;
const TOKEN = 'loop-test-admin-token-0123';
const dir = mkdtempSync(join(tmpdir(), 'crowdanim-loop-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));

/** The loops below take some 30 s on an idle 2-core machine; several times that when it is shared. */
const HEAVY = { timeout: 300_000 };

const servers: CrowdServer[] = [];
afterEach(async () => {
  for (const server of servers.splice(0)) await server.stop();
});

/** A simulated-crowd server that trains a critic once 8 solutions have 2 votes (by itself every 8 ratings, or when asked). */
async function server(name: string): Promise<CrowdServer> {
  const s = await startCrowdServer({
    db: join(dir, `${name}.db`),
    votes: 2,
    env: { CROWDANIM_ADMIN_TOKEN: TOKEN, CROWDANIM_CRITIC_RETRAIN_RATINGS: '8', CROWDANIM_CRITIC_MIN_SOLUTIONS: '8', CROWDANIM_CRITIC_MIN_VOTES: '2' },
  });
  servers.push(s);
  return s;
}

const settings = (url: string, rounds: number): CrowdLoopSettings => ({
  server: url,
  seedSort: 'rating',
  rounds,
  generations: 2,
  publishTop: 5,
  votes: 2,
  waitMinutes: 2,
  seed: 5,
  naturalnessWeight: 0.5,
  crowdSeeds: 2,
  carry: 2,
  crowdScope: 'server',
  pollSeconds: 0.1,
  // The coin judge's critic ranks at chance: the newest, whatever its AUC.
  minCriticAuc: 0,
  criticFromRound: 0,
});
const tinyConfig = { population: 8, episodeSeconds: 1.5 };

/** Every solution on the server (newest first) with its genome. */
async function serverGenomes(url: string): Promise<{ id: number; genome: string }[]> {
  const out: { id: number; genome: string }[] = [];
  let cursor: string | null = null;
  do {
    const page = (await (await fetch(`${url}/api/solutions?sort=recent&limit=100&flagged=include${cursor ? `&cursor=${encodeURIComponent(cursor)}` : ''}`)).json()) as {
      items: { id: number }[];
      nextCursor: string | null;
    };
    for (const { id } of page.items) out.push({ id, genome: bytesToBase64(new Uint8Array(await (await fetch(`${url}/api/solutions/${id}/genome`)).arrayBuffer())) });
    cursor = page.nextCursor;
  } while (cursor !== null);
  return out;
}

function expectNothingTwice(state: CrowdLoopState, onServer: { id: number; genome: string }[]): void {
  expect(new Set(onServer.map((s) => s.genome)).size).toBe(onServer.length);
  const accepted = state.rounds.flatMap((r) => r.published.filter((p) => p.status === 'accepted'));
  expect(accepted.map((p) => p.id).sort((a, b) => a! - b!)).toEqual(onServer.map((s) => s.id).sort((a, b) => a - b));
  for (const p of accepted) expect(onServer.find((s) => s.id === p.id)?.genome).toBe(p.genome);
}

describe('takeCritic', () => {
  it('takes the newest critic only when its 5-fold AUC is known and not below the minimum, and says why not', async () => {
    let auc: number | null = 0.7;
    const model = { format: 1, featureVersion: 1, id: 'critic-4', hidden: [], mean: Array<number>(FEATURE_COUNT).fill(0), scale: Array<number>(FEATURE_COUNT).fill(1), weights: encodeGenome(new Float32Array(FEATURE_COUNT + 1)) };
    const stub = createHttpServer((_req, res) => {
      const body = { id: 4, createdAt: '2026-12-17T00:00:00Z', ratings: 90, solutions: 30, metrics: { auc, accuracy: 0.7, trainSamples: 30, heldOutSamples: 30, folds: 5 }, model };
      res.writeHead(200, { 'content-type': 'application/json' }).end(JSON.stringify(body));
    });
    await new Promise<void>((resolve) => stub.listen(0, '127.0.0.1', resolve));
    const url = `http://127.0.0.1:${(stub.address() as AddressInfo).port}`;
    try {
      const logs: string[] = [];
      expect(await takeCritic(url, 0.5, (line) => logs.push(line))).toMatchObject({ criticId: 4, auc: 0.7, model: { id: 'critic-4' } });
      auc = 0.45;
      expect(await takeCritic(url, 0.5, (line) => logs.push(line))).toBeNull();
      auc = null;
      expect(await takeCritic(url, 0.5, (line) => logs.push(line))).toBeNull();
      // 0 takes the newest whatever its AUC.
      expect(await takeCritic(url, 0, (line) => logs.push(line))).toMatchObject({ criticId: 4, auc: null });
      expect(logs).toEqual([
        "crowd-loop: critic-4's 5-fold AUC is 0.450, below 0.5; the next round goes on without naturalness",
        "crowd-loop: critic-4's 5-fold AUC is unknown (one class only), below 0.5; the next round goes on without naturalness",
      ]);
    } finally {
      stub.close();
    }
  });
});

describe('runCrowdLoop', () => {
  it('optimises, publishes, waits for the votes, retrains, and optimises again with the critic, seeded from the crowd', HEAVY, async () => {
    const s = await server('full');
    const checkpoint = join(dir, 'full.json');
    const published: number[][] = [];
    const { state, interrupted } = await runCrowdLoop(
      newCrowdLoop(settings(s.url, 3), tinyConfig),
      { checkpoint, adminToken: TOKEN, workers: 2 },
      {
        afterPublish: async (round, ids) => {
          published[round] = [...ids];
          await simulateCrowd({ server: s.url, raters: 3, noise: 0, judge: coinJudge, seed: round });
        },
      },
    );
    expect(interrupted).toBe(false);
    expect(state.rounds.map((r) => r.round)).toEqual([0, 1, 2]);
    expect(state.current).toBeNull();
    // The file holds the same.
    expect(loadCrowdLoop(checkpoint).rounds.map((r) => r.best)).toEqual(state.rounds.map((r) => r.best));
    for (const round of state.rounds) {
      expect(round.published).toHaveLength(5);
      expect(round.published.every((p) => p.status === 'accepted')).toBe(true);
      expect(round.votes).toMatchObject({ wanted: 10, reached: 5, timedOut: false });
      expect(round.training?.outcome).toMatch(/accepted|rejected/);
    }
    expect(published).toEqual(state.rounds.map((r) => r.published.map((p) => p.id)));
    // 5 labelled solutions are too few; 10 make a critic, which round 2 uses.
    const [r0, r1, r2] = state.rounds as [CrowdLoopState['rounds'][0], CrowdLoopState['rounds'][0], CrowdLoopState['rounds'][0]];
    expect(r0.critic).toBeNull();
    expect(r0.criticAfter).toBeNull();
    expect(r0.training?.outcome).toBe('rejected');
    expect(r1.critic).toBeNull();
    expect(r1.criticAfter).not.toBeNull();
    expect(r2.critic?.criticId).toBe(r1.criticAfter!.criticId);
    expect(r2.config.fitness.critic?.id).toBe(`critic-${r1.criticAfter!.criticId}`);
    expect(r2.config.fitness.weights.naturalness).toBe(0.5);
    expect(r2.naturalness).toBe(r2.best.terms.naturalness);
    expect(r2.naturalness).toBeGreaterThanOrEqual(0);
    expect(r2.naturalness).toBeLessThanOrEqual(1);
    expect(r0.config.fitness.critic).toBeUndefined();
    expect(r1.naturalnessBy).toBe(r1.criticAfter!.criticId);
    // Round r runs with seed + 1000003 r.
    expect(state.rounds.map((r) => r.config.seed)).toEqual([5, 1_000_008, 2_000_011]);

    // Seeds: the crowd's compatible top-rated genomes first (the server's rating order), then the previous round's best.
    const onServer = await serverGenomes(s.url);
    const genomeOf = (id: number) => onServer.find((x) => x.id === id)!.genome;
    for (const round of [r1, r2]) {
      expect(round.seeded.crowdIds).toHaveLength(2);
      expect(round.seeded.crowd).toMatch(/^2 compatible of 2 top-rated/);
      const crowd = round.seeded.crowdIds.map(genomeOf);
      expect(round.config.initialPopulation.slice(0, 2)).toEqual(crowd);
      expect(round.config.initialPopulation.slice(2)).toEqual(round.seeded.carried.filter((g) => !crowd.includes(g)));
    }
    expectNothingTwice(state, onServer);

    // A second loop on the same server, which now has a critic: with criticFromRound 1 its round 0 runs on fitness alone.
    const later = await runCrowdLoop(
      newCrowdLoop({ ...settings(s.url, 2), seed: 6, criticFromRound: 1 }, tinyConfig),
      { checkpoint: join(dir, 'full-later.json'), adminToken: TOKEN, workers: 2 },
      { afterPublish: async (round) => void (await simulateCrowd({ server: s.url, raters: 3, noise: 0, judge: coinJudge, seed: 10 + round })) },
    );
    const [l0, l1] = later.state.rounds as [CrowdLoopState['rounds'][0], CrowdLoopState['rounds'][0]];
    expect(l0.critic).toBeNull();
    expect(l0.config.fitness.critic).toBeUndefined();
    expect(l0.config.fitness.weights.naturalness).toBeUndefined();
    expect(l1.critic).not.toBeNull();
    expect(l1.config.fitness.critic?.id).toBe(`critic-${l1.critic!.criticId}`);
  });

  it('after dying between a POST and its answer, finds the solution on the server instead of posting it again', HEAVY, async () => {
    const s = await server('posting');
    const checkpoint = join(dir, 'posting.json');
    const stop = new AbortController();
    // Stop once the round's optimisation has ended: the loop returns before it posts anything.
    const first = await runCrowdLoop(newCrowdLoop(settings(s.url, 1), tinyConfig), { checkpoint, workers: 2 }, {
      signal: stop.signal,
      onGeneration: (_round, stats) => {
        if (stats.generation === 1) stop.abort();
      },
    });
    expect(first.interrupted).toBe(true);
    const saved = loadCrowdLoop(checkpoint);
    expect(saved.current?.phase).toBe('publishing');
    expect(saved.current?.published.map((p) => p.status)).toEqual(['intended', 'intended', 'intended', 'intended', 'intended']);
    // The first POST went through, but the loop died before writing down the answer.
    const lost = saved.current!.published[0]!;
    const outcome = await (await createPublisher(s.url, { simulated: true })).publish(saved.current!.config, lost);
    expect(outcome.accepted).toBe(true);
    lost.status = 'posting';

    const logs: string[] = [];
    const second = await runCrowdLoop(saved, { checkpoint, adminToken: TOKEN, workers: 1 }, {
      log: (line) => logs.push(line),
      afterPublish: () => simulateCrowd({ server: s.url, raters: 3, noise: 0, judge: coinJudge, seed: 1 }).then(() => undefined),
    });
    expect(second.interrupted).toBe(false);
    expect(logs).toContain(`publish: solution ${outcome.id} was posted before the interruption`);
    expect(second.state.rounds[0]!.published[0]).toMatchObject({ status: 'accepted', id: outcome.id });
    const onServer = await serverGenomes(s.url);
    expect(onServer).toHaveLength(5);
    expectNothingTwice(second.state, onServer);
  });
});

/** A loopback port nobody listens on: bound by the OS, then released. */
function closedPort(): Promise<number> {
  return new Promise((resolve) => {
    const probe = createServer();
    probe.listen(0, '127.0.0.1', () => {
      const { port } = probe.address() as AddressInfo;
      probe.close(() => resolve(port));
    });
  });
}

interface Child {
  code: Promise<number | null>;
  stdout: () => string;
  stderr: () => string;
  kill(signal: NodeJS.Signals): void;
  waitFor(pattern: RegExp): Promise<void>;
}

function spawnTs(entry: string, args: string[], env: Record<string, string> = {}): Child {
  const child = spawn(process.execPath, ['--import', 'tsx', entry, ...args], { cwd: PACKAGE_DIR, env: { ...process.env, INIT_CWD: dir, ...env } });
  let stdout = '';
  let stderr = '';
  const waiters: { pattern: RegExp; resolve: () => void }[] = [];
  child.stdout.on('data', (chunk: Buffer) => {
    stdout += chunk.toString();
    for (const w of waiters.splice(0)) {
      if (w.pattern.test(stdout)) w.resolve();
      else waiters.push(w);
    }
  });
  child.stderr.on('data', (chunk: Buffer) => (stderr += chunk.toString()));
  const code = new Promise<number | null>((resolve) => child.on('close', (c, signal) => resolve(c ?? (signal ? -1 : null))));
  return {
    code,
    stdout: () => stdout,
    stderr: () => stderr,
    kill: (signal) => child.kill(signal),
    waitFor: (pattern) =>
      new Promise<void>((resolve, reject) => {
        if (pattern.test(stdout)) return resolve();
        waiters.push({ pattern, resolve });
        void code.then(() => reject(new Error(`exited before printing ${pattern}:\n${stdout}\n${stderr}`)));
      }),
  };
}

describe('pnpm crowd:loop', () => {
  it.each([
    [[], /--server URL is needed \(or --resume FILE\)/],
    [['--server', 'ftp://x'], /--server must be an http\(s\) URL/],
    [['--server', 'http://127.0.0.1:1', '--rounds', '0'], /--rounds must be from 1 to 1000, got 0/],
    [['--server', 'http://127.0.0.1:1', '--naturalness-weight', '0'], /--naturalness-weight must be a finite number above 0/],
    [['--server', 'http://127.0.0.1:1', '--crowd-scope', 'all'], /--crowd-scope must be server or loop/],
    [['--server', 'http://127.0.0.1:1', '--min-critic-auc', '1.5'], /--min-critic-auc must be a number from 0 to 1/],
    [['--server', 'http://127.0.0.1:1', '--critic-from-round', 'first'], /--critic-from-round must be a whole number, got "first"/],
    [['--server', 'http://127.0.0.1:1', '--population', '2'], /population: Too small/],
    [['--server', 'http://127.0.0.1:1', '--admin-token', 'short'], /--admin-token .* at least 16 characters/],
    [['--resume', 'missing.json'], /missing\.json: no such file/],
    [['--resume', 'x.json', '--rounds', '4'], /--resume continues the checkpoint's own loop; drop --rounds/],
    [['--bogus'], /Unknown option '--bogus'/],
    [['--server', 'http://127.0.0.1:1', '--queue', 'http://127.0.0.1:6379'], /--queue .*redis:\/\//],
    [['--server', 'http://127.0.0.1:1', '--queue', 'redis://127.0.0.1:6379', '--workers', '2'], /--workers counts local threads; with --queue/],
  ])('refuses %j with exit 2 and a message', async (args, message) => {
    const child = spawnTs(LOOP_CLI, args);
    expect(await child.code, child.stderr()).toBe(2);
    expect(child.stderr()).toMatch(message);
  });

  it.each([
    [['--weight', '0'], /^experiment:crowd-loop: --weight must be a number above 0, got "0"$/m],
    [['--noise', '0.9'], /--noise must be a share from 0 to 0\.5, got "0\.9"/],
    [['--critic-from-round', 'first'], /--critic-from-round must be a whole number of at least 0, got "first"/],
    [['--generations', '2', '--rounds', '4'], /--generations 2 gives fewer than one generation to each of 4 rounds/],
    [['--bogus'], /Unknown option '--bogus'/],
  ])('pnpm experiment:crowd-loop refuses %j with exit 2 and a message, before starting anything', async (args, message) => {
    const child = spawnTs(EXPERIMENT, args);
    expect(await child.code, child.stderr()).toBe(2);
    expect(child.stderr()).toMatch(message);
  });

  it('exits 1 with a message when the queue\'s Redis is down, before touching the server', async () => {
    const redis = await closedPort();
    const server = await closedPort();
    const child = spawnTs(LOOP_CLI, ['--server', `http://127.0.0.1:${server}`, '--checkpoint', 'queue-down.json', '--queue', `redis://127.0.0.1:${redis}`]);
    expect(await child.code).toBe(1);
    expect(child.stderr()).toContain(`cannot reach Redis at redis://127.0.0.1:${redis}`);
  });

  it('exits 1 with a message when the server is down', async () => {
    const port = await closedPort();
    const child = spawnTs(LOOP_CLI, ['--server', `http://127.0.0.1:${port}`, '--checkpoint', 'down.json', '--workers', '1']);
    expect(await child.code).toBe(1);
    expect(child.stderr()).toContain(`could not reach the server at http://127.0.0.1:${port} (ECONNREFUSED)`);
  });

  it('killed mid-round (SIGKILL) or stopped (SIGINT), --resume keeps the rounds before, loses none and publishes nothing twice', HEAVY, async () => {
    const s = await server('cli');
    const crowd = spawnTs(CROWD_CLI, ['--server', s.url, '--follow', '--judge', COIN_JUDGE, '--raters', '3', '--noise', '0', '--poll-ms', '100']);
    await crowd.waitFor(/following/);
    const args = ['--rounds', '3', '--generations', '2', '--population', '8', '--episode-seconds', '1.5', '--publish-top', '5', '--votes', '2', '--poll-seconds', '0.1', '--seed', '3', '--workers', '1'];
    try {
      const first = spawnTs(LOOP_CLI, ['--server', s.url, ...args, '--checkpoint', 'cli.json'], { CROWDANIM_ADMIN_TOKEN: TOKEN });
      await first.waitFor(/^round 1 generation 0 /m);
      first.kill('SIGKILL');
      expect(await first.code).toBe(-1);
      expect(first.stdout()).toMatch(/^round 0 done: published 5 of 5 \(solutions 1, 2, 3, 4, 5\), votes 10 \(5 of 5 with 2\), no critic \(retraining rejected: .*\), best distance [\d.]+ m, best naturalness n\/a$/m);
      const before = JSON.parse(readFileSync(join(dir, 'cli.json'), 'utf8')) as { rounds: unknown[]; current: { round: number; phase: string } };
      expect(before.rounds).toHaveLength(1);
      expect(before.current).toMatchObject({ round: 1, phase: 'optimising' });

      // Resumed, then SIGINT in round 2: a clean stop with a checkpoint (exit 130).
      const again = spawnTs(LOOP_CLI, ['--resume', 'cli.json', '--workers', '1'], { CROWDANIM_ADMIN_TOKEN: TOKEN });
      await again.waitFor(/^round 2 generation 0 /m);
      again.kill('SIGINT');
      expect(await again.code, again.stderr()).toBe(130);
      expect(again.stdout()).toMatch(/^round 1 \(resumed\): no critic: fitness only; seeds: 2 compatible of 2 top-rated from the crowd, 2 carried from round 0$/m);
      expect(again.stdout()).toMatch(new RegExp(`^round 2: critic-\\d+ \\(AUC (?:[\\d.]+|n/a)\\), naturalness weight ${DEFAULT_NATURALNESS_WEIGHT}; seeds: `, 'm'));
      expect(again.stderr()).toMatch(/interrupted in round 2 \(optimising\); checkpoint .*cli\.json; continue with --resume/);
      expect(loadCrowdLoop(join(dir, 'cli.json')).rounds).toHaveLength(2);

      const last = spawnTs(LOOP_CLI, ['--resume', 'cli.json', '--workers', '1'], { CROWDANIM_ADMIN_TOKEN: TOKEN });
      expect(await last.code, last.stderr()).toBe(0);
      expect(last.stdout()).toMatch(/^round 2 done: .*best naturalness [\d.]+ \(critic-\d+\)$/m);
      const after = loadCrowdLoop(join(dir, 'cli.json'));
      expect(after.rounds.map((r) => r.round)).toEqual([0, 1, 2]);
      expect(after.current).toBeNull();
      // The round before the kill is the one kept, not a re-run.
      expect(JSON.parse(JSON.stringify(after.rounds[0]))).toEqual(before.rounds[0]);
      expectNothingTwice(after, await serverGenomes(s.url));

      const done = spawnTs(LOOP_CLI, ['--resume', 'cli.json']);
      expect(await done.code).toBe(0);
      expect(done.stderr()).toMatch(/all 3 rounds of .*cli\.json are done; nothing to do/);
      const exists = spawnTs(LOOP_CLI, ['--server', s.url, '--checkpoint', 'cli.json']);
      expect(await exists.code).toBe(2);
      expect(exists.stderr()).toMatch(/cli\.json exists: continue it with --resume/);
    } finally {
      crowd.kill('SIGTERM');
      expect(await crowd.code, crowd.stderr()).toBe(0);
    }
  });
});
