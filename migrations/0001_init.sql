-- The first schema: what a server instance records about itself. Later
-- migrations add workers, sessions, dialogs, turns, labels, surveys and phases.
CREATE TABLE server_starts (
  id INTEGER PRIMARY KEY,
  started_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ','now')),
  version TEXT NOT NULL,
  world_dir TEXT NOT NULL
);
