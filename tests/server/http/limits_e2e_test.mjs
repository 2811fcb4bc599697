// HTTP limits end to end, with raw sockets against the real server
// (gda_fake_serve: the real HitApp and HttpServer): HEAD answers headers only
// and keep-alive stays in step; 414, 431, 408 (slow headers, slow body); the
// global and per-address connection caps (503, 429); the accept loop backs off
// when descriptors run out instead of spinning, and recovers.
// usage: node limits_e2e_test.mjs GDA_FAKE_SERVE
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import assert from 'node:assert/strict';
import { startServerProcess } from '../hit/server_process.mjs';
import { exchange, parseResponses, openRawWebSocket } from './raw_client.mjs';

const [fakeServe] = process.argv.slice(2);
const dirs = [];
const servers = [];
async function start(args, wrap) {
  const dataDir = mkdtempSync(join(tmpdir(), 'gda-limits-'));
  dirs.push(dataDir);
  const argv = ['--data-dir', dataDir, ...args];
  const s = wrap ? await startServerProcess('sh', ['-c', `${wrap}; exec "$0" "$@"`, fakeServe, ...argv], 15000)
    : await startServerProcess(fakeServe, argv, 15000);
  s.port = Number(s.host.split(':')[1]);
  s.log = '';
  s.proc.stdout.on('data', (d) => { s.log += d; });
  s.proc.stderr.on('data', (d) => { s.log += d; });
  servers.push(s);
  return s;
}
const get = (path, extra = '') => `GET ${path} HTTP/1.1\r\nHost: t\r\n${extra}\r\n`;
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
const cpuSeconds = (pid) => {
  const f = readFileSync(`/proc/${pid}/stat`, 'utf8').split(') ')[1].split(' ');
  return (Number(f[11]) + Number(f[12])) / 100;  // utime + stime, in clock ticks of 1/100 s
};

try {
  const s = await start(['--header-timeout', '1', '--body-timeout', '1']);

  // --- HEAD: the GET headers with the real Content-Length, no body; the next
  // pipelined response on the same connection starts right after the headers.
  for (const path of ['/healthz', '/', '/hit.js']) {
    const r = await exchange(s.port, get(path).replace('GET', 'HEAD') + get(path), { timeoutMs: 1500 });
    const [head, full] = parseResponses(r.data, [0]);
    assert.equal(head.status, 200, `${path}: ${r.data.slice(0, 200)}`);
    assert.equal(full.status, 200, `HEAD ${path} left stray bytes: ${r.data.slice(0, 300)}`);
    assert.ok(Number(head.headers['content-length']) > 0);
    assert.equal(head.headers['content-length'], full.headers['content-length']);
    assert.equal(full.body.length, Number(full.headers['content-length']));
  }

  // --- 414 for a long target, 431 for long headers; both close the connection.
  let r = await exchange(s.port, get('/' + 'a'.repeat(9000)));
  assert.match(r.data, /^HTTP\/1.1 414 /);
  assert.ok(r.closed);
  r = await exchange(s.port, get('/' + 'a'.repeat(40000)));
  assert.match(r.data, /^HTTP\/1.1 414 /, 'a target beyond the header limit is still a 414');
  r = await exchange(s.port, get('/healthz', `X-Big: ${'b'.repeat(20000)}\r\n`));
  assert.match(r.data, /^HTTP\/1.1 431 /);
  assert.ok(r.closed);
  r = await exchange(s.port, get('/healthz', `X-Ok: ${'b'.repeat(4000)}\r\n`));
  assert.match(r.data, /^HTTP\/1.1 200 /, 'headers under the limit are served');

  // --- 408: headers that stall, a body that stalls; an idle connection just closes.
  r = await exchange(s.port, 'GET /healthz HTTP/1.1\r\nHost: t\r\n', { timeoutMs: 4000 });
  assert.match(r.data, /^HTTP\/1.1 408 /);
  assert.ok(r.closed && r.ms < 3000, `408 after ${r.ms} ms`);
  r = await exchange(s.port, 'POST /admin/api/phases HTTP/1.1\r\nHost: t\r\nContent-Length: 100\r\n\r\n0123456789',
    { timeoutMs: 4000 });
  assert.match(r.data, /^HTTP\/1.1 408 /);
  r = await exchange(s.port, get('/healthz'), { timeoutMs: 4000 });
  assert.match(r.data, /^HTTP\/1.1 200 /);
  assert.ok(r.closed && !r.data.includes('408'), 'an idle keep-alive connection closes without a 408');
  // Slowloris: one header byte every 300 ms keeps no connection past the header timeout.
  r = await exchange(s.port, [...'GET /healthz HTTP/1.1\r\nHost: t\r\nX-A: b\r\n\r\n'], { gapMs: 300, timeoutMs: 6000 });
  assert.match(r.data, /^HTTP\/1.1 408 /);

  // --- request bodies arriving share the global budget (here 2 MiB): two that
  // announce 900 KB each stall and hold it, a third gets 503, a fourth that
  // announces more than the body limit gets 413 at once.
  const b = await start(['--ws-pending-mb', '2', '--body-timeout', '5']);
  const post = (n) => `POST /admin/api/phases HTTP/1.1\r\nHost: t\r\nContent-Length: ${n}\r\n\r\n0123`;
  const stalled = [exchange(b.port, post(900000), { timeoutMs: 1500 }), exchange(b.port, post(900000), { timeoutMs: 1500 })];
  await sleep(300);
  r = await exchange(b.port, post(900000), { timeoutMs: 1000 });
  assert.match(r.data, /^HTTP\/1.1 503 /, r.data);
  r = await exchange(b.port, post(2000000), { timeoutMs: 1000 });
  assert.match(r.data, /^HTTP\/1.1 413 /, r.data);
  await Promise.all(stalled);
  await sleep(300);
  r = await exchange(b.port, post(900000), { timeoutMs: 700 });
  assert.equal(r.data, '', 'the budget was given back: this one is read (and stalls)');

  // --- connection caps: 3 per address, 5 in all (WebSockets hold their places).
  const c = await start(['--max-connections', '5', '--max-connections-per-address', '3']);
  const held = [];
  for (let i = 0; i < 3; ++i) held.push(await openRawWebSocket(c.port));
  r = await exchange(c.port, get('/healthz'));
  assert.match(r.data, /^HTTP\/1.1 429 /, 'a 4th connection from one address');
  r = await exchange(c.port, get('/healthz'), { localAddress: '127.0.0.2' });
  assert.match(r.data, /^HTTP\/1.1 200 /, 'another address still gets in');
  held.push(await openRawWebSocket(c.port, { localAddress: '127.0.0.2' }));
  held.push(await openRawWebSocket(c.port, { localAddress: '127.0.0.3' }));
  r = await exchange(c.port, get('/healthz'), { localAddress: '127.0.0.4' });
  assert.match(r.data, /^HTTP\/1.1 503 /, 'a 6th connection in all');
  held.shift().destroy();
  await sleep(200);
  r = await exchange(c.port, get('/healthz'));
  assert.match(r.data, /^HTTP\/1.1 200 /, 'a closed connection gives its place back');
  held.forEach((h) => h.destroy());

  // --- out of descriptors: 64 allowed, 1000 connections asked for, 120 opened.
  const f = await start(['--max-connections', '1000', '--max-connections-per-address', '0'], 'ulimit -n 64');
  const sockets = [];
  const net = await import('node:net');
  for (let i = 0; i < 120; ++i) {
    const k = net.connect({ port: f.port, host: '127.0.0.1' });
    k.on('error', () => {});
    sockets.push(k);
  }
  await sleep(500);
  const cpu0 = cpuSeconds(f.proc.pid);
  await sleep(3000);
  const cpu = cpuSeconds(f.proc.pid) - cpu0;
  console.log(`out of descriptors: ${cpu.toFixed(2)} CPU-s in 3 s; ${(f.log.match(/accept:/g) || []).length} accept log line(s)`);
  assert.ok(cpu < 0.5, `the accept loop spins: ${cpu} CPU-s in 3 s`);
  const acceptLines = (f.log.match(/accept: /g) || []).length;
  assert.ok(acceptLines >= 1 && acceptLines <= 2, `accept log lines: ${acceptLines}\n${f.log.slice(0, 2000)}`);
  sockets.forEach((k) => k.destroy());
  await sleep(1500);  // the back-off is at most 1 s
  r = await exchange(f.port, get('/healthz'));
  assert.match(r.data, /^HTTP\/1.1 200 /, 'serves again once descriptors are free');
  console.log('limits e2e: ok');
} finally {
  for (const s of servers) s.proc.kill('SIGTERM');
  await sleep(300);
  for (const d of dirs) rmSync(d, { recursive: true, force: true });
}
