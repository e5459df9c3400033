#!/usr/bin/env bash
# The server's tests (packages/server, src/test-support/postgres-server.ts)
# and its benchmark start a real PostgreSQL 15+ server of their own on a
# temporary data directory and port: Debian's postgresql package (initdb and
# pg_ctl, on PATH or in /usr/lib/postgresql/<version>/bin). Installs the
# package when they are missing; does nothing otherwise. Nothing is started
# here.
set -euo pipefail
found() {
  command -v initdb >/dev/null 2>&1 && command -v pg_ctl >/dev/null 2>&1 && return 0
  compgen -G '/usr/lib/postgresql/*/bin/initdb' >/dev/null 2>&1
}
if found; then exit 0; fi
echo "ensure-postgres: initdb/pg_ctl not found; installing Debian's postgresql package"
SUDO=""
if [ "$(id -u)" != 0 ]; then SUDO="sudo"; fi
$SUDO apt-get update -qq
# The cluster the package may create and start on 5432 is not used: the tests start their own.
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq postgresql >/dev/null
found || { echo "ensure-postgres: initdb/pg_ctl are still missing after apt-get install postgresql" >&2; exit 1; }
