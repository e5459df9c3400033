import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { build } from 'esbuild';
import { chromium } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { computeGoldenHashes, goldenCases } from './cases.js';

const launch = JSON.parse(readFileSync(new URL('../../../../scripts/chromium.json', import.meta.url), 'utf8')) as { executablePath: string; args: string[] };
const CHROMIUM_PATH = process.env.CHROMIUM_PATH ?? launch.executablePath;

const golden = JSON.parse(readFileSync(new URL('./golden.json', import.meta.url), 'utf8')) as Record<string, string>;

describe('cross-engine determinism (golden hashes)', () => {
  it('golden.json covers every case', () => {
    expect(Object.keys(golden).sort()).toEqual(goldenCases.map((c) => c.name).sort());
  });

  it('Node reproduces every golden hash', async () => {
    expect(await computeGoldenHashes()).toEqual(golden);
  });

  it('headless Chromium reproduces every golden hash', async () => {
    const bundle = await build({
      entryPoints: [fileURLToPath(new URL('./browser-entry.ts', import.meta.url))],
      bundle: true,
      format: 'iife',
      platform: 'browser',
      write: false,
      logLevel: 'silent',
    });
    const browser = await chromium.launch({ executablePath: CHROMIUM_PATH, args: launch.args });
    try {
      const page = await browser.newPage();
      const errors: string[] = [];
      page.on('pageerror', (error) => errors.push(error.message));
      // crypto.subtle needs a secure origin: serve the page as http://localhost without a server.
      const script = bundle.outputFiles[0]!.text;
      await page.route('http://localhost/**', (route) =>
        route.fulfill({
          contentType: route.request().url().endsWith('.js') ? 'text/javascript' : 'text/html',
          body: route.request().url().endsWith('.js') ? script : '<!doctype html><script src="/golden.js"></script>',
        }),
      );
      await page.goto('http://localhost/');
      const hashes = await page.evaluate(() =>
        (globalThis as unknown as { crowdanimGolden: () => Promise<Record<string, string>> }).crowdanimGolden(),
      );
      const simd = await page.evaluate(() => (globalThis as unknown as { crowdanimKernelSimd: () => boolean }).crowdanimKernelSimd());
      expect(errors).toEqual([]);
      expect(hashes).toEqual(golden);
      // Both engines summed in WebAssembly SIMD (Node's side: kernel.test.ts).
      expect(simd).toBe(true);
      const version = browser.version();
      console.log(`Chromium ${version} reproduced ${Object.keys(hashes).length} golden hashes`);
    } finally {
      await browser.close();
    }
  });
});
