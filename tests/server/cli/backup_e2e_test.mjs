// gda backup while a real gda serve runs sessions: every backup (of a database
// large enough to be copied in several chunks) is a consistent database
// (quick_check; every dialog's turns without holes, the ballast whole), they
// grow as turns commit, the one taken after the sessions holds every turn;
// gda restore is refused while the server has the database open, and once it
// is stopped puts a backup back (the replaced database kept beside it) and the
// server starts on it.
// usage: node backup_e2e_test.mjs GDA
import { execFileSync, execFile } from 'node:child_process';
import { mkdtempSync, rmSync, existsSync, readdirSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { promisify } from 'node:util';
import assert from 'node:assert/strict';
import { startServerProcess } from '../hit/server_process.mjs';
import { runHit } from '../../deploy/hit_session.mjs';

const [gda] = process.argv.slice(2);
const tmp = mkdtempSync(join(tmpdir(), 'gda-backup-e2e-'));
const dataDir = join(tmp, 'data');
const sql = (file, q) => execFileSync('sqlite3', [file, q]).toString().trim();
const run = promisify(execFile);

execFileSync(gda, ['phase', 'create', 'b', '--shape', 'paper', '--split', 'train', '--data-dir', dataDir]);
execFileSync(gda, ['phase', 'open', 'b', '--data-dir', dataDir]);
// 48 MiB of ballast: a backup copies it in several chunks while turns commit.
sql(join(dataDir, 'gda.sqlite3'), `CREATE TABLE ballast (b BLOB); WITH RECURSIVE c(x) AS (SELECT 1 UNION ALL SELECT x + 1 FROM c
  WHERE x < 768) INSERT INTO ballast SELECT randomblob(65536) FROM c;`);
let server = await startServerProcess(gda, ['serve', '--port', '0', '--data-dir', dataDir, '--log-level', 'warn']);
try {
  const directory = await (await fetch(`http://${server.host}/api/world`)).json();
  let finished = false;
  const sessions = Promise.all([0, 1, 2, 3].map((i) => runHit(`ws://${server.host}/ws`, directory, i, { thinkMs: 120 })))
    .finally(() => { finished = true; });
  const backups = [];
  while (!finished) {
    const out = join(tmp, `mid-${backups.length}.sqlite3`);
    await run(gda, ['backup', '--data-dir', dataDir, '--out', out, '--json']);
    backups.push(out);
    await new Promise((r) => setTimeout(r, 150));
  }
  const results = await sessions;
  assert.ok(backups.length >= 2, `only ${backups.length} backups were taken while sessions ran`);
  const last = join(tmp, 'after.sqlite3');
  execFileSync(gda, ['backup', '--data-dir', dataDir, '--out', last]);
  // A backup never overwrites.
  assert.throws(() => execFileSync(gda, ['backup', '--data-dir', dataDir, '--out', last], { stdio: 'pipe' }), /exists/);
  const turnsLive = Number(sql(join(dataDir, 'gda.sqlite3'), 'SELECT COUNT(*) FROM turns'));
  const sent = results.reduce((a, r) => a + r.latencies.length, 0);
  assert.ok(turnsLive > sent, 'every worker turn (and the openings) is stored');
  let previous = 0;
  for (const b of [...backups, last]) {
    assert.equal(sql(b, 'PRAGMA quick_check'), 'ok', b);
    assert.equal(sql(b, 'SELECT COUNT(*) FROM ballast'), '768', b);
    assert.ok(!existsSync(b + '-wal'), `${b} is one self-contained file`);
    const n = Number(sql(b, 'SELECT COUNT(*) FROM turns'));
    assert.ok(n >= previous, `${b}: ${n} turns after an earlier backup had ${previous}`);
    previous = n;
    // Each dialog's turns are 0..k without a hole: the copy is one commit's picture.
    assert.equal(sql(b, 'SELECT COUNT(*) FROM (SELECT dialog FROM turns GROUP BY dialog HAVING MAX(turn) + 1 != COUNT(*))'), '0', b);
  }
  assert.equal(previous, turnsLive, 'the backup after the sessions holds every turn');
  assert.ok(!readdirSync(tmp).some((f) => f.includes('.partial-')), 'no temporary file left');

  // Restore is refused while the server runs, and changes nothing.
  const mid = backups[0];
  assert.ok(Number(sql(mid, 'SELECT COUNT(*) FROM turns')) < turnsLive, 'the first backup was taken mid-way');
  assert.throws(() => execFileSync(gda, ['restore', '--data-dir', dataDir, '--from', mid], { stdio: 'pipe' }), /in use/);
  assert.equal(Number(sql(join(dataDir, 'gda.sqlite3'), 'SELECT COUNT(*) FROM turns')), turnsLive);
  server.proc.kill('SIGTERM');
  await new Promise((r) => server.proc.once('exit', r));
  server = null;
  // A damaged backup is refused.
  assert.throws(() => execFileSync(gda, ['restore', '--data-dir', dataDir, '--from', join(tmp, 'nosuch')], { stdio: 'pipe' }), /no such backup/);
  const out = execFileSync(gda, ['restore', '--data-dir', dataDir, '--from', mid]).toString();
  const kept = /is (\S+before-restore-\S+)/.exec(out)[1];
  assert.equal(Number(sql(kept, 'SELECT COUNT(*) FROM turns')), turnsLive, 'the replaced database is kept whole');
  const restored = Number(sql(join(dataDir, 'gda.sqlite3'), 'SELECT COUNT(*) FROM turns'));
  assert.equal(restored, Number(sql(mid, 'SELECT COUNT(*) FROM turns')));
  server = await startServerProcess(gda, ['serve', '--port', '0', '--data-dir', dataDir, '--log-level', 'warn']);
  assert.equal((await fetch(`http://${server.host}/healthz`)).status, 200);
  console.log(`ok: ${backups.length} backups during ${sent} turns; restored ${restored} of ${turnsLive} turns`);
} finally {
  if (server) server.proc.kill('SIGKILL');
  rmSync(tmp, { recursive: true, force: true });
}
