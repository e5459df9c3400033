import { readFileSync, writeFileSync } from 'node:fs';
import { skeletonTemplates } from '@crowdanim/core/schema';
import { expect, test } from '@playwright/test';
import { runBatch } from '../support/app.js';

/**
 * Determinism across engines: seeded configs run in the browser's Web
 * Workers (through the studio) and with `pnpm batch` in Node give the same
 * history, number for number, and the same best genome bytes.
 */
const configs = [
  { skeleton: 'walker-v1', optimizer: { id: 'de' }, noise: 'seeded', seed: 11 },
  { skeleton: 'walker-v1', optimizer: { id: 'ga' }, noise: 'chaos', seed: 12, observation: 'extended' },
  { skeleton: 'hopper-v1', optimizer: { id: 'ga' }, noise: 'seeded', seed: 13, fitness: { preset: 'jump' } },
  // Version 2 (a fixed clock, no priors), as stored before version 3.
  { version: 2, skeleton: 'dinosaur-v1', optimizer: { id: 'de' }, noise: 'chaos', seed: 14 },
  // The newest defaults (natural-walk priors, the adaptive clock, a symmetric network) with both evolution strategies.
  { skeleton: 'walker-v1', optimizer: { id: 'sep-cma-es' }, noise: 'seeded', seed: 15 },
  { skeleton: 'walker-v1', optimizer: { id: 'openai-es' }, noise: 'chaos', seed: 16 },
  // A custom skeleton (the editor's bird template), carried whole in the config.
  { skeleton: skeletonTemplates['bird-v1']!, optimizer: { id: 'sep-cma-es' }, noise: 'seeded', seed: 17 },
].map((c) => ({ ...c, population: 6, generations: 2, episodeSeconds: 2 }));

type History = { generation: number; best: number; mean: number; std: number; diversity: number; evaluations: number }[];
const pick = (history: History) => history.map(({ generation, best, mean, std, diversity, evaluations }) => ({ generation, best, mean, std, diversity, evaluations }));

for (const [index, config] of configs.entries()) {
  test(`browser workers = pnpm batch: ${typeof config.skeleton === 'string' ? config.skeleton : config.skeleton.id} ${config.optimizer.id} ${config.noise}`, async ({ page }, testInfo) => {
    const file = testInfo.outputPath(`config-${index}.json`);
    const out = testInfo.outputPath(`batch-${index}.json`);
    writeFileSync(file, JSON.stringify(config));

    const batch = await runBatch(['--config', file, '--workers', '2', '--out', out]);
    expect(batch.code, batch.stderr).toBe(0);
    const node = JSON.parse(readFileSync(out, 'utf8'));

    await page.goto('/studio');
    await page.getByLabel('Load configuration').setInputFiles(file);
    await expect(page.getByLabel('Population')).toHaveValue('6');
    await page.getByRole('button', { name: 'Start' }).click();
    await expect(page.getByRole('status', { name: 'Run status' })).toContainText('finished', { timeout: 120_000 });
    const stored = await page.evaluate(() => JSON.parse(localStorage.getItem('crowdanim.studio.run') ?? 'null'));
    const checkpoint = stored?.checkpoint ?? stored;

    expect(pick(checkpoint.history)).toEqual(pick(node.history));
    expect(checkpoint.hallOfFame[0].genome).toBe(node.best.genome);
    expect(checkpoint.hallOfFame[0].fitness).toBe(node.best.fitness);
  });
}
