// The worker's page: talks to gda serve over one WebSocket (see
// server/http/PROTOCOL.md) and renders the "state" and "agent" messages.
// Every piece of text from the worker or the agent goes in with textContent,
// never innerHTML. No build step.
'use strict';
const $ = (id) => document.getElementById(id);
const params = new URLSearchParams(location.search);
// The HIT's words and limits (GET /api/hit, from hits/hit_text.json): the
// instructions, the survey's sentences and scale, the fields' maxlength.
let hitText = null;
const TASK_TITLES = { walking: 'Navigation', delivery: 'Delivery', relocation: 'Relocation' };
let ws = null, state = null, world = { people: [], rooms: [] }, stopped = false, retry = 0, pending = null, lastOutput = null;
// When the newest agent output was shown (grids are drawn once per output).
let shownAt = 0;
// An answer button's handler: the second click of a double click (detail 2,
// counted by the browser even when the first click's reply has already put
// the next question's buttons under the pointer) sends nothing.
const once = (fn) => (e) => { if (e && e.detail > 1) return; fn(); };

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
function room(id) { return world.rooms.find((r) => r.id === id); }
function kindOf(c) {
  if (/^oidx_\d+$/.test(c)) return 'object';
  if (person(c)) return 'person';
  return room(c) ? 'map' : '';
}
function pictureOf(c) {
  if (/^oidx_\d+$/.test(c)) return `/objects/${c}.jpg?w=256`;
  const p = person(c);
  if (p) return p.picture;
  const r = room(c);
  return r ? r.map : '';
}
// What the worker knows a value by: a person's name, a room's kind and number;
// objects have no name (the worker describes them), so '' for them.
function labelOf(c) {
  if (/^oidx_\d+$/.test(c)) return '';
  const p = person(c);
  if (p) return p.name;
  const r = room(c);
  if (!r) return c;
  const kind = (r.types && r.types[0]) || 'room';
  return kind.charAt(0).toUpperCase() + kind.slice(1) + ' ' + r.id;
}
const ACTION_WORDS = { walk: 'go somewhere', bring: 'deliver something to someone', move: 'move something from one place to another' };
// A picture with its caption (a person's name, or `caption`); a click enlarges it.
function figure(c, caption, cls = '') {
  const kind = kindOf(c);
  const img = el('img', { src: pictureOf(c), class: [kind, cls].filter(Boolean).join(' '), alt: caption || labelOf(c) || 'the object' });
  img.addEventListener('load', keepNewestInView);
  const text = caption !== undefined ? caption : (kind === 'person' ? labelOf(c) : '');
  return el('figure', {}, img, ...(text ? [el('figcaption', { text })] : []));
}
function enlarge(src) {
  $('lightbox-img').src = src.replace(/\?w=\d+$/, '?w=512');
  $('lightbox').hidden = false;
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
    // `text` is the error table's words for the worker; `message` can be
    // protocol detail ("this input would be turn 3 ...") and is never shown.
    const words = m.text || 'Something went wrong; please try again.';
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
  if (s.stage === 'instructions') { show('instructions'); $('begin').hidden = false; $('begin').disabled = false; return; }
  if (s.stage === 'survey') return renderSurvey();
  if (s.stage === 'submitted') return renderDone();
  show('tasks');
  const task = s.tasks[s.task_index];
  $('task-title').textContent = TASK_TITLES[task.type] || task.type;
  $('task-text').textContent = task.text;
  $('task-pictures').replaceChildren(...task.pictures.map((p) => {
    const img = el('img', { src: p.kind === 'object' ? p.url + '?w=256' : p.url, alt: p.caption });
    const who = p.kind === 'person' ? world.people.find((x) => x.picture === p.url) : null;
    const caption = el('figcaption', { text: p.caption });
    if (who) caption.append(': ', el('b', { text: who.name }));
    return el('figure', { class: p.kind }, img, caption);
  }));
  $('chat').replaceChildren();
  for (const t of s.transcript) appendTurn(t);
  if (!s.agent_ready) chatNote('The robot is not ready yet. Please return this HIT and try again later.');
  // A message sent just before a drop that the server never stored is sent again.
  if (pending && s.transcript.length && s.transcript[s.transcript.length - 1].turn === pending.turn - 1) {
    $('chat').append(inputRow(pending.input));
    $('thinking').hidden = false;
    send({ type: 'say', turn: pending.turn, input: pending.input });
  } else {
    pending = null;
  }
  updateControls();
}

function chatNote(text) { $('chat').append(el('div', { class: 'msg note', text })); keepNewestInView(); }
// The newest question stays in view: the chat scrolls to its end, and on a
// phone (the page itself scrolls) the question and what answers it are brought
// on screen, the question first. Called again when pictures load or grids open.
function keepNewestInView() {
  const chat = $('chat');
  chat.scrollTop = chat.scrollHeight;
  if (document.documentElement.scrollWidth <= 720 || window.innerWidth <= 720) {
    const controls = $('controls'), newest = chat.querySelector('.msg.robot.newest');
    controls.scrollIntoView({ block: 'nearest' });
    if (newest) newest.scrollIntoView({ block: 'nearest' });
  }
}
// The worker's own line: their words, or the picture and name of what they picked.
function inputRow(i) {
  const body = el('span', { class: 'body' }), row = el('div', { class: 'msg you' }, el('span', { class: 'who', text: 'YOU' }), body);
  if (!i) return row;
  if (i.kind === 'text') body.textContent = i.text;
  else if (i.kind === 'yes') body.textContent = 'Yes';
  else if (i.kind === 'no') body.textContent = 'No';
  else if (i.kind === 'none') body.textContent = 'None of them';
  else if (i.kind === 'object') {
    body.textContent = 'This one:';
    row.append(el('div', { class: 'refs' }, figure('oidx_' + i.oidx, '', 'chosen')));
  } else if (i.kind === 'choice') {
    if (!i.choice) body.textContent = 'None of these';
    else if (ACTION_WORDS[i.choice]) body.textContent = ACTION_WORDS[i.choice];
    else {
      body.textContent = kindOf(i.choice) === 'object' ? 'This one:' : labelOf(i.choice);
      row.append(el('div', { class: 'refs' }, figure(i.choice, kindOf(i.choice) === 'object' ? '' : labelOf(i.choice), 'chosen')));
    }
  }
  return row;
}
function appendTurn(t) {
  if (t.input) $('chat').append(inputRow(t.input));
  const o = t.output;
  lastOutput = o;
  shownAt = Date.now();
  // Spans are byte offsets into the UTF-8 text.
  const bytes = new TextEncoder().encode(o.text), dec = new TextDecoder();
  const body = el('span', { class: 'body' }), refs = el('div', { class: 'refs' });
  const spans = [...o.spans].sort((a, b) => a.begin - b.begin);
  const moving = spans.some((s) => s.role === 'source');
  let at = 0;
  for (const s of spans) {
    if (s.begin < at || s.end > bytes.length) continue;
    body.append(dec.decode(bytes.slice(at, s.begin)));
    body.append(el('span', { class: 'role role-' + s.role, text: dec.decode(bytes.slice(s.begin, s.end)) }));
    if (pictureOf(s.referent)) {
      // Two maps in one message: which is where from and where to.
      const caption = s.role === 'source' ? 'from' : s.role === 'goal' && moving ? 'to' : undefined;
      refs.append(figure(s.referent, caption, 'role-' + s.role));
    }
    at = s.end;
  }
  body.append(dec.decode(bytes.slice(at)));
  for (const old of document.querySelectorAll('#chat .msg.robot.newest')) old.classList.remove('newest');
  $('chat').append(el('div', { class: 'msg robot newest' }, el('span', { class: 'who', text: 'ROBOT' }), body, refs));
  keepNewestInView();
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
  // Grids are drawn once per question (redrawing them would re-enable them mid-reply).
  if (expects === 'object' && $('objects').dataset.for !== String(shownAt)) {
    $('objects').dataset.for = String(shownAt);
    const ids = o.objects.length ? o.objects : s.nearby;
    $('objects').replaceChildren(...ids.map((n) => {
      const b = el('button', { type: 'button', title: 'object ' + n, 'data-oidx': String(n) },
        el('img', { src: `/objects/oidx_${n}.jpg?w=256`, alt: 'object ' + n }));
      b.onclick = once(() => sendSay({ kind: 'object', oidx: n }, o));
      return b;
    }), Object.assign(el('button', { type: 'button', class: 'none', text: 'None of them' }), { onclick: once(() => sendSay({ kind: 'none' }, o)) }));
    for (const img of $('objects').querySelectorAll('img')) img.addEventListener('load', keepNewestInView);
  }
  // A choice list shows each option as what the worker knows it by: the object's
  // photo, the person's picture and name, the room's map and name.
  if (expects === 'choice' && $('choices').dataset.for !== String(shownAt)) {
    $('choices').dataset.for = String(shownAt);
    $('choices').replaceChildren(...o.options.map((c) => {
      const action = ACTION_WORDS[c], kind = kindOf(c);
      const b = el('button', { type: 'button', title: action || labelOf(c) || 'this object', 'data-choice': c },
        ...(action ? [] : [el('img', { src: pictureOf(c), class: kind, alt: labelOf(c) || 'an object' })]),
        el('span', { text: action || labelOf(c) }));
      b.onclick = once(() => sendSay({ kind: 'choice', choice: c }, o));
      return b;
    }), Object.assign(el('button', { type: 'button', class: 'none', text: 'None of these' }),
      { onclick: once(() => sendSay({ kind: 'choice', choice: '' }, o)) }));
    for (const img of $('choices').querySelectorAll('img')) img.addEventListener('load', keepNewestInView);
  }
  // While a reply is pending nothing can be sent (after drawing the grids, so they are covered too).
  for (const b of document.querySelectorAll('#controls button, #controls input')) b.disabled = busy;
  const finished = s.task_status === 'done' || s.task_status === 'answered';
  const canExit = !init && open && s.user_turns >= s.max_turns;
  $('next').hidden = !(finished || canExit);
  $('next').disabled = false;
  $('next').textContent = s.task_index + 1 < s.tasks.length ? (canExit && !finished ? 'End task and go on' : 'Next task')
    : (canExit && !finished ? 'End task and take survey' : 'Go to the survey');
  if (!$('text-form').hidden && !busy) $('text').focus();
  // The controls may have grown (a picture grid): keep the newest question in view.
  keepNewestInView();
}

let lastInput = null;
// Sends one input for the output `forOutput` (the one its button was drawn
// for). Nothing is sent while a reply is pending or for an output that is no
// longer the newest: the server only ever sees one input per question.
function sendSay(input, forOutput = lastOutput) {
  if (pending || forOutput !== lastOutput) return;
  const turn = state.transcript.length ? state.transcript[state.transcript.length - 1].turn + 1 : 1;
  pending = { turn, input }; lastInput = input;
  $('chat').append(inputRow(input));
  $('thinking').hidden = false;
  send({ type: 'say', turn, input });
  updateControls();
}
// agent replies render the worker's line already shown; appendTurn only adds the robot's.

function renderSurvey() {
  show('survey');
  // One block per sentence, the 7 points in a row that wraps on a phone, both ends labelled.
  const survey = hitText.survey, scale = survey.scale;
  const textOf = Object.fromEntries(survey.items.map((i) => [i.key, i.text]));
  const values = [];
  for (let v = scale.min; v <= scale.max; ++v) values.push(v);
  const items = state.survey_items.map((item) => {
    const points = values.map((v) => el('label', {}, el('input', { type: 'radio', name: item, value: String(v), required: '' }), ' ' + v));
    return el('fieldset', { class: 'item' }, el('legend', { text: textOf[item] || item }),
      el('div', { class: 'scale' }, ...points),
      el('div', { class: 'ends' }, el('span', { class: 'end', text: `${scale.min} = ${scale.min_label}` }),
        el('span', { class: 'end', text: `${scale.max} = ${scale.max_label}` })));
  });
  $('likert').replaceChildren(...items);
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
  $('copy-code').hidden = !state.completion_code;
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
$('yes').onclick = once(() => sendSay({ kind: 'yes' }));
$('no').onclick = once(() => sendSay({ kind: 'no' }));
$('next').onclick = once(() => { if ($('next').disabled) return; $('next').disabled = true; $('next').hidden = true; send({ type: 'next' }); });
$('begin').addEventListener('click', () => { $('begin').disabled = true; });
$('copy-code').onclick = async () => {
  const code = $('code').textContent;
  try { await navigator.clipboard.writeText(code); } catch {
    // No clipboard API (an insecure frame): select the code for Ctrl+C.
    const range = document.createRange(); range.selectNodeContents($('code'));
    const sel = getSelection(); sel.removeAllRanges(); sel.addRange(range);
    try { document.execCommand('copy'); } catch {}
  }
  $('copied').hidden = false;
};
// Pictures in the task and the chat enlarge on a click; a click anywhere closes.
document.addEventListener('click', (e) => {
  const img = e.target.closest && e.target.closest('.refs img, .pictures img');
  if (img) enlarge(img.src);
});
$('lightbox').onclick = () => { $('lightbox').hidden = true; };
new ResizeObserver(() => { $('chat').scrollTop = $('chat').scrollHeight; }).observe($('chat'));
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

// The HIT's words into the page: instructions, survey headings, input limits.
function applyHitText(t) {
  hitText = t;
  const ins = t.instructions;
  $('instructions-title').textContent = ins.title;
  const example = (ins.example || []).flatMap((turn) => {
    const parts = [el('span', { class: 'who', text: turn.who }), ` ${turn.text}`];
    if (turn.role) parts.push(' ', el('span', { class: `role role-${turn.role}`, text: turn.role_text || '' }));
    if (turn.end) parts.push(turn.end);
    parts.push(' ');
    return parts;
  });
  $('instructions-text').replaceChildren(el('p', { text: ins.intro }),
    el('ul', {}, ...ins.tasks.map((task) => el('li', {}, el('b', { text: task.name }), `: ${task.text}`))),
    el('p', { text: ins.after }),
    ...(example.length ? [el('div', { class: 'example' }, el('b', { text: 'Example' }), ': ', ...example)] : []));
  $('survey-title').textContent = t.survey.title;
  $('survey-intro').textContent = t.survey.intro;
  $('comment-label').textContent = t.survey.comment_label;
  for (const id of ['text', 'init-command', 'init-rephrasing']) $(id).maxLength = t.limits.max_input_chars;
  $('comment').maxLength = t.limits.max_comment_chars;
}
// The HIT's words and the directory first (names and pictures for what the chat shows), then the HIT.
const words = fetch('/api/hit').then((r) => r.json()).then(applyHitText)
  .catch(() => { $('status').textContent = 'The page could not load; please reload it.'; throw new Error('no /api/hit'); });
const directory = fetch('/api/world').then((r) => r.json()).then((w) => {
  world = w;
  $('people').replaceChildren(...w.people.map((p) => el('li', {}, el('img', { src: p.picture, alt: '' }), `${p.name}` + (p.office ? ` (office ${p.office})` : ''))));
}).catch(() => {});
if (params.get('assignmentId') === 'ASSIGNMENT_ID_NOT_AVAILABLE') {
  words.then(() => { show('instructions'); $('preview-note').hidden = false; $('begin').hidden = true; }).catch(() => {});
} else {
  Promise.all([words, directory]).then(connect, () => {});
}
