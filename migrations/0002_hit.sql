-- The HIT service's schema: phases and the agent snapshots they serve, workers
-- and their assignments, one session row per WebSocket connection, one dialog
-- per task of an assignment, every turn (input, output, the agent's per-turn
-- record, timestamps), the concept labels and synonymy answers gathered, and
-- the survey. Times are ISO-8601 UTC text; JSON columns hold JSON text.
CREATE TABLE agent_snapshots (
  id TEXT PRIMARY KEY,
  description TEXT NOT NULL DEFAULT '',
  created_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ','now'))
);

CREATE TABLE phases (
  name TEXT PRIMARY KEY,
  status TEXT NOT NULL DEFAULT 'created' CHECK (status IN ('created', 'open', 'closed')),
  shape TEXT NOT NULL CHECK (shape IN ('paper', 'random', 'init')),
  split TEXT NOT NULL CHECK (split IN ('init', 'train', 'test')),
  nearby TEXT NOT NULL,          -- JSON array of object indices shown for concept questions
  conditions TEXT NOT NULL,      -- JSON array of {"name", "snapshot"}; one per agent condition
  turn_away_repeat INTEGER NOT NULL DEFAULT 1,  -- 1: workers of any other assignment are turned away
  max_turns INTEGER NOT NULL DEFAULT 30,        -- worker turns before "end task" is offered
  created_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ','now')),
  opened_at TEXT,
  closed_at TEXT
);

CREATE TABLE workers (
  id TEXT PRIMARY KEY,           -- MTurk workerId, or "pilot:<id>" in standalone mode
  first_seen_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ','now'))
);

CREATE TABLE assignments (
  id INTEGER PRIMARY KEY,
  assignment_id TEXT NOT NULL UNIQUE,  -- MTurk assignmentId, or "pilot:<id>"
  hit_id TEXT NOT NULL DEFAULT '',
  worker_id TEXT NOT NULL REFERENCES workers(id),
  phase TEXT NOT NULL REFERENCES phases(name),
  mode TEXT NOT NULL CHECK (mode IN ('mturk', 'pilot')),
  condition TEXT NOT NULL,       -- agent condition drawn for this worker
  snapshot_id TEXT NOT NULL,     -- the agent snapshot serving it
  turk_submit_to TEXT NOT NULL DEFAULT '',
  seed INTEGER NOT NULL,
  stage TEXT NOT NULL DEFAULT 'instructions' CHECK (stage IN ('instructions', 'tasks', 'survey', 'submitted')),
  task_index INTEGER NOT NULL DEFAULT 0,
  completion_code TEXT,
  created_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ','now')),
  submitted_at TEXT
);
CREATE INDEX assignments_by_worker ON assignments(worker_id);
CREATE INDEX assignments_by_phase ON assignments(phase);

CREATE TABLE sessions (
  id INTEGER PRIMARY KEY,
  assignment INTEGER NOT NULL REFERENCES assignments(id),
  remote TEXT NOT NULL DEFAULT '',
  user_agent TEXT NOT NULL DEFAULT '',
  started_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ','now')),
  ended_at TEXT,
  end_reason TEXT
);
CREATE INDEX sessions_by_assignment ON sessions(assignment);

CREATE TABLE dialogs (
  id INTEGER PRIMARY KEY,
  assignment INTEGER NOT NULL REFERENCES assignments(id),
  position INTEGER NOT NULL,     -- 0-based order within the HIT
  task_type TEXT NOT NULL,       -- walking, delivery, relocation
  task TEXT NOT NULL,            -- JSON {"action", role: constant, ...}: what the worker was shown
  status TEXT NOT NULL DEFAULT 'pending' CHECK (status IN ('pending', 'open', 'done', 'exited', 'answered')),
  turns INTEGER NOT NULL DEFAULT 0,  -- agent outputs stored (the opening counts as turn 0)
  state TEXT,                    -- the dialog's SaveState() after its last stored turn
  chosen TEXT,                   -- JSON action the agent performed, when done
  command TEXT,                  -- init phase: the worker's command
  rephrasing TEXT,               -- init phase: the same command in other words
  started_at TEXT,
  ended_at TEXT,
  UNIQUE (assignment, position)
);

CREATE TABLE turns (
  id INTEGER PRIMARY KEY,
  dialog INTEGER NOT NULL REFERENCES dialogs(id),
  turn INTEGER NOT NULL,         -- 0 is the agent's opening, then one per worker input
  session INTEGER REFERENCES sessions(id),
  input TEXT,                    -- JSON DialogInput, NULL for the opening
  output TEXT NOT NULL,          -- JSON DialogOutput
  record TEXT NOT NULL,          -- JSON TurnRecord() of the agent
  received_at TEXT NOT NULL,
  replied_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ','now')),
  agent_ms REAL NOT NULL DEFAULT 0,
  UNIQUE (dialog, turn)
);

CREATE TABLE concept_labels (
  id INTEGER PRIMARY KEY,
  turn INTEGER NOT NULL REFERENCES turns(id),
  predicate TEXT NOT NULL,
  oidx INTEGER NOT NULL,
  label INTEGER NOT NULL CHECK (label IN (0, 1))
);

CREATE TABLE synonymy_answers (
  id INTEGER PRIMARY KEY,
  turn INTEGER NOT NULL REFERENCES turns(id),
  new_word TEXT NOT NULL,
  neighbor TEXT NOT NULL,
  answer INTEGER NOT NULL CHECK (answer IN (0, 1))
);

-- Likert answers are stored 0..6 as in the original (1..7 on the page).
CREATE TABLE surveys (
  assignment INTEGER PRIMARY KEY REFERENCES assignments(id),
  tasks_easy INTEGER NOT NULL CHECK (tasks_easy BETWEEN 0 AND 6),
  understood INTEGER NOT NULL CHECK (understood BETWEEN 0 AND 6),
  frustrated INTEGER NOT NULL CHECK (frustrated BETWEEN 0 AND 6),
  object_qs INTEGER NOT NULL CHECK (object_qs BETWEEN 0 AND 6),
  use_navigation INTEGER NOT NULL CHECK (use_navigation BETWEEN 0 AND 6),
  use_delivery INTEGER NOT NULL CHECK (use_delivery BETWEEN 0 AND 6),
  use_relocation INTEGER NOT NULL CHECK (use_relocation BETWEEN 0 AND 6),
  comment TEXT NOT NULL DEFAULT '',
  submitted_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ','now'))
);
