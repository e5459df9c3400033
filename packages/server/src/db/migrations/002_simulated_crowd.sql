-- 002: a simulated crowd (tests and experiments only). A server started with
-- CROWDANIM_SIMULATION=1 admits only simulated raters, so its database holds
-- simulated raters and votes and nothing else; a normal server refuses them.
-- The flags make each row say what it is wherever it goes (exports, copies).
ALTER TABLE raters ADD COLUMN simulated INTEGER NOT NULL DEFAULT 0 CHECK (simulated IN (0, 1));
ALTER TABLE ratings ADD COLUMN simulated INTEGER NOT NULL DEFAULT 0 CHECK (simulated IN (0, 1));
