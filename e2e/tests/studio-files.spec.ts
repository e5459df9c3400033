import { readFileSync, writeFileSync } from 'node:fs';
import { expect, test } from '@playwright/test';
import { runBatch } from '../support/app.js';

/**
 * The studio's best leaves without publishing: its run result, config,
 * genome, clip and animation files download; a `pnpm batch --out` result
 * (or a downloaded one) opens again, its best replayed in the browser.
 */
test('a batch result opens in the studio and replays; the studio best downloads without publishing', async ({ page }, testInfo) => {
  const configFile = testInfo.outputPath('config.json');
  const resultFile = testInfo.outputPath('batch-result.json');
  writeFileSync(configFile, JSON.stringify({ skeleton: 'walker-v1', optimizer: { id: 'de' }, seed: 21, population: 6, generations: 2, episodeSeconds: 3 }));
  const batch = await runBatch(['--config', configFile, '--workers', '2', '--out', resultFile]);
  expect(batch.code, batch.stderr).toBe(0);
  const node = JSON.parse(readFileSync(resultFile, 'utf8')) as { best: { fitness: number; genome: string } };

  await page.goto('/studio');
  await page.getByLabel('Open a run result').setInputFiles(resultFile);
  await expect(page.getByRole('status', { name: 'Studio message' })).toContainText('Opened batch-result.json: its best');
  await expect(page.getByRole('status', { name: 'Studio message' })).toContainText('replayed to the same fitness');
  await expect(page.getByRole('heading', { name: 'Opened run result: batch-result.json' })).toBeVisible();
  await expect(page.getByRole('img', { name: 'Best of the opened run result' })).toBeVisible();
  await expect(page.getByLabel('Population')).toHaveValue('6');

  const opened = page.getByRole('group', { name: 'Files of the opened result' });
  const [gltf] = await Promise.all([page.waitForEvent('download'), opened.getByRole('button', { name: 'Download glTF' }).click()]);
  expect(gltf.suggestedFilename()).toBe('batch.gltf');
  const gltfJson = JSON.parse(readFileSync((await gltf.path())!, 'utf8')) as { skins: unknown[]; animations: unknown[] };
  expect(gltfJson.skins).toHaveLength(1);

  // A short run of its own, then its files without publishing.
  await page.getByLabel('Generations').fill('2');
  await page.getByRole('button', { name: 'Start' }).click();
  await expect(page.getByRole('status', { name: 'Run status' })).toContainText('finished', { timeout: 120_000 });
  const files = page.getByRole('group', { name: 'Files of the best' });
  await expect(files.getByRole('button', { name: 'Download run result' })).toBeEnabled();
  const [result] = await Promise.all([page.waitForEvent('download'), files.getByRole('button', { name: 'Download run result' }).click()]);
  expect(result.suggestedFilename()).toBe('crowdanim-studio-walker-v1-seed21-result.json');
  const studio = JSON.parse(readFileSync((await result.path())!, 'utf8')) as { format: string; best: { fitness: number } };
  expect(studio.format).toBe('crowdanim-batch-result');
  // Seeded from the file's best (in the initial population), the studio's best is at least as fit.
  expect(studio.best.fitness).toBeGreaterThanOrEqual(node.best.fitness);
  const [genome] = await Promise.all([page.waitForEvent('download'), files.getByRole('button', { name: 'Download genome' }).click()]);
  expect(genome.suggestedFilename()).toBe('crowdanim-studio-walker-v1-seed21-genome.bin');

  // Play live: the unpublished best's controller runs on the play page.
  await page.getByRole('button', { name: 'Play live' }).click();
  await expect(page.getByRole('heading', { name: "Play the studio's best live" })).toBeVisible();
  await expect(page.getByRole('status', { name: 'What happened' })).not.toHaveText(/Loading/);
  await expect(page.getByRole('img', { name: /Live character of the studio's best/ }).or(page.getByLabel(/Live character of the studio's best/))).toBeVisible();
});
