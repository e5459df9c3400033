// Bundled for Chromium by golden.test.ts: exposes the golden computation to the page.
import { computeGoldenHashes } from './cases.js';

(globalThis as unknown as { crowdanimGolden: typeof computeGoldenHashes }).crowdanimGolden = computeGoldenHashes;
