// What browsers are told and allowed, end to end with the real server: a CSP
// that lets only MTurk's worker and sandbox sites (and the page itself) frame
// the page; WebSocket Origins outside the allow-list refused (403); /metrics
// behind the admin token or on its own --metrics-address; wrong admin tokens
// rate-limited per address (429 even for the right one once blocked).
// usage: node browser_headers_e2e_test.mjs GDA_FAKE_SERVE
import http from 'node:http';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import assert from 'node:assert/strict';
import WebSocket from 'ws';
import { startServerProcess } from './server_process.mjs';

const [fakeServe] = process.argv.slice(2);
const token = 'headers-token-0123456789';
const dirs = [];
const servers = [];
async function start(extra) {
  const dataDir = mkdtempSync(join(tmpdir(), 'gda-headers-'));
  dirs.push(dataDir);
  const s = await startServerProcess(fakeServe, ['--data-dir', dataDir, '--admin-token', token, ...extra], 15000);
  servers.push(s);
  return s;
}
// GET with an optional bearer token and source address: {status, headers, body}.
function get(host, path, { bearer, localAddress } = {}) {
  const [hostname, port] = host.split(':');
  return new Promise((resolve, reject) => {
    const req = http.request({ hostname, port, path, localAddress, headers: bearer ? { Authorization: `Bearer ${bearer}` } : {} },
      (res) => { let body = ''; res.on('data', (d) => { body += d; }); res.on('end', () => resolve({ status: res.statusCode, headers: res.headers, body })); });
    req.on('error', reject);
    req.end();
  });
}
// Resolves with 'open' or the HTTP status of a refused upgrade.
function upgrade(host, origin) {
  return new Promise((resolve) => {
    const ws = new WebSocket(`ws://${host}/ws`, origin ? { origin } : {});
    ws.on('open', () => { ws.close(); resolve('open'); });
    ws.on('unexpected-response', (_, res) => resolve(res.statusCode));
    ws.on('error', () => {});
  });
}

try {
  const s = await start([]);
  // --- CSP on the page and everything else
  for (const path of ['/', '/hit.js', '/healthz']) {
    const r = await get(s.host, path);
    const csp = r.headers['content-security-policy'] || '';
    assert.match(csp, /frame-ancestors 'self' https:\/\/www\.mturk\.com https:\/\/workersandbox\.mturk\.com(;|$)/, `${path}: ${csp}`);
    assert.match(csp, /form-action 'self' https:\/\/www\.mturk\.com https:\/\/workersandbox\.mturk\.com/);
    assert.match(csp, /default-src 'self'/);
  }

  // --- Origin allow-list: own host and MTurk by default; no Origin is not a browser
  assert.equal(await upgrade(s.host, `http://${s.host}`), 'open');
  assert.equal(await upgrade(s.host, 'https://www.mturk.com'), 'open');
  assert.equal(await upgrade(s.host, 'https://workersandbox.mturk.com'), 'open');
  assert.equal(await upgrade(s.host), 'open');
  assert.equal(await upgrade(s.host, 'https://evil.example'), 403);
  assert.equal(await upgrade(s.host, `http://${s.host}.evil.example`), 403);
  assert.equal(await upgrade(s.host, 'http://127.0.0.1:1'), 403, 'same address, another port');

  // --- /metrics behind the admin token
  assert.equal((await get(s.host, '/metrics', { localAddress: '127.0.0.3' })).status, 401);
  const m = await get(s.host, '/metrics', { bearer: token });
  assert.equal(m.status, 200);
  assert.match(m.body, /gda_connections_active/);

  // --- admin tokens: 10 wrong ones from an address, then it is blocked, even for the right one
  for (let i = 0; i < 10; ++i) assert.equal((await get(s.host, '/admin/api/phases', { bearer: `guess-${i}` })).status, 401);
  const blocked = await get(s.host, '/admin/api/phases', { bearer: token });
  assert.equal(blocked.status, 429, 'the right token answers nothing once blocked');
  assert.equal(blocked.headers['retry-after'], '60');
  assert.equal((await get(s.host, '/admin/api/phases', { bearer: token, localAddress: '127.0.0.2' })).status, 200,
    'another address is not blocked');
  const t0 = Date.now();
  let tries = 0, answered = 0;
  while (Date.now() - t0 < 1000) { tries++; if ((await get(s.host, '/admin/api/phases', { bearer: 'x' })).status !== 429) answered++; }
  console.log(`admin-token guessing from a blocked address: ${answered} of ${tries} attempts in 1 s checked`);
  assert.equal(answered, 0);

  // --- a separate metrics listener: no token there, nothing on the main port
  const t = await start(['--metrics-address', '127.0.0.1:0', '--ws-origins', '']);
  const mport = /metrics on port (\d+)/.exec(t.log)[1];
  const own = await get(`127.0.0.1:${mport}`, '/metrics');
  assert.equal(own.status, 200);
  assert.match(own.body, /gda_store_committed_total/);
  assert.equal((await get(t.host, '/metrics', { bearer: token })).status, 404);
  // --ws-origins '' leaves only the server's own host
  assert.equal(await upgrade(t.host, 'https://www.mturk.com'), 403);
  assert.equal(await upgrade(t.host, `http://${t.host}`), 'open');
  console.log('browser headers e2e: ok');
} finally {
  for (const s of servers) s.proc.kill('SIGTERM');
  await new Promise((r) => setTimeout(r, 300));
  for (const d of dirs) rmSync(d, { recursive: true, force: true });
}
