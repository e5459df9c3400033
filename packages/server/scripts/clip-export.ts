/** `pnpm clip:export ...`: see src/cli/clip-export.ts (CLIP_EXPORT_USAGE). */
import { runClipExport } from '../src/cli/clip-export.js';

process.exitCode = await runClipExport(process.argv.slice(2));
