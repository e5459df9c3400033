#!/usr/bin/env bash
# Installs what the project needs on a fresh machine that has Node 20 and npm:
# pnpm at the pinned version, then every workspace dependency from the lockfile
# (better-sqlite3 compiles from source here, about a minute on a cold store).
set -euo pipefail
cd "$(dirname "$0")/.."
PNPM_VERSION=$(node -p "require('./package.json').packageManager.split('@')[1]")
if ! command -v pnpm >/dev/null 2>&1 || [ "$(pnpm -v 2>/dev/null)" != "$PNPM_VERSION" ]; then
  echo "bootstrap: installing pnpm@$PNPM_VERSION with npm"
  npm install -g "pnpm@$PNPM_VERSION" >/dev/null || {
    echo "bootstrap: could not install pnpm globally; run: sudo npm install -g pnpm@$PNPM_VERSION" >&2
    exit 1
  }
fi
pnpm install --frozen-lockfile
