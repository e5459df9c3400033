// A worker_threads entry for the pool's failure tests: it behaves like the
// real evaluator except as CROWDANIM_FAULT says:
//   crash-once   exit on the first job of the whole test (marker file CROWDANIM_FAULT_MARKER)
//   hang-once    loop forever on the first job of the whole test
//   crash-always exit on every job
import { existsSync, writeFileSync } from 'node:fs';
import { parentPort } from 'node:worker_threads';
import { createEvaluatorHandler } from '../src/evaluator.js';

const port = parentPort!;
const fault = process.env.CROWDANIM_FAULT ?? '';
const marker = process.env.CROWDANIM_FAULT_MARKER ?? '';
const handle = createEvaluatorHandler((message, transfer) => port.postMessage(message, transfer ?? []));

function firstJobOfTest(): boolean {
  if (existsSync(marker)) return false;
  writeFileSync(marker, 'tripped');
  return true;
}

port.on('message', (data: { type?: string }) => {
  if (data.type === 'evaluate') {
    if (fault === 'crash-always') process.exit(3);
    if (fault === 'crash-once' && firstJobOfTest()) process.exit(3);
    if (fault === 'hang-once' && firstJobOfTest()) for (;;);
  }
  handle(data);
});
port.postMessage({ type: 'ready' });
