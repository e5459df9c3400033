-- 007: the server retrains the critic by itself. Every attempt is kept
-- (accepted or not, visible to the admin at GET /api/critic/status), each
-- critic remembers the newest rating it saw, and each solution remembers
-- what the newest critic predicts for it and which critic that was.
ALTER TABLE critics ADD COLUMN rating_watermark INTEGER NOT NULL DEFAULT 0;  -- max(ratings.id) when its samples were read

CREATE TABLE critic_trainings (
  id               INTEGER PRIMARY KEY AUTOINCREMENT,
  trigger          TEXT    NOT NULL CHECK (trigger IN ('ratings', 'admin')),
  started_at       INTEGER NOT NULL,
  finished_at      INTEGER,
  outcome          TEXT    NOT NULL CHECK (outcome IN ('running', 'accepted', 'rejected', 'failed')),
  reason           TEXT,
  critic_id        INTEGER REFERENCES critics (id),
  auc              REAL,
  accuracy         REAL,
  solutions        INTEGER NOT NULL DEFAULT 0 CHECK (solutions >= 0),
  ratings          INTEGER NOT NULL DEFAULT 0 CHECK (ratings >= 0),
  rating_watermark INTEGER NOT NULL DEFAULT 0   -- max(ratings.id) when its samples were read
) STRICT;

ALTER TABLE solutions ADD COLUMN critic_score REAL CHECK (critic_score IS NULL OR (critic_score >= 0 AND critic_score <= 1));
ALTER TABLE solutions ADD COLUMN critic_id INTEGER REFERENCES critics (id);
