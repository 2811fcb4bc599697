// A crash campaign: WORKERS simulated workers do whole HITs at once (new
// assignments as they finish) while the server is SIGKILLed at random moments
// KILLS times and restarted on the same port; workers reconnect and go on from
// the state they are sent, resending an input whose reply never came. At the
// end every turn a worker got a reply for is in the store exactly once, with
// the input that was sent, and nothing is stored twice.
// usage: node crash_campaign_e2e_test.mjs GDA GDA_FAKE_SERVE [KILLS=12] [WORKERS=6]
import { execFileSync } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import net from 'node:net';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import assert from 'node:assert/strict';
import { Client } from './ws_client.mjs';
import { startServerProcess } from './server_process.mjs';

const [gda, fakeServe, kills = '12', workers = '6'] = process.argv.slice(2);
const KILLS = Number(kills), WORKERS = Number(workers);
const dataDir = mkdtempSync(join(tmpdir(), 'gda-crash-'));
const sql = (q) => execFileSync('sqlite3', ['-separator', '\t', join(dataDir, 'gda.sqlite3'), q]).toString().trim();
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
const port = await new Promise((r) => { const s = net.createServer().listen(0, '127.0.0.1', () => { const p = s.address().port; s.close(() => r(p)); }); });
const start = () => startServerProcess(fakeServe, ['--data-dir', dataDir, '--port', String(port), '--ws-rate', '1000'], 15000);

execFileSync(gda, ['phase', 'create', 'crash', '--shape', 'paper', '--split', 'train', '--data-dir', dataDir]);
execFileSync(gda, ['phase', 'open', 'crash', '--data-dir', dataDir]);

const acked = new Map();  // "assignment|position|turn" -> input sent, for every reply received
let server = await start();
let killsDone = 0, submitted = 0, reconnects = 0, resent = 0;
let stopping = false;

// What the scripted worker says next to the fake agent, from the last output.
const inputFor = (output) => (output.expects === 'yes_no' ? { kind: 'yes' } : { kind: 'text', text: 'go to 3512' });

async function worker(w) {
  for (let hit = 0; !stopping; hit++) {
    const id = `W${w}H${hit}`.padStart(14, '0');
    const hello = { type: 'hello', mode: 'mturk', assignment_id: `A${id}`, hit_id: 'CRASHHIT0000001', worker_id: `W${id}`,
                    turk_submit_to: 'https://workersandbox.mturk.com' };
    let pendingInput = null;  // sent, no reply yet: [position, turn, input]
    for (let done = false; !done;) {
      let c;
      try {
        c = await Client.connect(`ws://127.0.0.1:${port}/ws`);
        c.send(hello);
        let state = await c.next('state', 5000);
        for (;;) {
          if (state.stage === 'instructions') { c.send({ type: 'begin' }); state = await c.next('state', 5000); continue; }
          if (state.stage === 'survey') {
            c.send({ type: 'survey', answers: { tasks_easy: 5, understood: 5, frustrated: 2, object_qs: 4, use_navigation: 6, use_delivery: 6, use_relocation: 6 } });
            state = await c.next('state', 5000);
            continue;
          }
          if (state.stage === 'submitted') { submitted++; done = true; break; }
          const position = state.task_index;
          let turn = state.transcript.length;
          let output = state.transcript[turn - 1].output;
          if (pendingInput && pendingInput[0] === position && pendingInput[1] === turn) resent++;  // its reply never came
          while (!output.done) {
            const input = inputFor(output);
            pendingInput = [position, turn, input];
            c.send({ type: 'say', turn, input });
            const m = await c.next(['agent', 'error'], 5000);
            if (m.type === 'error') throw new Error(`${m.code}: ${m.message}`);
            acked.set(`A${id}|${position}|${turn}`, input);
            pendingInput = null;
            output = m.output;
            turn++;
          }
          c.send({ type: 'next' });
          state = await c.next('state', 5000);
        }
      } catch (e) {
        if (!/ECONNREFUSED|_closed|no .* message within|closed|socket hang up|ECONNRESET/.test(String(e))) console.log(`worker ${w}: ${e}`);
        reconnects++;
        await sleep(50);
      } finally {
        if (c) c.close();
      }
    }
  }
}

const runs = Array.from({ length: WORKERS }, (_, w) => worker(w));
const t0 = Date.now();
while (killsDone < KILLS) {
  await sleep(100 + Math.random() * 600);
  await new Promise((r) => { server.proc.once('exit', r); server.proc.kill('SIGKILL'); });
  killsDone++;
  server = await start();
}
await sleep(1500);  // the last run finishes some HITs
stopping = true;
await Promise.race([Promise.all(runs), sleep(20000)]);
server.proc.kill('SIGTERM');
await new Promise((r) => server.proc.once('exit', r));

try {
  const rows = sql("SELECT a.assignment_id, d.position, t.turn, t.input FROM turns t JOIN dialogs d ON d.id = t.dialog " +
                   'JOIN assignments a ON a.id = d.assignment WHERE t.turn > 0').split('\n').filter(Boolean);
  const stored = new Map();
  for (const r of rows) {
    const [a, p, t, input] = r.split('\t');
    const key = `${a}|${p}|${t}`;
    assert.ok(!stored.has(key), `stored twice: ${key}`);
    stored.set(key, JSON.parse(input));
  }
  let lost = 0, wrong = 0;
  for (const [key, input] of acked) {
    const s = stored.get(key);
    if (!s) lost++;
    else if (s.kind !== input.kind || (input.text && s.text !== input.text)) wrong++;
  }
  console.log(`crash campaign: ${killsDone} SIGKILLs in ${((Date.now() - t0) / 1000).toFixed(1)} s, ${WORKERS} workers, ` +
              `${submitted} HITs submitted, ${acked.size} acknowledged turns (${stored.size} stored), ` +
              `${reconnects} reconnects, ${resent} inputs resent; lost ${lost}, wrong ${wrong}, duplicated 0`);
  assert.equal(lost, 0, 'acknowledged turns lost');
  assert.equal(wrong, 0, 'turns stored with another input');
  assert.ok(submitted > 0 && acked.size > 0, 'the campaign did some work');
  assert.equal(sql('SELECT COUNT(*) FROM (SELECT dialog, turn FROM turns GROUP BY dialog, turn HAVING COUNT(*) > 1)'), '0');
  console.log('crash campaign e2e: ok');
} finally {
  rmSync(dataDir, { recursive: true, force: true });
}
process.exit(0);
