packages:
  - packages/*
  - e2e
onlyBuiltDependencies:
  - better-sqlite3
  - esbuild
ignoredBuiltDependencies:
  - core-js
  # bullmq's optional native msgpack speed-up; the plain JS fallback is enough for shard messages.
  - msgpackr-extract
