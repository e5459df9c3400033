/** `pnpm crowd:admin ...`: see src/cli/admin.ts (ADMIN_USAGE). */
import { runAdmin } from '../src/cli/admin.js';

process.exitCode = await runAdmin(process.argv.slice(2));
