// The real `gda serve` with the real agent (the Initial agent, "seed"), end
// to end over the WebSocket protocol: a whole HIT of three dialogs driven by a
// simulated worker (sim_worker.mjs) that must get every task done, SIGKILL
// and restart in the middle of a dialog with the agent restored from the store
// and the conversation going on, every turn and concept label in the
// database, the survey and the completion code.
// usage: node real_agent_e2e_test.mjs GDA
import { execFileSync } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import assert from 'node:assert/strict';
import { Client } from './ws_client.mjs';
import { startServerProcess } from './server_process.mjs';
import { taskOf, reply } from './sim_worker.mjs';

const [gda] = process.argv.slice(2);
const dataDir = mkdtempSync(join(tmpdir(), 'gda-real-e2e-'));
const sql = (q) => execFileSync('sqlite3', [join(dataDir, 'gda.sqlite3'), q]).toString().trim();

const startServer = () => startServerProcess(gda, ['serve', '--port', '0', '--data-dir', dataDir, '--admin-token', 'T0KEN']);

async function connect(host) {
  const c = await Client.connect(`ws://${host}/ws`);
  c.send({ type: 'hello', mode: 'mturk', assignment_id: 'RASSIGNMENT0001', hit_id: 'RHIT00000000001', worker_id: 'RWORKER00000001',
    turk_submit_to: 'https://workersandbox.mturk.com' });
  return [c, await c.next('state', 30000)];
}

execFileSync(gda, ['phase', 'create', 'real', '--shape', 'paper', '--split', 'train', '--data-dir', dataDir]);
execFileSync(gda, ['phase', 'open', 'real', '--data-dir', dataDir]);
let server = await startServer();
try {
  const directory = await (await fetch(`http://${server.host}/api/world`)).json();
  let [c, state] = await connect(server.host);
  assert.equal(state.agent_ready, true);
  c.send({ type: 'begin' });
  state = await c.next('state', 30000);
  let killed = false;
  for (let t = 0; t < 3; t++) {
    assert.equal(state.task_index, t);
    const task = taskOf(state.tasks[t], directory);
    let output = state.transcript[state.transcript.length - 1].output;
    let turn = state.transcript.length;
    for (;;) {
      const input = reply(output, task, directory, turn);
      if (!input) break;
      // Kill the server mid-way through the second dialog; the worker reconnects.
      if (t === 1 && turn === 2 && !killed) {
        killed = true;
        server.proc.kill('SIGKILL');
        await new Promise((r) => server.proc.once('exit', r));
        const before = Number(sql('SELECT COUNT(*) FROM turns'));
        server = await startServer();
        [c, state] = await connect(server.host);
        assert.equal(state.task_index, 1, 'resumes at the same task');
        assert.equal(state.transcript.length, turn, 'every committed turn survived');
        assert.equal(Number(sql('SELECT COUNT(*) FROM turns')), before);
        assert.deepEqual(state.transcript[turn - 1].output, output, 'the page shows the same last question');
      }
      c.send({ type: 'say', turn, input });
      const m = await c.next(['agent', 'error'], 30000);
      assert.equal(m.type, 'agent', JSON.stringify(m));
      output = m.output;
      turn++;
    }
    assert.equal(output.done, true, `task ${t} finished`);
    const want = { action: task.action, ...Object.fromEntries(Object.entries(task).filter(([k]) => k !== 'action')) };
    assert.deepEqual(output.action, want, `task ${t}: the agent did what the worker was asked to get done`);
    c.send({ type: 'next' });
    state = await c.next('state', 30000);
  }
  assert.equal(state.stage, 'survey');
  c.send({ type: 'survey', answers: { tasks_easy: 6, understood: 6, frustrated: 1, object_qs: 5, use_navigation: 7, use_delivery: 6, use_relocation: 6 } });
  state = await c.next('state', 30000);
  assert.equal(state.stage, 'submitted');
  assert.match(state.completion_code, /^GDA-[0-9a-f]{20}$/);
  // Every turn is stored with the agent's record; concept answers became labels.
  assert.equal(Number(sql('SELECT COUNT(DISTINCT dialog) FROM turns')), 3);
  assert.equal(Number(sql("SELECT COUNT(*) FROM turns WHERE record NOT LIKE '%belief%' AND turn > 0")), 0);
  assert.ok(Number(sql('SELECT COUNT(*) FROM concept_labels')) > 0, 'concept labels stored');
  // A concept question one dialog asked is not asked in a later one (the next
  // dialog's context reads the closed state, the restarted server included).
  const q = (m) => `json_extract(output, '$.question.${m}')`;
  const repeated = sql(`SELECT ${q('kind')} || ':' || ${q('word')} || ':' || COALESCE(${q('oidx')}, -1) AS k ` +
    `FROM turns WHERE ${q('kind')} LIKE 'concept%' GROUP BY k HAVING COUNT(DISTINCT dialog) > 1`);
  assert.equal(repeated, '', `concept questions asked again in a later dialog: ${repeated}`);
  // The agent's parse cache shows on /metrics: what it parsed since the restart is kept.
  const metrics = await (await fetch(`http://${server.host}/metrics`, { headers: { authorization: 'Bearer T0KEN' } })).text();
  const figure = (name) => Number((metrics.match(new RegExp(`^${name}\\{agent="seed"\\} (\\d+)$`, 'm')) || [])[1]);
  assert.ok(figure('gda_parse_cache_misses_total') >= 1, metrics);
  assert.ok(figure('gda_parse_cache_entries') >= 1 && figure('gda_parse_cache_bytes') > 0, metrics);
  assert.ok(figure('gda_parse_cache_hits_total') >= 0, metrics);
  c.close();
  console.log(`ok: whole HIT with the real agent, ${sql('SELECT COUNT(*) FROM turns')} turns stored, ` +
    `${sql('SELECT COUNT(*) FROM concept_labels')} concept labels, SIGKILL + restart survived`);
} finally {
  server.proc.kill('SIGTERM');
  rmSync(dataDir, { recursive: true, force: true });
}
