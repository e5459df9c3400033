-- 003 (SQLite's 009): each critic and retraining attempt remembers the newest
-- pair vote it saw, as rating_watermark does for ratings.
ALTER TABLE critics ADD COLUMN pair_watermark BIGINT NOT NULL DEFAULT 0;
ALTER TABLE critic_trainings ADD COLUMN pair_watermark BIGINT NOT NULL DEFAULT 0;
