/**
 * `pnpm crowd:simulate --server URL [--raters N] [--noise P] [--judge FILE] [--seed N] [--max-votes N]`:
 * a simulated crowd rating everything a simulated-crowd server
 * (CROWDANIM_SIMULATION=1) has left, through its API. Exit codes: 0, 2 bad
 * arguments, 1 failure.
 */
import { parseArgs } from 'node:util';
import { loadJudge, simulateCrowd } from './simulate.js';

async function main(argv: string[]): Promise<number> {
  let values: Record<string, string | undefined>;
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
  const problems = [
    values.server === undefined || !/^https?:\/\//.test(values.server) ? '--server must be an http(s) URL' : '',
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
    const judge = values.judge === undefined ? undefined : await loadJudge(values.judge);
    const report = await simulateCrowd({
      server: values.server!.replace(/\/+$/, ''),
      raters,
      noise,
      seed,
      ...(judge ? { judge } : {}),
      ...(maxVotes !== undefined ? { maxVotes } : {}),
    });
    console.log(`${report.raters} simulated raters cast ${report.votes} votes (${report.yes} yes)`);
    return 0;
  } catch (error) {
    console.error(`crowd:simulate: ${(error as Error).message}`);
    return 1;
  }
}

main(process.argv.slice(2)).then((code) => process.exit(code));
