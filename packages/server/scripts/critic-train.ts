/**
 * `pnpm critic:train [--db FILE] [--seed N] [--min-votes N] [--epochs N]`:
 * trains the naturalness critic on the server database's rated solutions,
 * prints its held-out AUC and accuracy, and stores it as the newest critic
 * (served at GET /api/critic, also while the server runs). The database is
 * CROWDANIM_DB's (or --db), as for the server. Exit codes: 0, 2 bad
 * arguments, 1 failure (e.g. too few rated solutions).
 */
import { parseArgs } from 'node:util';
import { trainCriticFromDatabase } from '../src/critic/train.js';
import { loadSettings, SettingsError } from '../src/config/env.js';
import { migrate } from '../src/db/migrate.js';
import { openDatabase } from '../src/db/open.js';
import { SqliteStore } from '../src/repositories/sqlite-store.js';

async function main(argv: string[]): Promise<number> {
  let values: { db?: string; seed: string; 'min-votes': string; epochs?: string };
  try {
    ({ values } = parseArgs({
      args: argv,
      options: { db: { type: 'string' }, seed: { type: 'string', default: '1' }, 'min-votes': { type: 'string', default: '1' }, epochs: { type: 'string' } },
      strict: true,
    }) as { values: typeof values });
  } catch (error) {
    console.error(`critic:train: ${(error as Error).message}`);
    return 2;
  }
  const numbers = { seed: Number(values.seed), minVotes: Number(values['min-votes']), epochs: values.epochs === undefined ? undefined : Number(values.epochs) };
  for (const [name, value] of Object.entries(numbers)) {
    if (value !== undefined && (!Number.isInteger(value) || value < 0)) {
      console.error(`critic:train: --${name === 'minVotes' ? 'min-votes' : name} must be a non-negative integer`);
      return 2;
    }
  }
  let dbFile: string;
  try {
    dbFile = loadSettings(process.env, values.db === undefined ? [] : ['--db', values.db]).dbFile;
  } catch (error) {
    if (error instanceof SettingsError) {
      console.error(`critic:train: ${error.message}`);
      return 2;
    }
    throw error;
  }
  const db = openDatabase(dbFile);
  try {
    migrate(db);
    const trained = await trainCriticFromDatabase(new SqliteStore(db), {
      seed: numbers.seed,
      minVotes: numbers.minVotes,
      ...(numbers.epochs !== undefined ? { epochs: numbers.epochs } : {}),
      now: Date.now,
    });
    const { auc, accuracy, folds, pairAccuracy, heldOutPairs } = trained.metrics;
    console.log(
      `critic ${trained.id}: ${trained.solutions} rated solutions (${trained.ratings} ratings); held-out metrics from ${folds}-fold cross-validation (each solution scored by a critic trained without it), the stored critic trained on all`,
    );
    // NaN as before when the binary labels are of one class (or none): the AUC is undefined.
    console.log(`critic_auc: ${auc === null ? 'NaN' : auc.toFixed(3)}`);
    console.log(`critic_accuracy: ${accuracy.toFixed(3)}`);
    if (pairAccuracy !== null) console.log(`critic_pair_accuracy: ${pairAccuracy.toFixed(3)} (${heldOutPairs} held-out pair votes)`);
    return 0;
  } catch (error) {
    console.error(`critic:train: ${(error as Error).message}`);
    return 1;
  } finally {
    db.close();
  }
}

void main(process.argv.slice(2)).then((code) => process.exit(code));
