// Pilot mode only when asked for, end to end: without --pilot a pilot hello
// is refused; with it, new pilot assignments are rate-limited per address
// (a returning one is not), and pilot rows stay out of the phase progress
// and of gda export unless --include-pilot.
// usage: node pilot_e2e_test.mjs GDA GDA_FAKE_SERVE
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import assert from 'node:assert/strict';
import WebSocket from 'ws';
import { Client } from './ws_client.mjs';
import { startServerProcess } from './server_process.mjs';

const [gda, fakeServe] = process.argv.slice(2);
const dataDir = mkdtempSync(join(tmpdir(), 'gda-pilot-e2e-'));
const token = 'pilot-test-token-0123456789';
const start = (extra) => startServerProcess(fakeServe, ['--data-dir', dataDir, '--admin-token', token, ...extra], 15000);
const stop = (s) => new Promise((r) => { s.proc.once('exit', r); s.proc.kill('SIGTERM'); });
async function connect(host, localAddress) {
  const c = new Client(new WebSocket(`ws://${host}/ws`, { localAddress }));
  await new Promise((resolve, reject) => { c.ws.once('open', resolve); c.ws.once('error', reject); });
  return c;
}
const pilot = (id) => ({ type: 'hello', mode: 'pilot', assignment_id: id });

execFileSync(gda, ['phase', 'create', 'p1', '--shape', 'paper', '--split', 'train', '--data-dir', dataDir]);
execFileSync(gda, ['phase', 'open', 'p1', '--data-dir', dataDir]);
try {
  let s = await start([]);
  let c = await connect(s.host);
  c.send(pilot('p1'));
  const refused = await c.next('error');
  assert.equal(refused.code, 'pilot_disabled');
  assert.equal(refused.fatal, true);
  await stop(s);

  s = await start(['--pilot']);
  // five new pilot assignments at once from one address, then no more
  for (let i = 0; i < 5; ++i) {
    c = await connect(s.host);
    c.send(pilot(`p${i}`));
    assert.equal((await c.next('state')).mode, 'pilot');
    c.close();
  }
  c = await connect(s.host);
  c.send(pilot('p5'));
  const limited = await c.next('error');
  assert.equal(limited.code, 'pilot_rate_limited', JSON.stringify(limited));
  c = await connect(s.host);
  c.send(pilot('p0'));
  assert.equal((await c.next('state')).assignment_id, 'p0', 'a returning pilot is not limited');
  c.close();
  c = await connect(s.host, '127.0.0.2');
  c.send(pilot('p5'));
  assert.equal((await c.next('state')).mode, 'pilot', 'another address has its own allowance');
  c.close();
  // one MTurk assignment beside them
  c = await connect(s.host);
  c.send({ type: 'hello', mode: 'mturk', assignment_id: 'ASSIGNMENT0000000001', hit_id: 'HIT00000000000001',
           worker_id: 'WORKER000000001', turk_submit_to: 'https://www.mturk.com' });
  assert.equal((await c.next('state')).mode, 'mturk');
  c.close();

  const base = `http://${s.host}`;
  const phases = await (await fetch(`${base}/admin/api/phases`, { headers: { Authorization: `Bearer ${token}` } })).json();
  assert.equal(phases[0].progress.assignments, 1, JSON.stringify(phases[0].progress));
  assert.equal(phases[0].progress.pilot_assignments, 6);
  await stop(s);
  const progress = execFileSync(gda, ['phase', 'list', '--data-dir', dataDir]).toString();
  console.log(progress.trim());

  const out = join(dataDir, 'export');
  execFileSync(gda, ['export', '--format', 'jsonl', '--out', out, '--data-dir', dataDir]);
  let rows = readFileSync(join(out, 'assignments.jsonl'), 'utf8').trim().split('\n').map((l) => JSON.parse(l));
  assert.deepEqual(rows.map((r) => r.mode), ['mturk']);
  assert.equal(readFileSync(join(out, 'dialogs.jsonl'), 'utf8').trim().split('\n').length, 3);
  execFileSync(gda, ['export', '--format', 'jsonl', '--include-pilot', '--out', out, '--data-dir', dataDir]);
  rows = readFileSync(join(out, 'assignments.jsonl'), 'utf8').trim().split('\n').map((l) => JSON.parse(l));
  assert.equal(rows.filter((r) => r.mode === 'pilot').length, 6);
  console.log('pilot e2e: ok');
} finally {
  rmSync(dataDir, { recursive: true, force: true });
}
