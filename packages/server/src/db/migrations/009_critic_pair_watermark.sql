-- 009: critics learn from pair votes too (issue #28). Like rating_watermark
-- for ratings, each critic and each retraining attempt remembers the newest
-- pair vote it saw: pair votes after it count towards the next automatic
-- retraining, and those up to it tell which solutions a critic learned from.
ALTER TABLE critics ADD COLUMN pair_watermark INTEGER NOT NULL DEFAULT 0;           -- max(pair_votes.id) when its samples were read
ALTER TABLE critic_trainings ADD COLUMN pair_watermark INTEGER NOT NULL DEFAULT 0;  -- the same, for the attempt
