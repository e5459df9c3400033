-- 010: a solution's character has a name (issue #29): its config's own
-- skeleton's description, '' for a built-in skeleton (the API names those
-- by their built-in description). Filled at upload; existing rows here.
ALTER TABLE solutions ADD COLUMN character_name TEXT NOT NULL DEFAULT '';
UPDATE solutions SET character_name = COALESCE(
  (SELECT json_extract(p.config, '$.skeleton.description') FROM solution_payloads p
    WHERE p.solution_id = solutions.id AND json_type(p.config, '$.skeleton') = 'object'),
  '');
