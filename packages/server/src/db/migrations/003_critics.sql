-- 003: trained naturalness critics (pnpm critic:train), newest served at GET /api/critic.
CREATE TABLE critics (
  id         INTEGER PRIMARY KEY AUTOINCREMENT,
  created_at INTEGER NOT NULL,
  ratings    INTEGER NOT NULL CHECK (ratings >= 0),   -- votes behind the training samples
  solutions  INTEGER NOT NULL CHECK (solutions >= 0), -- rated solutions it learned from
  auc        REAL,                                     -- held-out ROC AUC (NULL when one class is missing)
  accuracy   REAL    NOT NULL,
  metrics    TEXT    NOT NULL,                         -- JSON: core's CriticMetrics
  model      TEXT    NOT NULL                          -- JSON: core's CriticModel (versioned format)
) STRICT;
