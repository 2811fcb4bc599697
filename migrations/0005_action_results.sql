-- What a robot did for a dialog's final task, as gda-robot-bridge reported it
-- (protocol message action_result): the outcome and every step's result. A
-- worker's dialogs have none; a bridge that resumed may report a dialog again.
CREATE TABLE action_results (
  id INTEGER PRIMARY KEY,
  dialog INTEGER NOT NULL REFERENCES dialogs(id),
  session INTEGER REFERENCES sessions(id),
  outcome TEXT NOT NULL CHECK (outcome IN ('succeeded', 'failed', 'preempted', 'timed_out', 'not_planned')),
  steps TEXT NOT NULL,           -- JSON [{kind, room, object, person, result, detail}]
  reported_at TEXT NOT NULL
);
CREATE INDEX action_results_dialog ON action_results(dialog);
