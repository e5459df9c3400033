-- 001: raters, solutions, rating tasks, ratings, and a small key/value table.
-- Times are milliseconds since the Unix epoch (UTC).

CREATE TABLE meta (
  key   TEXT PRIMARY KEY,
  value TEXT NOT NULL
) STRICT;

-- An anonymous rater; the bearer token is stored only as its SHA-256 hash.
CREATE TABLE raters (
  id         TEXT PRIMARY KEY,
  token_hash BLOB NOT NULL UNIQUE,
  created_at INTEGER NOT NULL
) STRICT;

-- A solution: what the crowd rates. Its large immutable parts (config JSON,
-- genome and clip BLOBs) live in solution_payloads, one row each: SQLite
-- rewrites a whole row on UPDATE, and a solution's counters change with every
-- lease and vote, so keeping 20-40 KB of BLOBs out of this row makes each of
-- those updates several times cheaper.
CREATE TABLE solutions (
  id             INTEGER PRIMARY KEY AUTOINCREMENT,
  skeleton       TEXT    NOT NULL,
  network        TEXT    NOT NULL,          -- layer sizes, e.g. "21:30:30:30:4"
  fitness        REAL    NOT NULL,          -- the server's own re-simulated fitness
  source         TEXT    NOT NULL,          -- browser | batch | api | demo
  parent_id      INTEGER REFERENCES solutions (id),
  generation     INTEGER CHECK (generation IS NULL OR generation >= 0),
  contributor_id TEXT    REFERENCES raters (id),   -- NULL for the demo set
  created_at     INTEGER NOT NULL,
  -- Aggregates, kept in step with the ratings table inside the same transaction.
  vote_sum       INTEGER NOT NULL DEFAULT 0,
  vote_count     INTEGER NOT NULL DEFAULT 0,
  open_leases    INTEGER NOT NULL DEFAULT 0,
  -- votes + open leases, kept by the lease, vote and release updates (a plain
  -- column, not a generated one, so that a vote, which turns a lease into a
  -- vote, leaves the queue indexes alone).
  load           INTEGER NOT NULL DEFAULT 0,
  wilson_lower   REAL    NOT NULL DEFAULT 0,   -- 95% Wilson score lower bound of the average
  uncertain      INTEGER NOT NULL DEFAULT 1,   -- 1 while the 95% interval contains 0.5
  settled        INTEGER NOT NULL DEFAULT 0,   -- 1 once >= 5 votes and the interval excludes 0.5
  shuffle        INTEGER NOT NULL,             -- random tie-break among equal load, redrawn at each lease
  terms          TEXT    NOT NULL,          -- JSON object of fitness terms
  CHECK (vote_count >= 0 AND vote_sum >= 0 AND vote_sum <= vote_count),
  CHECK (open_leases >= 0 AND load = vote_count + open_leases),
  CHECK (uncertain IN (0, 1) AND settled IN (0, 1))
) STRICT;

CREATE TABLE solution_payloads (
  solution_id INTEGER PRIMARY KEY REFERENCES solutions (id),
  config      TEXT NOT NULL,                -- the parsed ExperimentConfig (JSON)
  genome      BLOB NOT NULL,                -- little-endian float32
  clip        BLOB NOT NULL                 -- core's clip encoding
) STRICT;

CREATE INDEX solutions_queue ON solutions (load, shuffle);
CREATE INDEX solutions_active_queue ON solutions (settled, uncertain, load, shuffle);
CREATE INDEX solutions_by_rating ON solutions (wilson_lower DESC, vote_count DESC, id DESC);
CREATE INDEX solutions_by_fitness ON solutions (fitness DESC, id DESC);
CREATE INDEX solutions_skeleton_by_fitness ON solutions (skeleton, fitness DESC, id DESC);
CREATE INDEX solutions_skeleton_recent ON solutions (skeleton, id DESC);
CREATE INDEX solutions_by_parent ON solutions (parent_id) WHERE parent_id IS NOT NULL;

-- A rating task: one solution leased to one rater until expires_at.
-- Open = used 0, released 0, expires_at in the future. `released` is set when
-- an expired lease is handed back to the solution's open_leases count.
CREATE TABLE tasks (
  id          INTEGER PRIMARY KEY AUTOINCREMENT,
  rater_id    TEXT    NOT NULL REFERENCES raters (id),
  solution_id INTEGER NOT NULL REFERENCES solutions (id),
  issued_at   INTEGER NOT NULL,
  expires_at  INTEGER NOT NULL,
  used        INTEGER NOT NULL DEFAULT 0 CHECK (used IN (0, 1)),
  released    INTEGER NOT NULL DEFAULT 0 CHECK (released IN (0, 1)),
  CHECK (expires_at > issued_at),
  CHECK (NOT (used = 1 AND released = 1))
) STRICT;

-- Only open tasks are indexed (a few per active rater), so the sweep for
-- expired leases scans this small index too.
CREATE INDEX tasks_open_by_rater ON tasks (rater_id, expires_at) WHERE used = 0 AND released = 0;

-- A rating: one per rater per solution, each against its own task.
CREATE TABLE ratings (
  id          INTEGER PRIMARY KEY AUTOINCREMENT,
  rater_id    TEXT    NOT NULL REFERENCES raters (id),
  solution_id INTEGER NOT NULL REFERENCES solutions (id),
  task_id     INTEGER NOT NULL REFERENCES tasks (id),
  value       INTEGER NOT NULL CHECK (value IN (0, 1)),
  created_at  INTEGER NOT NULL,
  UNIQUE (rater_id, solution_id)
) STRICT;
