-- Conversations imported from the original studies (`gda import-study`).
-- An imported assignment names the study folder and uid it came from; its
-- assignment_id is "study:<folder>:<uid>", so importing a folder twice adds
-- nothing. The one-task HITs of the later study asked the survey's use_*
-- items only about the task given, so those three answers may be NULL (not
-- asked); the table is rebuilt for that (SQLite cannot relax NOT NULL in place).
ALTER TABLE assignments ADD COLUMN imported_from TEXT;  -- "<folder>/<uid>", NULL for live assignments
CREATE INDEX assignments_by_import ON assignments(imported_from) WHERE imported_from IS NOT NULL;

CREATE TABLE surveys_new (
  assignment INTEGER PRIMARY KEY REFERENCES assignments(id),
  tasks_easy INTEGER NOT NULL CHECK (tasks_easy BETWEEN 0 AND 6),
  understood INTEGER NOT NULL CHECK (understood BETWEEN 0 AND 6),
  frustrated INTEGER NOT NULL CHECK (frustrated BETWEEN 0 AND 6),
  object_qs INTEGER NOT NULL CHECK (object_qs BETWEEN 0 AND 6),
  use_navigation INTEGER CHECK (use_navigation BETWEEN 0 AND 6),  -- NULL: not asked
  use_delivery INTEGER CHECK (use_delivery BETWEEN 0 AND 6),
  use_relocation INTEGER CHECK (use_relocation BETWEEN 0 AND 6),
  comment TEXT NOT NULL DEFAULT '',
  submitted_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ','now'))
);
INSERT INTO surveys_new SELECT * FROM surveys;
DROP TABLE surveys;
ALTER TABLE surveys_new RENAME TO surveys;

-- Labels and synonymy answers are read by turn; an import writes thousands.
CREATE INDEX IF NOT EXISTS concept_labels_by_turn ON concept_labels(turn);
CREATE INDEX IF NOT EXISTS synonymy_answers_by_turn ON synonymy_answers(turn);
