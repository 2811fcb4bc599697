// The HIT service end to end: real processes on loopback with a fresh
// database, driven by a real WebSocket client. A whole HIT (three dialogs,
// survey, completion code verified), bad messages with the session going on,
// a reload, a second tab taking over, SIGKILL and restart mid-dialog with
// nothing lost, a repeat worker turned away, metrics, thumbnails and export.
// usage: node hit_e2e_test.mjs GDA GDA_FAKE_SERVE
import { execFileSync } from 'node:child_process';
import { mkdtempSync, rmSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import assert from 'node:assert/strict';
import { Client } from './ws_client.mjs';
import { startServerProcess } from './server_process.mjs';

const [gda, fakeServe] = process.argv.slice(2);
const dataDir = mkdtempSync(join(tmpdir(), 'gda-hit-e2e-'));
const token = 'test-token-0123456789';
const sql = (q) => execFileSync('sqlite3', [join(dataDir, 'gda.sqlite3'), q]).toString().trim();

const startServer = () => startServerProcess(fakeServe, ['--data-dir', dataDir, '--admin-token', token, '--pilot'], 15000);

// MTurk-shaped ids (12-64 upper-case letters and digits) from short names: A1 -> 00000000000XA1.
const mt = (s) => ('X' + s.toUpperCase().replace(/[^A-Z0-9]/g, '')).padStart(14, '0');
const hello = (a, w = 'W-' + a) => ({ type: 'hello', mode: 'mturk', assignment_id: mt(a), hit_id: mt('HIT1'), worker_id: mt(w),
  turk_submit_to: 'https://workersandbox.mturk.com' });

async function say(c, turn, input) {
  c.send({ type: 'say', turn, input });
  const m = await c.next(['agent', 'error']);
  assert.equal(m.type, 'agent', JSON.stringify(m));
  assert.equal(m.turn, turn);
  return m.output;
}

execFileSync(gda, ['phase', 'create', 'p1', '--shape', 'paper', '--split', 'train', '--data-dir', dataDir]);
execFileSync(gda, ['phase', 'open', 'p1', '--data-dir', dataDir]);
let server = await startServer();
let url = `ws://${server.host}/ws`;
try {
  // --- bad messages get errors that say what was wrong; the connection goes on
  let c = await Client.connect(url);
  c.send('{not json');
  assert.equal((await c.next('error')).code, 'malformed_json');
  c.send('[1,2]');
  assert.equal((await c.next('error')).code, 'bad_message');
  // Regression: a number beyond double range once aborted the process (nlohmann out_of_range).
  for (const raw of ['{"type":"ping","x":1e400}', '[1e999]', '-1e309']) {
    c.send(raw);
    const e = await c.next('error');
    assert.equal(e.code, 'malformed_json');
    assert.match(e.message, /number overflow/);
  }
  // More of the bad-input corpus: deep nesting, a lone surrogate, a NUL.
  c.send('{"type":"ping","a":' + '['.repeat(30000) + ']'.repeat(30000) + '}');
  await c.next('pong');
  c.send('"\\ud800"');
  assert.equal((await c.next('error')).code, 'malformed_json');
  c.send('{"type":"ping","x":"\\u0000"}');
  await c.next('pong');
  const badIds = await Client.connect(url);
  badIds.send('{"type":"hello","mode":"mturk","assignment_id":{"x":1},"hit_id":[1],"worker_id":null}');
  const badHello = await badIds.next('error');
  assert.equal(badHello.code, 'bad_hello');
  assert.equal(badHello.fatal, true);
  assert.equal((await badIds.next('_closed')).type, '_closed');
  c.send({ type: 'dance' });
  const unknown = await c.next('error');
  assert.equal(unknown.code, 'unknown_type');
  assert.match(unknown.message, /dance/);
  c.send({ type: 'say', turn: 1, input: { kind: 'text', text: 'hi' } });
  assert.equal((await c.next('error')).code, 'out_of_order');
  c.sendRaw(Buffer.from([0x7b, 0xff, 0xfe, 0x7d]), true);
  assert.equal((await c.next('error')).code, 'invalid_utf8');
  c.send(JSON.stringify({ type: 'ping', pad: 'x'.repeat(70 * 1024) }));
  assert.equal((await c.next('error')).code, 'too_large');
  c.send({ type: 'ping' });
  await c.next('pong');

  // --- hello, instructions, begin: the first dialog opens with turn 0
  c.send(hello('A1'));
  let state = await c.next('state');
  assert.equal(state.stage, 'instructions');
  assert.equal(state.tasks.length, 3);
  assert.deepEqual(state.tasks.map((t) => t.type), ['walking', 'delivery', 'relocation']);
  c.send({ type: 'begin' });
  state = await c.next('state');
  assert.equal(state.stage, 'tasks');
  assert.equal(state.transcript.length, 1);
  assert.equal(state.transcript[0].output.text, 'What should I do?');
  let out = await say(c, 1, { kind: 'text', text: 'go to <b>3512</b>' });
  assert.equal(out.expects, 'yes_no');
  assert.equal(out.spans[0].referent, '3512');
  // out of order: a turn from the future; an input of the wrong kind; hello twice
  c.send({ type: 'say', turn: 7, input: { kind: 'yes' } });
  assert.match((await c.next('error')).message, /turn 7 .* turn 2/);
  // 2^32 + 2 is no turn 2 (read as an int it wrapped onto the right turn)
  c.send('{"type":"say","turn":4294967298,"input":{"kind":"yes"}}');
  assert.match((await c.next('error')).message, /turn 4294967298 .* turn 2/);
  c.send({ type: 'say', turn: 2, input: { kind: 'choice', choice: 'b' } });
  assert.equal((await c.next('error')).code, 'bad_input');
  c.send(hello('A1'));
  assert.equal((await c.next('error')).code, 'out_of_order');
  assert.equal(sql("SELECT COUNT(*) FROM turns"), '2');  // committed before the reply came

  // --- reload: a new connection resumes at the exact turn
  c.close();
  c = await Client.connect(url);
  c.send(hello('A1'));
  state = await c.next('state');
  assert.equal(state.transcript.length, 2);
  assert.equal(state.transcript[1].input.text, 'go to <b>3512</b>');  // stored as typed; the page escapes it

  // --- a second tab takes over; the first is told
  const tab2 = await Client.connect(url);
  tab2.send(hello('A1'));
  await tab2.next('state');
  const told = await c.next('taken_over');
  assert.match(told.message, /another tab/);
  c = tab2;

  // --- SIGKILL mid-dialog, restart on the same data: nothing committed is lost
  server.proc.kill('SIGKILL');
  await new Promise((r) => server.proc.once('exit', r));
  server = await startServer();
  url = `ws://${server.host}/ws`;
  c = await Client.connect(url);
  c.send(hello('A1'));
  state = await c.next('state');
  assert.equal(state.stage, 'tasks');
  assert.equal(state.transcript.length, 2);
  out = await say(c, 2, { kind: 'yes' });  // the restored dialog continues where it was
  assert.equal(out.done, true);
  assert.equal(out.action.goal, '3512');

  // --- delivery with a concept question (a label), relocation, survey
  c.send({ type: 'next' });
  state = await c.next('state');
  assert.equal(state.task_index, 1);
  out = await say(c, 1, { kind: 'text', text: 'bring the rattling thing' });
  assert.equal(out.expects, 'object');
  assert.equal(out.objects.length, 8);
  out = await say(c, 2, { kind: 'object', oidx: out.objects[0] });
  out = await say(c, 3, { kind: 'text', text: 'bring it to bob' });
  out = await say(c, 4, { kind: 'yes' });
  assert.equal(out.done, true);
  c.send({ type: 'next' });
  state = await c.next('state');
  assert.equal(state.task_index, 2);
  c.send({ type: 'next' });  // not finished yet
  assert.equal((await c.next('error')).code, 'out_of_order');
  await say(c, 1, { kind: 'text', text: 'move it' });
  await say(c, 2, { kind: 'yes' });
  c.send({ type: 'next' });
  state = await c.next('state');
  assert.equal(state.stage, 'survey');
  c.send({ type: 'survey', answers: { tasks_easy: 9 } });
  assert.equal((await c.next('error')).code, 'bad_survey');
  const answers = { tasks_easy: 5, understood: 6, frustrated: 2, object_qs: 4, use_navigation: 7, use_delivery: 6, use_relocation: 1 };
  c.send({ type: 'survey', answers, comment: '=HYPERLINK("http://x.test","fine, thanks") <script>' });
  state = await c.next('state');
  assert.equal(state.stage, 'submitted');
  assert.match(state.completion_code, /^GDA-[0-9a-f]{20}$/);
  assert.equal(state.submit_url, 'https://workersandbox.mturk.com/mturk/externalSubmit');

  // --- the completion code verifies, a forged one does not, the API wants the token
  const base = `http://${server.host}`;
  const auth = { headers: { Authorization: `Bearer ${token}` } };
  let v = await (await fetch(`${base}/admin/api/verify?assignment_id=${mt('A1')}&code=${state.completion_code}`, auth)).json();
  assert.equal(v.valid, true);
  v = await (await fetch(`${base}/admin/api/verify?assignment_id=${mt('A1')}&code=GDA-00000000000000000000`, auth)).json();
  assert.equal(v.valid, false);
  assert.equal((await fetch(`${base}/admin/api/phases`)).status, 401);
  const phases = await (await fetch(`${base}/admin/api/phases`, auth)).json();
  // the admin API's errors, mapped in one place
  const post = (path, body) => fetch(`${base}${path}`, { method: 'POST', headers: auth.headers, body });
  assert.equal((await post('/admin/api/phases', '{not json')).status, 400);
  assert.equal((await post('/admin/api/phases', JSON.stringify({ ...phases[0], progress: undefined }))).status, 409);
  assert.equal((await post('/admin/api/phases/open', JSON.stringify({ name: 'nope' }))).status, 404);
  assert.equal((await post('/admin/api/phases/open', '{}')).status, 400);
  assert.equal(phases[0].progress.submitted, 1);
  assert.equal(phases[0].progress.dialogs.delivery.agent_done, 1);

  // --- everything is in the database
  assert.equal(sql("SELECT COUNT(*) FROM turns"), '11');  // 3 openings + 2 + 4 + 2
  assert.equal(sql("SELECT group_concat(turns) FROM dialogs ORDER BY position"), '3,5,3');
  assert.equal(sql("SELECT COUNT(*) FROM concept_labels WHERE predicate = 'rattling' AND label = 1"), '1');
  assert.equal(sql("SELECT tasks_easy || ',' || use_relocation FROM surveys"), '4,0');  // stored 0..6
  assert.equal(sql("SELECT COUNT(*) FROM sessions"), '4');  // first, reload, second tab, after restart

  // --- a repeat worker is turned away politely; pilot mode works without MTurk ids
  c = await Client.connect(url);
  c.send(hello('A2', 'W-A1'));
  assert.match((await c.next('turned_away')).message, /already taken part/);
  c = await Client.connect(url);
  c.send({ type: 'hello', mode: 'pilot', assignment_id: 'pilot123' });
  assert.equal((await c.next('state')).mode, 'pilot');
  c.close();
  // ids not shaped as MTurk issues them get no HIT
  for (const bad of [{ assignment_id: 'A1' }, { worker_id: 'w0000000000000' }, { hit_id: 'HIT-0000000000' },
                     { assignment_id: 'A'.repeat(65) }]) {
    c = await Client.connect(url);
    c.send({ ...hello('A9'), ...bad });
    const e = await c.next('error');
    assert.equal(e.code, 'bad_hello', JSON.stringify(bad));
    assert.match(e.message, /as MTurk issues them/);
  }

  // --- metrics, thumbnails (OpenCV, cached, ETag), path safety
  const metrics = await (await fetch(`${base}/metrics`, auth)).text();
  assert.match(metrics, /gda_turns_total 7\n/);  // since the restart
  assert.match(metrics, /gda_turn_latency_seconds_bucket\{le="0.05"\}/);
  const thumb = await fetch(`${base}/objects/oidx_6.jpg?w=128`);
  assert.equal(thumb.headers.get('content-type'), 'image/jpeg');
  const etag = thumb.headers.get('etag');
  assert.equal((await fetch(`${base}/objects/oidx_6.jpg?w=128`, { headers: { 'If-None-Match': etag } })).status, 304);
  assert.equal((await fetch(`${base}/objects/..%2fsecret`)).status, 404);

  // --- export reads back what was stored
  const out_dir = join(dataDir, 'export');
  execFileSync(gda, ['export', '--format', 'jsonl', '--phase', 'p1', '--out', out_dir, '--data-dir', dataDir]);
  const turns = readFileSync(join(out_dir, 'turns.jsonl'), 'utf8').trim().split('\n').map((l) => JSON.parse(l));
  assert.equal(turns.length, 11);
  assert.equal(turns[1].input.text, 'go to <b>3512</b>');
  execFileSync(gda, ['export', '--format', 'csv', '--out', out_dir, '--data-dir', dataDir]);
  const csv = readFileSync(join(out_dir, 'surveys.csv'), 'utf8');
  // A formula in a comment lands as text ('=...), quoted by RFC 4180; numbers stay numbers.
  assert.ok(csv.includes(`"'=HYPERLINK(""http://x.test"",""fine, thanks"") <script>"`), csv);
  assert.match(csv.split('\r\n')[1], /,4,/);
  console.log('ok: whole HIT, bad messages, reload, takeover, SIGKILL + restart, code verified, export');
} finally {
  server.proc.kill('SIGTERM');
  rmSync(dataDir, { recursive: true, force: true });
}
process.exit(0);
