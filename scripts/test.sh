#!/usr/bin/env bash
# The whole test suite: type check, lint (eslint.config.js), the docs check
# (scripts/check-docs.mjs: relative links and pnpm scripts), then every
# package's vitest tests and the Playwright e2e tests, ending with
# "N passed, N failed".
set -u
cd "$(dirname "$0")/.."
rm -rf test-results
if ! pnpm typecheck; then
  echo "typecheck failed"
  echo "0 passed, 1 failed"
  exit 1
fi
if ! pnpm lint; then
  echo "lint failed (pnpm lint names each problem)"
  echo "0 passed, 1 failed"
  exit 1
fi
if ! node scripts/check-docs.mjs --self-test || ! pnpm --silent docs:check; then
  echo "docs check failed (scripts/check-docs.mjs names each problem)"
  echo "0 passed, 1 failed"
  exit 1
fi
pnpm test:unit
unit=$?
# End to end: the real server serving the freshly built client, in Chromium.
if pnpm build; then
  pnpm e2e
  e2e=$?
else
  echo "build failed: the e2e tests cannot run"
  e2e=1
fi
node scripts/test-summary.mjs
summary=$?
exit $((unit != 0 || e2e != 0 || summary != 0))
