/** `pnpm crowd:export solutions|votes ...`: see src/cli/export.ts (EXPORT_USAGE). */
import { runExport } from '../src/cli/export.js';

process.exitCode = await runExport(process.argv.slice(2));
