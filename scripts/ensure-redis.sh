#!/usr/bin/env bash
# The queue tests (packages/worker/src/queue) start a real Redis 7 server of
# their own on a temporary port: Debian's redis-server (REDIS_SERVER names
# another binary). Installs the package when the binary is missing; does
# nothing otherwise. Nothing is started here.
set -euo pipefail
REDIS=${REDIS_SERVER:-redis-server}
if command -v "$REDIS" >/dev/null 2>&1; then exit 0; fi
echo "ensure-redis: $REDIS not found; installing Debian's redis-server package"
SUDO=""
if [ "$(id -u)" != 0 ]; then SUDO="sudo"; fi
$SUDO apt-get update -qq
# A service the package may start on 6379 is not used: the tests start their own.
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq redis-server >/dev/null
command -v "$REDIS" >/dev/null 2>&1 || { echo "ensure-redis: $REDIS is still missing after apt-get install redis-server" >&2; exit 1; }
