// Prints the plain "N passed, N failed" line from the test reports that exist
// (vitest's JSON report, and Playwright's once e2e runs), and exits non-zero
// when a report is missing or anything failed.
import { existsSync, readFileSync } from 'node:fs';

const reports = [
  {
    file: 'test-results/vitest.json',
    // A run that failed outside any test (a config error, an unhandled error) counts as one failure.
    read: (r) => ({
      passed: r.numPassedTests,
      failed: r.numFailedTests + (r.numFailedTestSuites ?? 0) + (r.success === false && r.numFailedTests === 0 && (r.numFailedTestSuites ?? 0) === 0 ? 1 : 0),
      skipped: r.numPendingTests + r.numTodoTests,
    }),
  },
  { file: 'test-results/e2e.json', read: (r) => ({ passed: r.stats.expected, failed: r.stats.unexpected + r.stats.flaky, skipped: r.stats.skipped }) },
];

let passed = 0;
let failed = 0;
let skipped = 0;
for (const report of reports) {
  if (!existsSync(report.file)) {
    if (report.optional) continue;
    console.error(`test-summary: ${report.file} is missing (did the tests run?)`);
    failed++;
    continue;
  }
  const counts = report.read(JSON.parse(readFileSync(report.file, 'utf8')));
  passed += counts.passed;
  failed += counts.failed;
  skipped += counts.skipped;
}
console.log(`${passed} passed, ${failed} failed${skipped ? `, ${skipped} skipped` : ''}`);
process.exit(failed > 0 || passed === 0 ? 1 : 0);
