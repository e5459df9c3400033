-- 004: a solution's character has a name (SQLite's 010): its config's own
-- skeleton's description, '' for a built-in skeleton.
ALTER TABLE solutions ADD COLUMN character_name TEXT NOT NULL DEFAULT '';
UPDATE solutions s SET character_name = COALESCE(p.config::jsonb -> 'skeleton' ->> 'description', '')
  FROM solution_payloads p
  WHERE p.solution_id = s.id AND jsonb_typeof(p.config::jsonb -> 'skeleton') = 'object';
