// Codes that prove work, end to end with the real `gda serve` and the real
// agent: a script that answers "asdf" until each task's 30-turn exit and then
// fills in the survey gets no completion code, and the page is told why; a
// simulated worker who gets the tasks done gets one; the admin verify call
// reports per task the turns, the on-task turns, the action performed and
// whether it was the task shown.
// usage: node work_rule_e2e_test.mjs GDA
import { execFileSync } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import assert from 'node:assert/strict';
import { Client } from './ws_client.mjs';
import { startServerProcess } from './server_process.mjs';
import { taskOf, reply } from './sim_worker.mjs';

const [gda] = process.argv.slice(2);
const dataDir = mkdtempSync(join(tmpdir(), 'gda-work-e2e-'));
const token = 'work-rule-token-0123456789';
const survey = { tasks_easy: 4, understood: 4, frustrated: 4, object_qs: 4, use_navigation: 4, use_delivery: 4, use_relocation: 4 };

async function begin(host, assignment, worker) {
  const c = await Client.connect(`ws://${host}/ws`);
  c.send({ type: 'hello', mode: 'mturk', assignment_id: assignment, hit_id: 'WORKRULEHIT00001', worker_id: worker,
           turk_submit_to: 'https://workersandbox.mturk.com' });
  await c.next('state', 30000);
  c.send({ type: 'begin' });
  return [c, await c.next('state', 30000)];
}

execFileSync(gda, ['phase', 'create', 'w', '--shape', 'paper', '--split', 'train', '--data-dir', dataDir]);
execFileSync(gda, ['phase', 'open', 'w', '--data-dir', dataDir]);
const server = await startServerProcess(gda, ['serve', '--port', '0', '--data-dir', dataDir, '--admin-token', token, '--ws-rate', '1000']);
const verify = async (a, code) => (await fetch(`http://${server.host}/admin/api/verify?assignment_id=${a}&code=${code}`,
  { headers: { Authorization: `Bearer ${token}` } })).json();
try {
  // --- "asdf" until the exit, three times, then the survey: no code. Where
  // the page allows no text (point at an object, pick from a list) it clicks "none", as a
  // script driving the page would.
  const t0 = Date.now();
  let [c, state] = await begin(server.host, 'ASDFASSIGNMENT001', 'ASDFWORKER000001');
  let clicks = 0;
  for (let t = 0; t < 3; t++) {
    let turn = state.transcript.length;
    let output = state.transcript[turn - 1].output;
    for (;;) {
      let input = { kind: 'text', text: 'asdf' };
      if (output.expects === 'object' || output.expects === 'choice') input = { kind: 'none' };
      if (input.kind !== 'text') clicks++;
      c.send({ type: 'say', turn, input });
      const m = await c.next(['agent', 'error'], 30000);
      assert.equal(m.type, 'agent', JSON.stringify(m));
      output = m.output;
      turn++;
      if (m.output.done || m.user_turns >= m.max_turns) break;
    }
    c.send({ type: 'next' });
    state = await c.next('state', 30000);
  }
  assert.equal(state.stage, 'survey');
  c.send({ type: 'survey', answers: survey });
  state = await c.next('state', 30000);
  assert.equal(state.stage, 'submitted');
  assert.equal(state.completion_code, '', 'asdf x 30 earned a code: ' + JSON.stringify(state.work));
  assert.equal(state.submit_url, undefined, 'nothing to submit to MTurk without a code');
  assert.equal(state.work.earns_code, false);
  for (const task of state.work.tasks) {
    assert.equal(task.status, 'exited');
    assert.equal(task.worker_turns, 30);
    assert.equal(task.on_task_turns, 0, JSON.stringify(task));
    assert.equal(task.counts, false);
  }
  console.log(`asdf script: 90 turns (${clicks} of them clicks) and the survey in ${Date.now() - t0} ms, no code; ` +
              `on-task turns per task ${state.work.tasks.map((x) => x.on_task_turns)}`);
  let v = await verify('ASDFASSIGNMENT001', 'GDA-00000000000000000000');
  assert.equal(v.code_issued, false);
  assert.equal(v.work.tasks.length, 3);
  assert.equal(v.work.tasks[0].worker_turns, 30);
  assert.equal(v.work.tasks[0].action, null);
  c.close();

  // --- a worker who gets the tasks done: a code, and verify says what was done
  const directory = await (await fetch(`http://${server.host}/api/world`)).json();
  [c, state] = await begin(server.host, 'GOODASSIGNMENT001', 'GOODWORKER000001');
  for (let t = 0; t < 3; t++) {
    const task = taskOf(state.tasks[t], directory);
    let output = state.transcript[state.transcript.length - 1].output;
    let turn = state.transcript.length;
    for (let input; (input = reply(output, task, directory, turn));) {
      c.send({ type: 'say', turn, input });
      const m = await c.next(['agent', 'error'], 30000);
      assert.equal(m.type, 'agent', JSON.stringify(m));
      output = m.output;
      turn++;
    }
    c.send({ type: 'next' });
    state = await c.next('state', 30000);
  }
  c.send({ type: 'survey', answers: survey });
  state = await c.next('state', 30000);
  assert.match(state.completion_code, /^GDA-[0-9a-f]{20}$/);
  v = await verify('GOODASSIGNMENT001', state.completion_code);
  assert.equal(v.valid, true);
  assert.equal(v.code_issued, true);
  assert.equal(v.work.earns_code, true);
  for (const task of v.work.tasks) {
    assert.equal(task.status, 'done');
    assert.equal(task.action_matches, true, JSON.stringify(task));
    assert.ok(task.worker_turns >= 1 && task.on_task_turns >= 1, JSON.stringify(task));
  }
  console.log('work rule e2e: ok;', JSON.stringify(v.work.tasks.map((t) => [t.task_type, t.worker_turns, t.on_task_turns])));
} finally {
  server.proc.kill('SIGTERM');
  rmSync(dataDir, { recursive: true, force: true });
}
