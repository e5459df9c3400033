// Rewrites golden.json from Node's results: run only after a deliberate change of motion.
import { writeFileSync } from 'node:fs';
import { computeGoldenHashes } from './cases.js';

const hashes = await computeGoldenHashes();
writeFileSync(new URL('./golden.json', import.meta.url), `${JSON.stringify(hashes, null, 2)}\n`);
console.log(`wrote ${Object.keys(hashes).length} golden hashes`);
