-- 005: the active policy's queue index exists only while a server with
-- CROWDANIM_ASSIGNMENT=active uses the database: every lease moves a row in
-- each queue index, so under `fewest` (the default) this one was pure cost.
-- SolutionsRepository.useActiveQueue() creates it (IF NOT EXISTS) at start;
-- a `fewest` server drops it again.
DROP INDEX solutions_active_queue;
