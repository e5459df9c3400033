// Bundled for Chromium by golden.test.ts: exposes the golden computation to the page.
import { ControllerKernel } from '../../src/controller/kernel.js';
import { networkLayout } from '../../src/controller/layout.js';
import { computeGoldenHashes } from './cases.js';

(globalThis as unknown as { crowdanimGolden: typeof computeGoldenHashes }).crowdanimGolden = computeGoldenHashes;
// Which path summed the controllers here (the hashes must match Node's either way).
(globalThis as unknown as { crowdanimKernelSimd: () => boolean }).crowdanimKernelSimd = () => new ControllerKernel(networkLayout([3, 2])).usesSimd;
