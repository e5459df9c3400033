-- 004: a crowd you can trust (gold checks, glitch flags, reliability, bans,
-- display names, admin log).

-- Gold checks: a solution an admin marked known-good (1) or known-poor (0).
-- Votes on it score the rater (ratings.gold) and never enter vote_sum /
-- vote_count; gold_sum / gold_count keep their own tally.
ALTER TABLE solutions ADD COLUMN gold INTEGER CHECK (gold IS NULL OR gold IN (0, 1));
ALTER TABLE solutions ADD COLUMN gold_sum INTEGER NOT NULL DEFAULT 0 CHECK (gold_sum >= 0);
ALTER TABLE solutions ADD COLUMN gold_count INTEGER NOT NULL DEFAULT 0 CHECK (gold_count >= gold_sum);
-- Hidden by an admin: out of the gallery and of the rating queue, still stored.
ALTER TABLE solutions ADD COLUMN hidden INTEGER NOT NULL DEFAULT 0 CHECK (hidden IN (0, 1));
-- Raters who flagged the motion as a physics glitch (with their vote).
ALTER TABLE solutions ADD COLUMN glitch_flags INTEGER NOT NULL DEFAULT 0 CHECK (glitch_flags >= 0);
-- The reliability-weighted probability of "good" from the last fit; NULL before.
ALTER TABLE solutions ADD COLUMN weighted REAL CHECK (weighted IS NULL OR (weighted >= 0 AND weighted <= 1));

-- Opt-in name for leaderboards (validated; shown as text only).
ALTER TABLE raters ADD COLUMN display_name TEXT;
ALTER TABLE raters ADD COLUMN banned INTEGER NOT NULL DEFAULT 0 CHECK (banned IN (0, 1));
-- The fitted reliability: balanced accuracy (sensitivity + specificity) / 2 of the two-coin Dawid–Skene model; NULL before a fit.
ALTER TABLE raters ADD COLUMN reliability REAL CHECK (reliability IS NULL OR (reliability >= 0 AND reliability <= 1));
-- 1 when the last fit down-weighted this rater's votes (low gold accuracy or reliability, or banned).
ALTER TABLE raters ADD COLUMN down_weighted INTEGER NOT NULL DEFAULT 0 CHECK (down_weighted IN (0, 1));

-- A gold task holds no lease count on its solution (gold solutions have no target).
ALTER TABLE tasks ADD COLUMN gold INTEGER NOT NULL DEFAULT 0 CHECK (gold IN (0, 1));
-- A vote on a gold solution, and the glitch flag that came with a vote.
ALTER TABLE ratings ADD COLUMN gold INTEGER NOT NULL DEFAULT 0 CHECK (gold IN (0, 1));
ALTER TABLE ratings ADD COLUMN glitch INTEGER NOT NULL DEFAULT 0 CHECK (glitch IN (0, 1));

CREATE INDEX solutions_gold ON solutions (id) WHERE gold IS NOT NULL;

-- Every admin action, by the API (via 'api') or the command (via 'cli').
CREATE TABLE admin_log (
  id      INTEGER PRIMARY KEY AUTOINCREMENT,
  at      INTEGER NOT NULL,
  via     TEXT    NOT NULL CHECK (via IN ('api', 'cli')),
  action  TEXT    NOT NULL,
  target  TEXT    NOT NULL,
  detail  TEXT    NOT NULL          -- JSON
) STRICT;
