/// <reference lib="webworker" />
// "Try it" runs here, off the page's thread: core's dropTest on the skeleton being edited.
import { dropTest, parseSkeletonSpec } from '@crowdanim/core/sim';
import { toDropWorkerSchema, type FromDropWorker } from './drop-protocol';

const scope = self as unknown as DedicatedWorkerGlobalScope;
scope.addEventListener('message', (event: MessageEvent<unknown>) => {
  const parsed = toDropWorkerSchema.safeParse(event.data);
  if (!parsed.success) return;
  const { requestId, spec } = parsed.data;
  let reply: FromDropWorker;
  try {
    const result = dropTest(parseSkeletonSpec(spec));
    reply = { type: 'result', requestId, clip: new Uint8Array(result.clip), summary: result.summary, standsHeld: result.standsHeld, standsLimp: result.standsLimp };
  } catch (e) {
    reply = { type: 'error', requestId, message: e instanceof Error ? e.message : String(e) };
  }
  scope.postMessage(reply, reply.type === 'result' ? [reply.clip.buffer] : []);
});
