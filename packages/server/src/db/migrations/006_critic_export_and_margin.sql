-- 006: the critic as a tfjs LayersModel (served at /api/critic/model.json
-- and /api/critic/weights.bin), and each solution's distance from the newest
-- critic's decision boundary, which policy `active` uses to break ties
-- (the least sure first).
ALTER TABLE critics ADD COLUMN tfjs_model TEXT;      -- model.json (its weightsManifest names weights.bin)
ALTER TABLE critics ADD COLUMN tfjs_weights BLOB;    -- weights.bin
-- |score - 0.5| under the newest critic; 0 without one (as unsure as can be).
ALTER TABLE solutions ADD COLUMN critic_margin REAL NOT NULL DEFAULT 0 CHECK (critic_margin >= 0 AND critic_margin <= 0.5);
