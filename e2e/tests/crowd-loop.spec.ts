import { DEFAULT_NATURALNESS_WEIGHT, encodeGenome, parseExperimentConfig, resolveExperiment } from '@crowdanim/core/schema';
import { expect, test, type APIRequestContext, type Browser } from '@playwright/test';
import { screenshot } from '../support/app.js';
import { shownSolution } from '../support/rating.js';
import { CROWD_LOOP_CRITIC, CROWD_LOOP_URL } from '../support/servers.js';

/**
 * The crowd's loop, live, on a server of its own (a fresh database with the
 * demo set, a critic that retrains itself after a dozen ratings): three
 * raters rate the demo solutions on the rating page, the server trains a
 * critic on a worker thread by itself, the studio shows it, the user turns
 * on "Use the crowd's critic", seeds a short run from the crowd's
 * top-rated compatible solutions (placed first in the population) and
 * publishes the best; the server's re-simulation with that very critic
 * accepts it, and the solution page says which critic it was evolved with.
 */
test.use({ baseURL: CROWD_LOOP_URL });

interface Listed {
  id: number;
}

/** What the raters call natural: motion that gets somewhere (at least 3 m), the walking and hopping demos; standing, jumping on the spot and the paper's stumble are not. */
async function naturalByRule(request: APIRequestContext): Promise<Map<number, boolean>> {
  const list = (await (await request.get('/api/solutions?limit=100')).json()) as { items: Listed[] };
  const verdicts = new Map<number, boolean>();
  for (const { id } of list.items) {
    const detail = (await (await request.get(`/api/solutions/${id}`)).json()) as { terms: Record<string, number> };
    verdicts.set(id, (detail.terms.distance ?? 0) >= 3);
  }
  return verdicts;
}

/**
 * One rater (a browser context of its own: its own rater token) rates up to
 * `most` animations on /rate, clicking Yes or No by the rule; returns how
 * many it rated (fewer when nothing was left).
 */
async function rate(browser: Browser, verdicts: Map<number, boolean>, most: number, name: string): Promise<number> {
  const context = await browser.newContext({ baseURL: CROWD_LOOP_URL });
  const page = await context.newPage();
  await page.goto('/rate');
  await expect(page.getByRole('heading', { name: 'Does this motion look natural and life-like?' })).toBeVisible();
  let votes = 0;
  while (votes < most) {
    const solutionId = await shownSolution(page);
    if (solutionId === null) break;
    const natural = verdicts.get(solutionId);
    expect(natural, `solution ${solutionId} is one of the listed demo solutions`).toBeDefined();
    const button = page.getByRole('button', { name: natural ? 'Yes' : 'No', exact: true });
    if (votes === 0) await screenshot(page, `crowd-loop-rate-${name}`);
    await button.click();
    votes++;
    await expect(page.getByText(`Your votes: ${votes}`)).toBeVisible();
  }
  await context.close();
  return votes;
}

interface Status {
  critic: { id: number } | null;
  retrain: { everyRatings: number; minSolutions: number; minVotes: number; labelledSolutions: number };
  lastTraining: { outcome: string; reason: string | null } | null;
}

const status = async (request: APIRequestContext): Promise<Status> => (await (await request.get('/api/critic/status')).json()) as Status;

test('raters rate, the server trains a critic by itself, the studio evolves with it seeded from the crowd, and the server accepts the upload', async ({
  browser,
  page,
  request,
}) => {
  test.setTimeout(300_000);
  const before = await status(request);
  expect(before.critic).toBeNull();
  expect(before.retrain).toMatchObject({
    everyRatings: CROWD_LOOP_CRITIC.retrainRatings,
    minSolutions: CROWD_LOOP_CRITIC.minSolutions,
    minVotes: CROWD_LOOP_CRITIC.minVotes,
    labelledSolutions: 0,
  });

  // The studio, opened before the crowd has rated: nothing to use yet, and it says why.
  await page.goto('/studio');
  const criticStatus = page.getByRole('status', { name: 'Crowd critic' });
  await expect(criticStatus).toHaveText(
    `No critic yet: ${CROWD_LOOP_CRITIC.minSolutions} more solutions need 1 vote each; the server trains one by itself after ${CROWD_LOOP_CRITIC.retrainRatings} new ratings (${CROWD_LOOP_CRITIC.retrainRatings} to go).`,
  );
  const useCritic = page.getByRole('checkbox', { name: "Use the crowd's critic" });
  await expect(useCritic).toBeDisabled();

  // Three raters, each with a token of its own, click Yes or No on the rating page.
  const verdicts = await naturalByRule(request);
  const naturals = [...verdicts.values()].filter(Boolean).length;
  expect(naturals, 'both classes among the demo solutions').toBeGreaterThan(0);
  expect(verdicts.size - naturals).toBeGreaterThan(0);
  const half = CROWD_LOOP_CRITIC.retrainRatings / 2;
  expect(await rate(browser, verdicts, half, 'first')).toBe(half);
  expect(await rate(browser, verdicts, half, 'second')).toBe(half);
  // A third rates what is left (two votes complete a solution here).
  expect(await rate(browser, verdicts, 100, 'third')).toBeGreaterThan(0);

  // The dozen ratings started a retraining on the server's worker thread; it stores a critic.
  await expect
    .poll(
      async () => {
        const s = await status(request);
        expect(s.lastTraining?.outcome ?? 'none', `the retraining did not end with a critic: ${s.lastTraining?.reason}`).not.toMatch(/rejected|failed/);
        return s.critic?.id ?? null;
      },
      { timeout: 120_000 },
    )
    .not.toBeNull();
  const report = (await (await request.get('/api/critic')).json()) as { id: number; model: { id: string } };
  expect(report.model.id).toBe(`critic-${report.id}`);

  // A short run of the default walker, from a file whose initial population holds a genome of its own.
  const small = { population: 8, generations: 3, episodeSeconds: 3 };
  const length = resolveExperiment(parseExperimentConfig(small)).layout.genomeLength;
  const own = encodeGenome(new Float32Array(length).map((_, i) => Math.sin(i) / 10));
  await page.getByLabel('Load configuration').setInputFiles({
    name: 'small-run.json',
    mimeType: 'application/json',
    buffer: Buffer.from(JSON.stringify({ ...small, initialPopulation: [own] })),
  });
  await expect(page.getByText('Initial population: 1 seeded genome, then random')).toBeVisible();

  // The studio picks the critic up on Refresh.
  await page.getByRole('button', { name: 'Refresh' }).click();
  await expect(criticStatus).toContainText(new RegExp(`^Critic #${report.id} \\(critic-${report.id}\\): held-out AUC`));
  await expect(criticStatus).toContainText(/trained (just now|\d+ seconds ago|1 minute ago)/);
  await expect(useCritic).toBeEnabled();
  await useCritic.check();
  await expect(page.getByLabel('Critic weight')).toHaveValue(String(DEFAULT_NATURALNESS_WEIGHT));
  await expect(page.getByLabel('Weight naturalness')).toHaveValue(String(DEFAULT_NATURALNESS_WEIGHT));
  await expect(page.getByText(`Naturalness critic: critic-${report.id} from the crowd`)).toBeVisible();

  // Seeded from the crowd's top-rated compatible solutions.
  await screenshot(page, 'crowd-loop-studio-critic');
  await page.getByRole('button', { name: 'Seed from crowd' }).click();
  const message = page.getByRole('status', { name: 'Studio message' });
  await expect(message).toContainText(/Seeded from the crowd: \d+ distinct genomes? from the top-rated solutions [\d, ]+, placed first/);
  const runStatus = page.getByRole('status', { name: 'Run status' });
  await expect(runStatus).toContainText('Generation 3 of 3 — finished', { timeout: 120_000 });

  // The run's config: the crowd's genomes first, in their order, then the file's own; and the critic by id and content.
  const ids = /top-rated solutions ([\d, ]+), placed first/
    .exec((await message.textContent()) ?? '')![1]!
    .split(',')
    .map((id) => Number(id.trim()));
  expect(ids.length).toBeGreaterThan(0);
  const genomes = await Promise.all(ids.map(async (id) => Buffer.from(await (await request.get(`/api/solutions/${id}/genome`)).body()).toString('base64')));
  const run = await page.evaluate(() => JSON.parse(localStorage.getItem('crowdanim.studio.run') ?? 'null'));
  const config = (run?.checkpoint?.config ?? run?.summary?.config) as { initialPopulation: string[]; fitness: { critic: unknown; weights: Record<string, number> } };
  expect(ids.length).toBeLessThan(small.population);
  expect(config.initialPopulation).toEqual([...genomes, own]);
  expect(config.fitness.weights.naturalness).toBe(DEFAULT_NATURALNESS_WEIGHT);
  const full = (await (await request.get(`/api/critic/${report.id}`)).json()) as { model: unknown };
  expect(config.fitness.critic).toEqual(full.model);

  // Publishing: the server re-simulates with the config's critic and gets the same fitness.
  await page.getByRole('button', { name: 'Publish best' }).click();
  const outcome = page.getByRole('status', { name: 'Publish result' });
  await expect(outcome).toContainText(/Published as solution \d+/);
  const publishedId = /Published as solution (\d+)/.exec((await outcome.textContent()) ?? '')![1]!;

  await page.getByRole('link', { name: `solution ${publishedId}`, exact: true }).click();
  await expect(page.getByRole('heading', { name: `Solution ${publishedId}` })).toBeVisible();
  await expect(page.getByText(`Evolved with critic-${report.id} (naturalness weight ${DEFAULT_NATURALNESS_WEIGHT})`)).toBeVisible();
  await expect(page.getByText(new RegExp(`^Critic #${report.id} predicts \\d+% natural$`))).toBeVisible();
  await screenshot(page, 'crowd-loop-solution');
});
