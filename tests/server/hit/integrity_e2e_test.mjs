// Integrity at start, end to end with the real server process: a session cut
// by SIGKILL is closed at the next start ('server restart'); a deleted or
// empty secret with codes issued stops the start with a message that says so
// (and the secret is not replaced); a 0-byte or garbage database is refused
// with its path and the newest backup beside it.
// usage: node integrity_e2e_test.mjs GDA GDA_FAKE_SERVE
import { execFileSync } from 'node:child_process';
import { copyFileSync, existsSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import assert from 'node:assert/strict';
import { Client } from './ws_client.mjs';
import { startServerProcess } from './server_process.mjs';

const [gda, fakeServe] = process.argv.slice(2);
const dataDir = mkdtempSync(join(tmpdir(), 'gda-integrity-e2e-'));
const db = join(dataDir, 'gda.sqlite3');
const sql = (q) => execFileSync('sqlite3', [db, q]).toString().trim();
const start = () => startServerProcess(fakeServe, ['--data-dir', dataDir], 15000);
async function refusal() {
  try {
    const s = await start();
    s.proc.kill('SIGKILL');
    assert.fail('the server started');
  } catch (e) {
    return e.message;
  }
}
const stop = (s) => new Promise((r) => { s.proc.once('exit', r); s.proc.kill('SIGTERM'); });

execFileSync(gda, ['phase', 'create', 'p1', '--shape', 'paper', '--split', 'train', '--data-dir', dataDir]);
execFileSync(gda, ['phase', 'open', 'p1', '--data-dir', dataDir]);
try {
  // --- a session open at SIGKILL is closed at the next start
  let s = await start();
  const c = await Client.connect(`ws://${s.host}/ws`);
  c.send({ type: 'hello', mode: 'mturk', assignment_id: 'ASSIGNMENT00000000001', hit_id: 'HIT000000000000000001',
           worker_id: 'WORKER0000001', turk_submit_to: 'https://workersandbox.mturk.com' });
  assert.equal((await c.next('state')).stage, 'instructions');
  await new Promise((r) => setTimeout(r, 300));  // the session row is written by the store's thread
  await new Promise((r) => { s.proc.once('exit', r); s.proc.kill('SIGKILL'); });
  assert.equal(sql('SELECT COUNT(*) FROM sessions WHERE ended_at IS NULL'), '1');
  s = await start();
  assert.equal(sql('SELECT COUNT(*) FROM sessions WHERE ended_at IS NULL'), '0');
  assert.equal(sql("SELECT end_reason FROM sessions ORDER BY id LIMIT 1"), 'server restart');
  await stop(s);

  // --- the secret: never silently replaced once codes exist
  const secret = readFileSync(join(dataDir, 'secret'), 'utf8');
  sql("UPDATE assignments SET completion_code = 'GDA-0123456789abcdef0123'");
  rmSync(join(dataDir, 'secret'));
  let why = await refusal();
  assert.match(why, /secret is missing but the database holds 1 completion code/, why);
  assert.ok(!existsSync(join(dataDir, 'secret')), 'a new secret was made');
  writeFileSync(join(dataDir, 'secret'), '');
  why = await refusal();
  assert.match(why, /secret is empty.*restore the file/s, why);
  writeFileSync(join(dataDir, 'secret'), secret);
  s = await start();
  await stop(s);

  // --- a 0-byte or damaged database is refused, naming it and the newest backup
  sql('PRAGMA wal_checkpoint(TRUNCATE)');
  copyFileSync(db, db + '.bak');
  writeFileSync(db, '');
  rmSync(db + '-wal', { force: true });
  rmSync(db + '-shm', { force: true });
  why = await refusal();
  assert.ok(why.includes(`${db} is empty (0 bytes)`), why);
  assert.ok(why.includes(`newest backup beside it is ${db}.bak`), why);
  writeFileSync(db, Buffer.alloc(16384, 0x42));
  why = await refusal();
  assert.ok(why.includes(`${db} is damaged`), why);
  copyFileSync(db + '.bak', db);
  s = await start();  // the backup restored: starts, the HIT's rows still there
  await stop(s);
  assert.equal(sql('SELECT COUNT(*) FROM assignments'), '1');
  console.log('integrity e2e: ok');
} finally {
  rmSync(dataDir, { recursive: true, force: true });
}
