/** `pnpm crowd:migrate-db --from SOURCE --to TARGET`: see src/cli/migrate-db.ts (MIGRATE_DB_USAGE). */
import { runMigrateDb } from '../src/cli/migrate-db.js';

process.exitCode = await runMigrateDb(process.argv.slice(2));
