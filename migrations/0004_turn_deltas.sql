-- A turn is stored as what it adds (turns.input, output, record); the
-- dialog's state is a snapshot taken every few turns, and the turns after it
-- are replayed from their inputs to restore the dialog. state_turn is the turn
-- after which dialogs.state was saved; NULL in rows written before, which
-- saved it after every turn (turns - 1).
ALTER TABLE dialogs ADD COLUMN state_turn INTEGER;
