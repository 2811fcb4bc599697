-- A served turn that labels objects wrote two pages for them: the labels'
-- table and this index. Every reader joins labels to their turns by the
-- turn's rowid (learning, export), which needs no index on the label's turn;
-- a phase's labels are then a scan of all labels in id order, not a sort.
DROP INDEX IF EXISTS concept_labels_by_turn;
DROP INDEX IF EXISTS synonymy_answers_by_turn;
