packages:
  - packages/*
  - e2e
onlyBuiltDependencies:
  - better-sqlite3
  - esbuild
ignoredBuiltDependencies:
  - core-js
