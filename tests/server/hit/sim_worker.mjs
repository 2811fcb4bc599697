// A simulated worker for the real agent over the WebSocket protocol: it reads
// its task from the pictures the page would show (map, person, object photo),
// opens with a plain command for it, answers role questions with names from
// the office directory (/api/world), answers confirmations truthfully, picks
// the right entry of a choice list, says "none" to concept questions, and
// gives up after maxTurns. Used by the real-agent integration test and the
// load benchmark (scripts/loadtest --real).

// The task as constants, from the task view's pictures.
export function taskOf(view, directory) {
  const task = { action: { walking: 'walk', delivery: 'bring', relocation: 'move' }[view.type] };
  for (const p of view.pictures) {
    if (p.kind === 'object') task[p.role] = /oidx_\d+/.exec(p.url)[0];
    else if (p.kind === 'person') task[p.role] = directory.people.find((x) => '/' + x.picture.replace(/^\//, '') === p.url).id;
    else task[p.role] = /\/maps\/([0-9a-z]+)\.png/.exec(p.url)[1];
  }
  return task;
}

function roomName(room, directory) {
  const r = directory.rooms.find((x) => x.id === room);
  const owner = r && r.owner && directory.people.find((p) => p.id === r.owner);
  if (owner) return `${firstName(owner)} 's office`;
  return room;
}
function firstName(person) {
  return person.name.replace(/^Dr\. /, '').split(/[ ,]/)[0].toLowerCase();
}
function personName(id, directory) { return firstName(directory.people.find((p) => p.id === id)); }

export function commandFor(task, directory) {
  if (task.action === 'walk') return `go to ${roomName(task.goal, directory)}`;
  if (task.action === 'bring') return `bring the object to ${personName(task.recipient, directory)}`;
  return `move the object from ${roomName(task.source, directory)} to ${roomName(task.goal, directory)}`;
}

// The worker's input for the agent's output, or null to give up.
export function reply(output, task, directory, turn, maxTurns = 30) {
  if (output.done || turn > maxTurns) return null;
  const q = output.question || {};
  const value = (role) => (role === 'action' ? task.action : task[role]);
  const yesNo = (b) => ({ kind: b ? 'yes' : 'no' });
  switch (q.kind) {
    case 'open_task': case 'rephrase_task': return { kind: 'text', text: commandFor(task, directory) };
    case 'open_role':
      // The action, or a role the worker's task does not have (the agent misread
      // the command): the worker says the whole task again.
      if (q.role === 'action' || value(q.role) === undefined) return { kind: 'text', text: commandFor(task, directory) };
      if (q.role === 'recipient') return { kind: 'text', text: personName(task.recipient, directory) };
      if (q.role === 'patient') return { kind: 'text', text: 'the object' };
      return { kind: 'text', text: roomName(value(q.role), directory) };
    case 'choose_role': return { kind: 'choice', choice: output.options.includes(value(q.role)) ? value(q.role) : '' };
    case 'confirm_role': return yesNo(value(q.role) === q.value);
    case 'confirm_task': {
      const roles = { walk: ['goal'], bring: ['patient', 'recipient'], move: ['patient', 'source', 'goal'] }[task.action];
      return yesNo(q.task.action === task.action && roles.every((r) => q.task[r] === task[r]));
    }
    case 'concept_show': return { kind: 'none' };
    default: return yesNo(false);  // concept yes/no, new-word questions
  }
}
