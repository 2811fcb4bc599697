// One whole HIT (three dialogs and the survey) by the simulated worker of
// tests/server/hit/sim_worker.mjs over a WebSocket URL (ws:// or wss://, with
// `wsOptions` such as a CA for a self-signed certificate). Resolves with the
// turn latencies (ms, input sent -> agent reply) and the completion code;
// rejects on any error message. `ends` are the replies' performance.now() times. Used by the deploy tests and scripts/bench-backup.
import WebSocket from 'ws';
import { Client } from '../server/hit/ws_client.mjs';
import { taskOf, reply } from '../server/hit/sim_worker.mjs';

export async function connect(url, wsOptions = {}) {
  const c = new Client(new WebSocket(url, wsOptions));
  await new Promise((resolve, reject) => { c.ws.once('open', resolve); c.ws.once('error', reject); });
  return c;
}

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

// `id` makes the assignment, HIT and worker ids (MTurk-shaped); `thinkMs` is the
// mean pause before each turn; `onTurn()` is called after each reply.
export async function runHit(url, directory, id, { wsOptions = {}, thinkMs = 0, onTurn = () => {} } = {}) {
  const c = await connect(url, wsOptions);
  const tag = String(id).padStart(10, '0');
  const expect = async (types) => {
    const m = await c.next([...types, 'error'], 30000);
    if (m.type === 'error') throw new Error(`session ${id}: ${JSON.stringify(m)}`);
    return m;
  };
  const latencies = [], ends = [];
  c.send({ type: 'hello', mode: 'mturk', assignment_id: `OPSA${tag}`, hit_id: 'OPSHIT00000001', worker_id: `OPSW${tag}`,
    turk_submit_to: 'https://workersandbox.mturk.com' });
  await expect(['state']);
  c.send({ type: 'begin' });
  let state = await expect(['state']);
  let done = 0;
  for (let t = 0; t < 3; t++) {
    const task = taskOf(state.tasks[t], directory);
    let output = state.transcript[state.transcript.length - 1].output;
    for (let turn = state.transcript.length; ; turn++) {
      const input = reply(output, task, directory, turn);
      if (!input) break;
      if (thinkMs) await sleep(thinkMs * (0.5 + Math.random()));
      const t0 = performance.now();
      c.send({ type: 'say', turn, input });
      output = (await expect(['agent'])).output;
      const t1 = performance.now();
      latencies.push(t1 - t0);
      ends.push(t1);
      onTurn();
    }
    if (output.done) done++;
    c.send({ type: 'next' });
    state = await expect(['state']);
  }
  c.send({ type: 'survey', answers: { tasks_easy: 5, understood: 5, frustrated: 2, object_qs: 4, use_navigation: 6, use_delivery: 6, use_relocation: 6 } });
  state = await expect(['state']);
  c.close();
  if (state.stage !== 'submitted') throw new Error(`session ${id}: ended in stage ${state.stage}`);
  return { latencies, ends, done, code: state.completion_code };
}
