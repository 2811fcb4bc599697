// Memory under hostile WebSockets: N connections (default 2,000, spread over
// ten loopback addresses) each send the header of a KB-kilobyte text frame
// (default 250) and all of it but the last kilobyte, then stall. The server's
// RSS must stay under LIMIT MB (default 300): sessions that would take the
// global budget for arriving messages over its size are closed with 1013, and
// a well-behaved client is still served afterwards.
// usage: node pending_frames_e2e_test.mjs GDA_FAKE_SERVE|GDA [N] [KB] [LIMIT_MB] [-- extra server flags]
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import assert from 'node:assert/strict';
import { startServerProcess } from '../hit/server_process.mjs';
import { Client } from '../hit/ws_client.mjs';
import { openRawWebSocket, textFrameHeader } from './raw_client.mjs';

const argv = process.argv.slice(2);
const dash = argv.indexOf('--');
const extra = dash >= 0 ? argv.slice(dash + 1) : [];
const [server, n = '2000', kb = '250', limitMb = '300'] = dash >= 0 ? argv.slice(0, dash) : argv;
const N = Number(n), KB = Number(kb), LIMIT = Number(limitMb);
const rssMb = (pid) => Number(/VmRSS:\s+(\d+)/.exec(readFileSync(`/proc/${pid}/status`, 'utf8'))[1]) / 1024;
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

const dataDir = mkdtempSync(join(tmpdir(), 'gda-frames-'));
const sub = /(^|\/)gda$/.test(server) ? ['serve'] : [];  // `gda serve` as well as gda_fake_serve
const s = await startServerProcess(server, [...sub, '--data-dir', dataDir, '--port', '0', ...extra], 60000);
const port = Number(s.host.split(':')[1]);
try {
  const before = rssMb(s.proc.pid);
  let peak = before, busy = 0, opened = 0;
  const sampler = setInterval(() => { peak = Math.max(peak, rssMb(s.proc.pid)); }, 100);
  const payload = Buffer.alloc((KB - 1) * 1024, 'a');
  const sockets = [];
  const t0 = Date.now();
  await Promise.all(Array.from({ length: N }, async (_, i) => {
    const sock = await openRawWebSocket(port, { localAddress: `127.0.1.${1 + (i % 10)}` });
    opened++;
    sockets.push(sock);
    let seen = Buffer.alloc(0);
    sock.on('data', (d) => {
      seen = Buffer.concat([seen, d]);
      // A close frame (0x88) whose code is 1013, try again later.
      const at = seen.indexOf(0x88);
      if (at >= 0 && seen.length >= at + 4 && seen.readUInt16BE(at + 2) === 1013) { busy++; seen = Buffer.alloc(0); }
    });
    sock.on('error', () => {});
    sock.write(textFrameHeader(KB * 1024));
    sock.write(payload);
  }));
  await sleep(4000);  // let every write land
  clearInterval(sampler);
  peak = Math.max(peak, rssMb(s.proc.pid));
  const after = rssMb(s.proc.pid);
  console.log(`${opened} hostile connections x ${KB - 1} KB of a ${KB} KB frame in ${Date.now() - t0} ms: ` +
              `RSS ${before.toFixed(0)} MB before, peak ${peak.toFixed(0)} MB, ${after.toFixed(0)} MB after; ` +
              `${busy} closed with 1013`);
  assert.equal(opened, N);
  assert.ok(peak <= LIMIT, `peak RSS ${peak.toFixed(0)} MB is over ${LIMIT} MB`);
  if (N * KB > 64 * 1024 * 1.2) assert.ok(busy > 0, 'nobody was closed although the budget was exceeded');
  // A well-behaved client still gets in and is answered.
  const c = await Client.connect(`ws://127.0.0.1:${port}/ws`);
  c.send({ type: 'ping' });
  await c.next('pong', 10000);
  c.close();
  sockets.forEach((k) => k.destroy());
  await sleep(2000);
  console.log(`all closed: RSS ${rssMb(s.proc.pid).toFixed(0)} MB`);
  console.log('pending frames e2e: ok');
} finally {
  s.proc.kill('SIGTERM');
  await sleep(300);
  rmSync(dataDir, { recursive: true, force: true });
}
