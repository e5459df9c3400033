import { readFileSync } from 'node:fs';
import { expect, test } from '@playwright/test';

test('save the configuration, change the form, load the file: the form is restored', async ({ page }, testInfo) => {
  await page.goto('/studio');
  await page.getByLabel('Skeleton', { exact: true }).selectOption('hopper-v1');
  await page.getByLabel('Optimizer').selectOption('ga');
  await page.getByLabel('Population').fill('12');
  await page.getByLabel('Seed').fill('77');
  const download = page.waitForEvent('download');
  await page.getByRole('button', { name: 'Save configuration' }).click();
  const file = testInfo.outputPath('crowdanim-config.json');
  await (await download).saveAs(file);
  const saved = JSON.parse(readFileSync(file, 'utf8'));
  expect(saved).toMatchObject({ skeleton: 'hopper-v1', optimizer: { id: 'ga' }, population: 12, seed: 77 });

  await page.getByLabel('Skeleton', { exact: true }).selectOption('dinosaur-v1');
  await page.getByLabel('Population').fill('30');
  await page.getByLabel('Seed').fill('5');
  await page.getByLabel('Load configuration').setInputFiles(file);
  await expect(page.getByLabel('Skeleton', { exact: true })).toHaveValue('hopper-v1');
  await expect(page.getByLabel('Optimizer')).toHaveValue('ga');
  await expect(page.getByLabel('Population')).toHaveValue('12');
  await expect(page.getByLabel('Seed')).toHaveValue('77');
});

test('a broken custom skeleton shows an error at the field', async ({ page }) => {
  await page.goto('/studio');
  await page.getByLabel('Skeleton', { exact: true }).selectOption({ label: 'Custom…' });
  await page.getByRole('radio', { name: 'JSON' }).click();
  const field = page.getByLabel('Custom skeleton JSON');
  const broken = {
    id: 'mine-v1',
    bodies: [
      { name: 'torso', shape: 'box', width: 0.3, height: 0.6, position: { x: 0, y: 1.2 }, density: 100 },
      { name: 'leg', shape: 'box', width: 0.1, height: 0.8, position: { x: 0, y: 0.45 }, density: 100 },
    ],
    joints: [{ name: 'hip', parent: 'femur', child: 'leg', anchor: { x: 0, y: 0.88 }, lowerAngle: -1, upperAngle: 1, maxTorque: 100 }],
    pelvis: 'torso',
    pelvisMinHeight: 0.5,
  };
  await field.fill(JSON.stringify(broken));
  await expect(field).toHaveAttribute('aria-invalid', 'true');
  await expect(page.getByRole('alert').filter({ hasText: /joints\[0\]\.parent/ }).first()).toBeVisible();
  // Start says why it cannot start; the drawing view says it beside the editor's button.
  await expect(page.getByRole('button', { name: 'Start' })).toBeDisabled();
  await expect(page.getByRole('button', { name: 'Start' })).toHaveAccessibleDescription(/the skeleton: joints\[0\]\.parent: unknown body "femur"/);
  await page.getByRole('radio', { name: 'Draw' }).click();
  await expect(page.getByText(/^Not valid yet: joints\[0\]\.parent/)).toBeVisible();
});
