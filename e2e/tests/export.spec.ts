import { readFileSync } from 'node:fs';
import { decodeClip } from '@crowdanim/core/clip';
import { expect, test, type APIRequestContext, type Download, type Page } from '@playwright/test';
import { GifReader } from 'omggif';
import { longTasksSince, observeLongTasks, pageNow, screenshot } from '../support/app.js';
import { createServer } from 'node:http';
import type { AddressInfo } from 'node:net';
import { BASE_URL } from '../support/servers.js';

/**
 * Taking the motion out (issue 17): on a demo solution's page the Export
 * section makes a GIF and a sprite sheet in the browser (drawn and encoded
 * in the export worker), whose downloads are read back here by an
 * independent decoder (omggif) and from the PNG's IHDR; the server's glTF
 * downloads from the page's link; /embed/:id plays inside an <iframe> on
 * another page and links back; the solution page's HTML carries the
 * poster as its og:image.
 */


/** The demo set's best walker: its id and its clip's frame count and rate. */
async function demoWalker(request: APIRequestContext): Promise<{ id: number; frames: number; fps: number }> {
  const list = await (await request.get('/api/solutions?skeleton=walker-v1&sort=fitness&limit=1')).json();
  const id = Number(list.items[0].id);
  const clip = decodeClip(new Uint8Array(await (await request.get(`/api/solutions/${id}/clip`)).body()));
  return { id, frames: clip.frames.length, fps: clip.fps };
}

/** Clicks a download link and returns the file's name and bytes. */
async function download(page: Page, name: string): Promise<{ file: string; bytes: Buffer }> {
  const [file] = await Promise.all([page.waitForEvent('download'), page.getByRole('link', { name }).click()]);
  return { file: file.suggestedFilename(), bytes: await bytesOf(file) };
}

async function bytesOf(file: Download): Promise<Buffer> {
  const path = await file.path();
  return readFileSync(path);
}

function pngSize(bytes: Buffer): { width: number; height: number } {
  expect([...bytes.subarray(0, 8)]).toEqual([137, 80, 78, 71, 13, 10, 26, 10]);
  expect(bytes.subarray(12, 16).toString('latin1')).toBe('IHDR');
  return { width: bytes.readUInt32BE(16), height: bytes.readUInt32BE(20) };
}

test('the Export section makes a GIF and a sprite sheet in the browser that decode as chosen; the glTF downloads from the page', async ({ page, request }) => {
  const walker = await demoWalker(request);
  const expectedFrames = Math.ceil((walker.frames * 10) / walker.fps);
  await observeLongTasks(page);
  await page.goto(`/solutions/${walker.id}`);
  await expect(page.getByRole('img', { name: `Animation of solution ${walker.id}` })).toHaveAttribute('data-frame', /\d+/);
  const section = page.getByRole('region', { name: 'Export' });

  // A GIF: 320 × 180 at 10 fps, looping forever.
  await section.getByLabel('Format').selectOption('gif');
  await section.getByLabel('Size').selectOption('320x180');
  await section.getByLabel('Frame rate').selectOption('10');
  await section.getByLabel('Trail (earlier poses)').fill('2');
  await expect(section.getByLabel('Export plan')).toHaveText(`${expectedFrames} frames of 320 × 180 at 10 fps (${expectedFrames / 10} s).`);
  const player = page.getByRole('img', { name: `Animation of solution ${walker.id}` });
  const since = await pageNow(page);
  const frameBefore = await player.getAttribute('data-frame');
  await section.getByRole('button', { name: 'Export' }).click();
  // The player plays on while the worker draws and encodes.
  await expect(player).not.toHaveAttribute('data-frame', frameBefore!);
  await expect(section.getByRole('status', { name: 'Export status' })).toHaveText(new RegExp(`^Exported crowdanim-${walker.id}\\.gif \\(\\d+ kB\\) in [\\d.]+ s\\.$`));
  // Drawn and encoded in the worker: no long task on the page's thread meanwhile. The page's
  // own tasks take under 30 ms here; 200 ms leaves room for 2 cores shared with other work
  // (quantising the GIF on the page would be one task of seconds, or a frame per task).
  const long = (await longTasksSince(page, since)).filter((t) => t.duration > 200);
  expect(long, JSON.stringify(long)).toEqual([]);
  const gif = await download(page, `Download crowdanim-${walker.id}.gif`);
  expect(gif.file).toBe(`crowdanim-${walker.id}.gif`);
  expect(gif.bytes.subarray(0, 6).toString('latin1')).toBe('GIF89a');
  // The logical screen size, little-endian after the signature.
  expect([gif.bytes.readUInt16LE(6), gif.bytes.readUInt16LE(8)]).toEqual([320, 180]);
  const reader = new GifReader(gif.bytes);
  expect([reader.width, reader.height, reader.numFrames(), reader.loopCount()]).toEqual([320, 180, expectedFrames, 0]);
  expect(reader.frameInfo(0).delay).toBe(10);
  // The first frame is the player's picture: the sky in the top-left corner.
  const pixels = new Uint8Array(320 * 180 * 4);
  reader.decodeAndBlitFrameRGBA(0, pixels);
  expect(Math.max(...[238, 244, 250].map((v, i) => Math.abs(pixels[i]! - v)))).toBeLessThanOrEqual(8);
  await screenshot(page, 'export-gif');

  // A sprite sheet: the format's defaults (240 × 135 at 10 fps), PNG + JSON table.
  await section.getByLabel('Format').selectOption('sprites');
  await section.getByLabel('Background').selectOption('transparent');
  await expect(section.getByLabel('Export plan')).toContainText(`${expectedFrames} frames of 240 × 135 at 10 fps`);
  await section.getByRole('button', { name: 'Export' }).click();
  const sheet = await download(page, `Download crowdanim-${walker.id}-sprites.png`);
  const tableFile = await download(page, `Download crowdanim-${walker.id}-sprites.json`);
  expect([sheet.file, tableFile.file]).toEqual([`crowdanim-${walker.id}-sprites.png`, `crowdanim-${walker.id}-sprites.json`]);
  const table = JSON.parse(tableFile.bytes.toString('utf8'));
  expect(table).toMatchObject({ format: 'crowdanim-sprites', version: 1, image: sheet.file, frameWidth: 240, frameHeight: 135, fps: 10, frameCount: expectedFrames, background: 'transparent' });
  expect(table.frames).toHaveLength(expectedFrames);
  expect(table.frames[1]).toMatchObject({ index: 1, x: 240, y: 0, w: 240, h: 135, time: 0.1, clipFrame: 3 });
  expect(pngSize(sheet.bytes)).toEqual({ width: table.columns * 240, height: table.rows * 135 });
  expect([table.width, table.height]).toEqual([table.columns * 240, table.rows * 135]);

  // The server's glTF, from the page's link.
  const gltf = await download(page, 'Download animation.gltf');
  expect(gltf.file).toBe(`crowdanim-${walker.id}.gltf`);
  const parsed = JSON.parse(gltf.bytes.toString('utf8'));
  expect(parsed.asset.version).toBe('2.0');
  expect(parsed.animations.length).toBeGreaterThan(0);
  await expect(page.getByRole('link', { name: 'Download animation.bvh' })).toHaveAttribute('href', `/api/solutions/${walker.id}/animation.bvh`);
  await expect(page.getByLabel('Embed code')).toHaveValue(`<iframe src="${BASE_URL}/embed/${walker.id}" width="480" height="270" title="crowdanim solution ${walker.id}" style="border:0" loading="lazy" allowfullscreen></iframe>`);
});

test('WebM, where the browser records it, is the clip in real time at the chosen size', async ({ page, request }) => {
  const walker = await demoWalker(request);
  await page.goto(`/solutions/${walker.id}`);
  const section = page.getByRole('region', { name: 'Export' });
  await section.getByLabel('Format').selectOption('webm');
  await section.getByLabel('Size').selectOption('320x180');
  await section.getByLabel('Frame rate').selectOption('15');
  await section.getByRole('button', { name: 'Export' }).click();
  // MediaRecorder takes the clip's own duration (10 s) to record.
  await expect(section.getByRole('status', { name: 'Export status' })).toHaveText(new RegExp(`^Exported crowdanim-${walker.id}\\.webm `), { timeout: 60_000 });
  const link = section.getByRole('link', { name: `Download crowdanim-${walker.id}.webm` });
  const video = await download(page, `Download crowdanim-${walker.id}.webm`);
  // The EBML header of a Matroska/WebM file.
  expect(video.bytes.subarray(0, 4).toString('hex')).toBe('1a45dfa3');
  const metadata = await page.evaluate(async (url) => {
    const element = document.createElement('video');
    element.muted = true;
    element.src = url;
    await new Promise((resolve, reject) => {
      element.onloadedmetadata = resolve;
      element.onerror = () => reject(new Error('the browser cannot read the WebM'));
    });
    return { width: element.videoWidth, height: element.videoHeight };
  }, (await link.getAttribute('href'))!);
  expect(metadata).toEqual({ width: 320, height: 180 });
});

test('a refused export says why before any work', async ({ page, request }) => {
  const walker = await demoWalker(request);
  await page.goto(`/solutions/${walker.id}`);
  const section = page.getByRole('region', { name: 'Export' });
  await section.getByLabel('Size').selectOption('1920x1080');
  await section.getByLabel('Frame rate').selectOption('30');
  await expect(section.getByRole('alert', { name: 'Export refused' })).toContainText(`Too large: ${walker.frames} frames of 1920 × 1080`);
  await expect(section.getByRole('button', { name: 'Export' })).toBeDisabled();
});

test('/embed/:id plays inside an iframe on another page and links back to the solution', async ({ page, request }) => {
  const walker = await demoWalker(request);
  const scripts: string[] = [];
  page.on('response', (response) => {
    if (response.request().resourceType() === 'script') scripts.push(new URL(response.url()).pathname);
  });
  // Other sites may frame the embed (and only it): the server lifts frame-ancestors and X-Frame-Options for /embed/*.
  const headers = (await request.get(`/embed/${walker.id}`)).headers();
  const framing = `content-security-policy: ${headers['content-security-policy'] ?? '(none)'}; x-frame-options: ${headers['x-frame-options'] ?? '(none)'}`;
  expect(headers['content-security-policy'] ?? '', `the server forbids framing /embed/:id (${framing})`).not.toContain("frame-ancestors 'none'");
  expect(headers['x-frame-options'], `the server forbids framing /embed/:id (${framing})`).toBeUndefined();

  // Another site's page, embedding the player as the solution page's code says: a real server of the test's own on
  // another port (another origin). A page answered by page.route counts as public to Chromium, whose local network
  // access checks then refuse it a frame from this loopback server.
  const blogServer = createServer((_req, res) => {
    res.writeHead(200, { 'Content-Type': 'text/html' });
    res.end(`<!doctype html><title>a blog</title><p>Look at this walker:</p><iframe src="${BASE_URL}/embed/${walker.id}" width="480" height="270" title="crowdanim solution ${walker.id}" style="border:0"></iframe>`);
  });
  await new Promise<void>((resolve) => blogServer.listen(0, '127.0.0.1', resolve));
  const BLOG = `http://127.0.0.1:${(blogServer.address() as AddressInfo).port}`;
  await page.goto(`${BLOG}/post`);
  const frame = page.frameLocator('iframe');
  const canvas = frame.getByRole('img', { name: `Animation of solution ${walker.id}` });
  await expect(canvas).toHaveAttribute('data-world-view', /\d/);
  // It fills the frame (480 × 270 is the player's 16:9) and animates.
  const box = await canvas.boundingBox();
  expect(box && [Math.round(box.width), Math.round(box.height)]).toEqual([480, 270]);
  const first = Number(await canvas.getAttribute('data-frame'));
  await expect.poll(async () => Number(await canvas.getAttribute('data-frame'))).not.toBe(first);
  // Its pixels change from frame to frame, too.
  const picture = () => canvas.evaluate((c) => (c as HTMLCanvasElement).toDataURL());
  const before = await picture();
  await expect.poll(picture).not.toBe(before);
  const link = frame.getByRole('link', { name: 'crowdanim ↗' });
  await expect(link).toHaveAttribute('href', `/solutions/${walker.id}`);
  await expect(link).toHaveAttribute('target', '_blank');
  await expect(frame.getByRole('navigation')).toHaveCount(0);
  // A frame of another shape letterboxes the 16:9 picture: 300 × 300 shows it 300 × 168.75, centred.
  await page.evaluate((src) => {
    const square = document.createElement('iframe');
    Object.assign(square, { src, width: '300', height: '300', title: 'square' });
    document.body.append(square);
  }, `${BASE_URL}/embed/${walker.id}`);
  const squareCanvas = page.frameLocator('iframe[title="square"]').getByRole('img', { name: `Animation of solution ${walker.id}` });
  await expect(squareCanvas).toHaveAttribute('data-world-view', /\d/);
  const squareFrame = (await page.locator('iframe[title="square"]').boundingBox())!;
  const squareBox = (await squareCanvas.boundingBox())!;
  expect([squareBox.width, squareBox.height]).toEqual([300, 168.75]);
  expect(squareBox.y - squareFrame.y).toBeCloseTo((300 - 168.75) / 2, 0);
  // The player alone: no studio chunk, no export code.
  expect(scripts.length).toBeGreaterThan(0);
  for (const script of scripts) expect(script).not.toMatch(/StudioPage|ExportPanel|job-|worker/);
  await screenshot(page, 'embed-iframe');
  await new Promise((resolve) => blogServer.close(resolve));
});

test("the solution page's HTML names the poster as its og:image", async ({ request }) => {
  const walker = await demoWalker(request);
  const html = await (await request.get(`/solutions/${walker.id}`)).text();
  const image = /<meta property="og:image" content="([^"]+)"/.exec(html)?.[1];
  expect(image).toBe(`${BASE_URL}/api/solutions/${walker.id}/poster.png`);
  const poster = await request.get(image!);
  expect(poster.headers()['content-type']).toBe('image/png');
  expect(pngSize(Buffer.from(await poster.body()))).toEqual({ width: 1200, height: 630 });
});
