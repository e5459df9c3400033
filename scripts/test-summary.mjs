// Prints the plain "N passed, N failed" line from the test reports that exist
// (vitest's JSON report, and Playwright's once e2e runs), and exits non-zero
// when a report is missing or anything failed.
import { existsSync, readFileSync } from 'node:fs';

const reports = [
  {
    file: 'test-results/vitest.json',
    // A file that failed outside its tests (an import or setup error) counts as one failure, and so
    // does a run that failed with no failing test or file (an unhandled error); a failing test counts
    // once, not again for its file and its describe blocks.
    read: (r) => {
      const brokenFiles = (r.testResults ?? []).filter((file) => file.status === 'failed' && !(file.assertionResults ?? []).some((a) => a.status === 'failed')).length;
      const unexplained = r.success === false && r.numFailedTests === 0 && brokenFiles === 0 ? 1 : 0;
      return { passed: r.numPassedTests, failed: r.numFailedTests + brokenFiles + unexplained, skipped: r.numPendingTests + r.numTodoTests };
    },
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
