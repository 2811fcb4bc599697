// The worker's page: talks to gda serve over one WebSocket (see
// server/http/PROTOCOL.md) and renders the "state" and "agent" messages.
// Every piece of text from the worker or the agent goes in with textContent,
// never innerHTML. No build step.
'use strict';
const $ = (id) => document.getElementById(id);
const params = new URLSearchParams(location.search);
const SURVEY_TEXT = {
  tasks_easy: 'The tasks were easy to understand.',
  understood: 'The robot understood me.',
  frustrated: 'The robot frustrated me.',
  object_qs: 'The robot asked reasonable questions about the objects.',
  use_navigation: 'I would use a robot like this to help navigate a new building.',
  use_delivery: 'I would use a robot like this to get items for myself or others.',
  use_relocation: 'I would use a robot like this to move items from place to place.',
};
const TASK_TITLES = { walking: 'Navigation', delivery: 'Delivery', relocation: 'Relocation' };
let ws = null, state = null, world = { people: [], rooms: [] }, stopped = false, retry = 0, pending = null, lastOutput = null;

function el(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === 'class') e.className = v; else if (k === 'text') e.textContent = v; else e.setAttribute(k, v);
  }
  for (const c of children) e.append(c);
  return e;
}
function show(section) {
  for (const id of ['loading', 'instructions', 'tasks', 'survey', 'done']) $(id).hidden = id !== section;
}
function person(id) { return world.people.find((p) => p.id === id); }
function pictureOf(c) {
  if (/^oidx_\d+$/.test(c)) return `/objects/${c}.jpg?w=128`;
  const p = person(c);
  if (p) return p.picture;
  const r = world.rooms.find((x) => x.id === c);
  return r ? r.map : '';
}
function labelOf(c) {
  if (/^oidx_\d+$/.test(c)) return 'object ' + c.slice(5);
  const p = person(c);
  return p ? p.name : 'room ' + c;
}

function hello() {
  const aid = params.get('assignmentId');
  if (aid && params.get('workerId')) {
    return { type: 'hello', mode: 'mturk', assignment_id: aid, hit_id: params.get('hitId') || '',
      worker_id: params.get('workerId'), turk_submit_to: params.get('turkSubmitTo') || '', phase: params.get('phase') || undefined };
  }
  let pid = localStorage.getItem('gda-pilot-id');
  if (!pid) { pid = 'p' + Math.random().toString(36).slice(2, 12); localStorage.setItem('gda-pilot-id', pid); }
  return { type: 'hello', mode: 'pilot', assignment_id: pid, phase: params.get('phase') || undefined };
}

function connect() {
  const proto = location.protocol === 'https:' ? 'wss:' : 'ws:';
  ws = new WebSocket(`${proto}//${location.host}/ws`);
  ws.onopen = () => { retry = 0; ws.send(JSON.stringify(hello())); };
  ws.onmessage = (ev) => onMessage(JSON.parse(ev.data));
  ws.onclose = () => {
    if (stopped) return;
    $('banner').hidden = false;
    setTimeout(connect, Math.min(5000, 300 * 2 ** retry++));
  };
}
function send(msg) { if (ws && ws.readyState === 1) ws.send(JSON.stringify(msg)); }

function onMessage(m) {
  if (m.type === 'state') { $('banner').hidden = true; return renderState(m); }
  if (m.type === 'agent') {
    pending = null;
    $('thinking').hidden = true;
    state.transcript.push({ turn: m.turn, input: lastInput, output: m.output });
    state.user_turns = m.user_turns; state.task_status = m.task_status;
    appendTurn({ input: null, output: m.output });
    return updateControls();
  }
  if (m.type === 'taken_over' || m.type === 'turned_away') return stop(m.message);
  if (m.type === 'error') {
    $('thinking').hidden = true;
    // `text` is the error table's words for the worker; bad_input's message
    // is the robot's own (what it asked for).
    const words = m.code === 'bad_input' ? m.message : (m.text || m.message);
    if (m.fatal) return stop(m.code === 'closed' ? words : 'Sorry: ' + words);
    pending = null;
    chatNote(words);
    updateControls();
  }
}
function stop(text) {
  stopped = true; $('banner').hidden = true;
  show('loading'); $('status').textContent = text;
  if (ws) ws.close();
}

function renderState(s) {
  state = s;
  $('progress').textContent = s.stage === 'tasks' ? `Task ${s.task_index + 1} of ${s.tasks.length}` : '';
  if (s.stage === 'instructions') { show('instructions'); $('begin').hidden = false; return; }
  if (s.stage === 'survey') return renderSurvey();
  if (s.stage === 'submitted') return renderDone();
  show('tasks');
  const task = s.tasks[s.task_index];
  $('task-title').textContent = TASK_TITLES[task.type] || task.type;
  $('task-text').textContent = task.text;
  $('task-pictures').replaceChildren(...task.pictures.map((p) => el('figure', { class: p.kind },
    el('img', { src: p.kind === 'object' ? p.url + '?w=256' : p.url, alt: p.caption }), el('figcaption', { text: p.caption }))));
  $('chat').replaceChildren();
  for (const t of s.transcript) appendTurn(t);
  if (!s.agent_ready) chatNote('The robot is not ready yet. Please return this HIT and try again later.');
  // A message sent just before a drop that the server never stored is sent again.
  if (pending && s.transcript.length && s.transcript[s.transcript.length - 1].turn === pending.turn - 1) sendSay(pending.input);
  updateControls();
}

function chatNote(text) { $('chat').append(el('div', { class: 'msg note', text })); scrollChat(); }
function scrollChat() { $('chat').scrollTop = $('chat').scrollHeight; }
function describeInput(i) {
  if (!i) return '';
  if (i.kind === 'text') return i.text;
  if (i.kind === 'yes') return 'Yes'; if (i.kind === 'no') return 'No';
  if (i.kind === 'none') return '(none of them)';
  if (i.kind === 'object') return '(points at an object)';
  return labelOf(i.choice);
}
function appendTurn(t) {
  if (t.input) {
    const row = el('div', { class: 'msg you' }, el('span', { class: 'who', text: 'YOU' }), el('span', { text: describeInput(t.input) }));
    if (t.input.kind === 'object') row.append(el('div', { class: 'refs' }, el('img', { src: pictureOf('oidx_' + t.input.oidx), alt: 'object' })));
    $('chat').append(row);
  }
  const o = t.output;
  lastOutput = o;
  // Spans are byte offsets into the UTF-8 text.
  const bytes = new TextEncoder().encode(o.text), dec = new TextDecoder();
  const body = el('span'), refs = el('div', { class: 'refs' });
  let at = 0;
  for (const s of [...o.spans].sort((a, b) => a.begin - b.begin)) {
    if (s.begin < at || s.end > bytes.length) continue;
    body.append(dec.decode(bytes.slice(at, s.begin)));
    body.append(el('span', { class: 'role role-' + s.role, text: dec.decode(bytes.slice(s.begin, s.end)) }));
    const src = pictureOf(s.referent);
    if (src) refs.append(el('img', { src, class: 'role-' + s.role, alt: s.role, title: s.role }));
    at = s.end;
  }
  body.append(dec.decode(bytes.slice(at)));
  $('chat').append(el('div', { class: 'msg robot' }, el('span', { class: 'who', text: 'ROBOT' }), body, refs));
  scrollChat();
}

function updateControls() {
  const s = state, init = s.shape === 'init';
  const busy = pending !== null, o = lastOutput, open = s.task_status === 'open' && s.agent_ready;
  const expects = !init && open && o ? o.expects : 'nothing';
  $('text-form').hidden = expects !== 'text';
  $('yes-no').hidden = expects !== 'yes_no';
  $('objects').hidden = expects !== 'object';
  $('choices').hidden = expects !== 'choice';
  $('init-form').hidden = !init;
  for (const b of document.querySelectorAll('#controls button, #controls input')) b.disabled = busy;
  if (expects === 'object') {
    const ids = o.objects.length ? o.objects : s.nearby;
    $('objects').replaceChildren(...ids.map((n) => {
      const b = el('button', { type: 'button', title: 'object ' + n }, el('img', { src: `/objects/oidx_${n}.jpg?w=128`, alt: 'object ' + n }));
      b.onclick = () => sendSay({ kind: 'object', oidx: n });
      return b;
    }), Object.assign(el('button', { type: 'button', class: 'none', text: 'None of them' }), { onclick: () => sendSay({ kind: 'none' }) }));
  }
  // A choice list shows each option as what the worker knows it by: the object's
  // photo, the person's picture and name, the room's map.
  if (expects === 'choice') {
    $('choices').replaceChildren(...o.options.map((c) => {
      const action = { walk: 'go somewhere', bring: 'deliver something to someone', move: 'move something from one place to another' }[c];
      const b = el('button', { type: 'button', title: action || labelOf(c), 'data-choice': c },
        ...(action ? [] : [el('img', { src: pictureOf(c), alt: labelOf(c) })]),
        el('span', { text: action || (/^oidx_/.test(c) ? '' : labelOf(c)) }));
      b.onclick = () => sendSay({ kind: 'choice', choice: c });
      return b;
    }), Object.assign(el('button', { type: 'button', class: 'none', text: 'None of these' }),
      { onclick: () => sendSay({ kind: 'choice', choice: '' }) }));
  }
  const finished = s.task_status === 'done' || s.task_status === 'answered';
  const canExit = !init && open && s.user_turns >= s.max_turns;
  $('next').hidden = !(finished || canExit);
  $('next').textContent = s.task_index + 1 < s.tasks.length ? (canExit && !finished ? 'End task and go on' : 'Next task')
    : (canExit && !finished ? 'End task and take survey' : 'Go to the survey');
  if (!$('text-form').hidden && !busy) $('text').focus();
  // The controls may have grown (a picture grid): keep the newest message in view.
  scrollChat();
}

let lastInput = null;
function sendSay(input) {
  const turn = state.transcript.length ? state.transcript[state.transcript.length - 1].turn + 1 : 1;
  pending = { turn, input }; lastInput = input;
  if (input.kind === 'text' || input.kind === 'yes' || input.kind === 'no' || input.kind === 'none' || input.kind === 'choice' || input.kind === 'object')
    appendTurnInputOnly(input);
  $('thinking').hidden = false;
  send({ type: 'say', turn, input });
  updateControls();
}
function appendTurnInputOnly(input) {
  const row = el('div', { class: 'msg you' }, el('span', { class: 'who', text: 'YOU' }), el('span', { text: describeInput(input) }));
  if (input.kind === 'object') row.append(el('div', { class: 'refs' }, el('img', { src: pictureOf('oidx_' + input.oidx), alt: 'object' })));
  $('chat').append(row); scrollChat();
}
// agent replies render the worker's line already shown; appendTurn only adds the robot's.

function renderSurvey() {
  show('survey');
  const rows = state.survey_items.map((item) => {
    const cells = [1, 2, 3, 4, 5, 6, 7].map((v) => el('td', {}, el('label', {}, el('input', { type: 'radio', name: item, value: String(v), required: '' }), ' ' + v)));
    return el('tr', {}, el('td', { class: 'q', text: SURVEY_TEXT[item] || item }), ...cells);
  });
  $('likert').replaceChildren(...rows);
}
// Why no code was given (the server's work report): the tasks that did not count.
function noCodeText(work) {
  const need = work && work.rule ? work.rule.reached_action_or_on_task_turns : 0;
  const missing = ((work && work.tasks) || []).filter((t) => !t.counts)
    .map((t) => `task ${t.position + 1} (${t.task_type}: the robot did not act, and ${t.on_task_turns} of your ${t.worker_turns} messages answered it; ${need} needed)`);
  return 'No completion code: a code needs each task worked on. ' + (missing.length ? 'Not done: ' + missing.join('; ') + '. ' : '') +
    'Please return the HIT.';
}
function renderDone() {
  stopped = true;
  show('done');
  $('code').textContent = state.completion_code || '—';
  if (!state.completion_code) {
    $('done-text').textContent = noCodeText(state.work);
    $('submit-form').hidden = true;
  } else if (state.mode === 'mturk' && state.submit_url) {
    $('done-text').textContent = 'Press the button to submit the HIT.';
    $('submit-form').action = state.submit_url;
    $('f-assignment').value = state.assignment_id;
    $('f-code').value = state.completion_code;
    $('submit-form').hidden = false;
  } else {
    $('done-text').textContent = 'Copy this code to finish.';
    $('submit-form').hidden = true;
  }
  if (ws) ws.close();
}

$('begin').onclick = () => send({ type: 'begin' });
$('text-form').onsubmit = (e) => { e.preventDefault(); const t = $('text').value.trim(); if (t) { $('text').value = ''; sendSay({ kind: 'text', text: t }); } };
$('yes').onclick = () => sendSay({ kind: 'yes' });
$('no').onclick = () => sendSay({ kind: 'no' });
$('next').onclick = () => { $('next').hidden = true; send({ type: 'next' }); };
$('init-form').onsubmit = (e) => {
  e.preventDefault();
  send({ type: 'init_answer', command: $('init-command').value.trim(), rephrasing: $('init-rephrasing').value.trim() });
  $('init-command').value = ''; $('init-rephrasing').value = '';
};
$('survey-form').onsubmit = (e) => {
  e.preventDefault();
  const answers = {};
  for (const item of state.survey_items) answers[item] = Number(document.querySelector(`input[name="${item}"]:checked`).value);
  send({ type: 'survey', answers, comment: $('comment').value });
};

fetch('/api/world').then((r) => r.json()).then((w) => {
  world = w;
  $('people').replaceChildren(...w.people.map((p) => el('li', {}, el('img', { src: p.picture, alt: '' }), `${p.name}` + (p.office ? ` (office ${p.office})` : ''))));
}).catch(() => {});
if (params.get('assignmentId') === 'ASSIGNMENT_ID_NOT_AVAILABLE') {
  show('instructions'); $('preview-note').hidden = false; $('begin').hidden = true;
} else {
  connect();
}
