-- 008: pair tasks ("which of these two looks more natural?") and their votes.
-- A pair task is a row of `tasks` with the right-hand solution in
-- other_solution_id (solution_id is the left one): it is leased, expires, is
-- fetched ahead and released like a single task. Its lease counts in
-- pair_leases of both solutions, never in open_leases/load, so the single
-- queue and its CHECKs stay as they were.
ALTER TABLE tasks ADD COLUMN other_solution_id INTEGER REFERENCES solutions (id);

-- A pair vote: the rater's answer to one pair task. Gold pairs (a poor gold
-- against a good one) score the rater and stay out of the tallies and scores.
CREATE TABLE pair_votes (
  id         INTEGER PRIMARY KEY AUTOINCREMENT,
  rater_id   TEXT    NOT NULL REFERENCES raters (id),
  task_id    INTEGER NOT NULL UNIQUE REFERENCES tasks (id),
  left_id    INTEGER NOT NULL REFERENCES solutions (id),
  right_id   INTEGER NOT NULL REFERENCES solutions (id),
  choice     TEXT    NOT NULL CHECK (choice IN ('left', 'right', 'tie')),
  created_at INTEGER NOT NULL,
  simulated  INTEGER NOT NULL DEFAULT 0 CHECK (simulated IN (0, 1)),
  gold       INTEGER NOT NULL DEFAULT 0 CHECK (gold IN (0, 1)),
  CHECK (left_id <> right_id)
) STRICT;

CREATE INDEX pair_votes_by_rater_left ON pair_votes (rater_id, left_id);
CREATE INDEX pair_votes_by_rater_right ON pair_votes (rater_id, right_id);

-- Tallies kept in step with pair_votes (gold pairs left out), the open pair
-- leases, and the Bradley-Terry fit (NULL before the solution's first pair
-- vote; refreshed in the background after pair votes).
ALTER TABLE solutions ADD COLUMN pair_leases INTEGER NOT NULL DEFAULT 0 CHECK (pair_leases >= 0);
-- pair_leases + wins + losses + ties: the pair queue's key (a plain column, as load is).
ALTER TABLE solutions ADD COLUMN pair_load   INTEGER NOT NULL DEFAULT 0 CHECK (pair_load >= 0);
ALTER TABLE solutions ADD COLUMN pair_wins   INTEGER NOT NULL DEFAULT 0 CHECK (pair_wins >= 0);
ALTER TABLE solutions ADD COLUMN pair_losses INTEGER NOT NULL DEFAULT 0 CHECK (pair_losses >= 0);
ALTER TABLE solutions ADD COLUMN pair_ties   INTEGER NOT NULL DEFAULT 0 CHECK (pair_ties >= 0);
ALTER TABLE solutions ADD COLUMN bt_score    REAL;
ALTER TABLE solutions ADD COLUMN bt_sd       REAL CHECK (bt_sd IS NULL OR bt_sd >= 0);

CREATE INDEX solutions_pair_queue ON solutions (pair_load, shuffle) WHERE gold IS NULL;
CREATE INDEX solutions_pair_partners ON solutions (skeleton, pair_load) WHERE gold IS NULL;
