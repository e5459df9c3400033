/**
 * `pnpm worker:serve --queue redis://HOST:PORT [--concurrency N]`: a
 * long-running evaluation worker for `pnpm batch --queue` (see
 * packages/worker/README.md, "Queue workers"). SIGTERM or SIGINT finishes the
 * running shards, returns their results and exits 0; a second one leaves them
 * to BullMQ's stalled-job check and exits at once. Exit codes: 0 stopped,
 * 2 bad arguments, 1 failure (Redis unreachable).
 */
import { availableParallelism } from 'node:os';
import { parseArgs } from 'node:util';
import { parseRedisUrl } from '../queue/protocol.js';
import { serveQueue } from '../queue/serve.js';

export const SERVE_HELP = `Usage: pnpm worker:serve --queue redis://HOST:PORT [options]

Takes shards of batch runs (pnpm batch --queue) from a BullMQ queue on Redis,
evaluates them and returns the results, until SIGTERM or SIGINT.

  --queue URL            the Redis server of the queue (redis://HOST:PORT)
  --concurrency N        shards evaluated at once, one worker thread each
                         (default: one per core)
  --lock-ms MS           BullMQ's job lock: a worker that dies gives its shards
                         back after about this long (default 10000)
  --queue-name NAME      the BullMQ queue (default crowdanim-eval)
  --help                 this text`;

function integer(flag: string, text: string, min: number): number {
  if (!/^\d+$/.test(text.trim()) || Number(text) < min) throw new Error(`--${flag} must be an integer of at least ${min}, got "${text}"`);
  return Number(text);
}

export async function main(argv: string[]): Promise<number> {
  let url: string;
  let concurrency: number;
  let lockMs: number | undefined;
  let queueName: string | undefined;
  try {
    const { values } = parseArgs({
      args: argv,
      strict: true,
      allowPositionals: false,
      options: { queue: { type: 'string' }, concurrency: { type: 'string' }, 'lock-ms': { type: 'string' }, 'queue-name': { type: 'string' }, help: { type: 'boolean' } },
    });
    if (values.help) {
      console.log(SERVE_HELP);
      return 0;
    }
    if (values.queue === undefined) throw new Error('--queue redis://HOST:PORT is required');
    try {
      url = parseRedisUrl(values.queue).href;
    } catch (error) {
      throw new Error(`--queue ${(error as Error).message}`);
    }
    concurrency = values.concurrency === undefined ? availableParallelism() : integer('concurrency', values.concurrency, 1);
    if (values['lock-ms'] !== undefined) lockMs = integer('lock-ms', values['lock-ms'], 500);
    queueName = values['queue-name'];
  } catch (error) {
    console.error(`worker:serve: ${(error as Error).message} (see --help)`);
    return 2;
  }
  let server: Awaited<ReturnType<typeof serveQueue>>;
  try {
    server = await serveQueue({ url, concurrency, ...(lockMs === undefined ? {} : { lockMs }), ...(queueName === undefined ? {} : { queueName }) });
    await server.ready;
  } catch (error) {
    console.error(`worker:serve: ${(error as Error).message}`);
    return 1;
  }
  const signalled = await new Promise<NodeJS.Signals>((resolve) => {
    process.once('SIGTERM', () => resolve('SIGTERM'));
    process.once('SIGINT', () => resolve('SIGINT'));
  });
  const running = server.running();
  console.error(`worker:serve: ${signalled}: finishing ${running} running shard${running === 1 ? '' : 's'} (again to leave them to another worker)`);
  const again = () => {
    console.error('worker:serve: leaving the running shards to another worker');
    void server.close(true).then(() => process.exit(0));
  };
  process.once('SIGTERM', again);
  process.once('SIGINT', again);
  await server.close();
  console.error('worker:serve: stopped');
  return 0;
}

if (import.meta.url === `file://${process.argv[1]}`) {
  main(process.argv.slice(2)).then(
    (code) => process.exit(code),
    (error: unknown) => {
      console.error(`worker:serve: ${(error as Error).stack ?? String(error)}`);
      process.exit(1);
    },
  );
}
