/**
 * `pnpm crowd:simulate --server URL [--raters N] [--noise P] [--judge FILE] [--seed N] [--max-votes N] [--follow]`:
 * a simulated crowd rating everything a simulated-crowd server
 * (CROWDANIM_SIMULATION=1) has left, through its API; with --follow it
 * stays and rates new solutions as they arrive (beside `pnpm crowd:loop`)
 * until SIGINT or SIGTERM. Exit codes: 0, 2 bad arguments, 1 failure.
 */
import { parseArgs } from 'node:util';
import { followCrowd, loadJudge, simulateCrowd } from './simulate.js';

async function main(argv: string[]): Promise<number> {
  let values: Record<string, string | boolean | undefined>;
  try {
    ({ values } = parseArgs({
      args: argv,
      options: {
        server: { type: 'string' },
        raters: { type: 'string', default: '12' },
        noise: { type: 'string', default: '0.2' },
        judge: { type: 'string' },
        seed: { type: 'string', default: '1' },
        'max-votes': { type: 'string' },
        follow: { type: 'boolean', default: false },
        'poll-ms': { type: 'string', default: '500' },
      },
      strict: true,
    }));
  } catch (error) {
    console.error(`crowd:simulate: ${(error as Error).message}`);
    return 2;
  }
  const raters = Number(values.raters);
  const noise = Number(values.noise);
  const seed = Number(values.seed);
  const maxVotes = values['max-votes'] === undefined ? undefined : Number(values['max-votes']);
  const pollMs = Number(values['poll-ms']);
  const server = typeof values.server === 'string' ? values.server : undefined;
  const problems = [
    server === undefined || !/^https?:\/\//.test(server) ? '--server must be an http(s) URL' : '',
    !Number.isInteger(pollMs) || pollMs < 10 ? '--poll-ms must be an integer of at least 10' : '',
    !Number.isInteger(raters) || raters < 1 ? '--raters must be a positive integer' : '',
    !(noise >= 0 && noise <= 0.5) ? '--noise must be in 0..0.5' : '',
    !Number.isInteger(seed) || seed < 0 ? '--seed must be a non-negative integer' : '',
    maxVotes !== undefined && (!Number.isInteger(maxVotes) || maxVotes < 1) ? '--max-votes must be a positive integer' : '',
  ].filter(Boolean);
  if (problems.length > 0) {
    console.error(`crowd:simulate: ${problems.join('; ')}`);
    return 2;
  }
  try {
    const judge = typeof values.judge === 'string' ? await loadJudge(values.judge) : undefined;
    const options = {
      server: server!.replace(/\/+$/, ''),
      raters,
      noise,
      seed,
      ...(judge ? { judge } : {}),
      ...(maxVotes !== undefined ? { maxVotes } : {}),
    };
    let report;
    if (values.follow === true) {
      const stop = new AbortController();
      process.once('SIGINT', () => stop.abort());
      process.once('SIGTERM', () => stop.abort());
      console.log(`crowd:simulate: following ${options.server} (${raters} raters); SIGINT or SIGTERM ends it`);
      report = await followCrowd({ ...options, pollMs }, stop.signal);
    } else {
      report = await simulateCrowd(options);
    }
    console.log(`${report.raters} simulated raters cast ${report.votes} votes (${report.yes} yes)`);
    return 0;
  } catch (error) {
    console.error(`crowd:simulate: ${(error as Error).message}`);
    return 1;
  }
}

void main(process.argv.slice(2)).then((code) => process.exit(code));
