// Debian's nginx with deploy/nginx/gda.conf on loopback, a throwaway
// self-signed certificate (openssl), in front of a real gda serve started the
// way deploy/systemd/gda.service starts it (with deploy/gda.json): plain HTTP
// redirects to HTTPS; the page comes with the CSP framing rule for MTurk's
// sites and gzip; /metrics is not served; a WebSocket from a foreign Origin is
// refused; a whole HIT (three dialogs and the survey) over wss:// succeeds
// and every turn is stored.
// usage: node nginx_e2e_test.mjs GDA     (exit 77: nginx or openssl missing)
import { execFileSync, spawn } from 'node:child_process';
import { mkdtempSync, rmSync, readFileSync, writeFileSync, chmodSync, mkdirSync } from 'node:fs';
import { createServer } from 'node:net';
import { request } from 'node:https';
import { get as httpGet } from 'node:http';
import { tmpdir } from 'node:os';
import { join, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import assert from 'node:assert/strict';
import { startServerProcess } from '../server/hit/server_process.mjs';
import { runHit, connect } from './hit_session.mjs';

const [gda] = process.argv.slice(2);
const root = join(dirname(fileURLToPath(import.meta.url)), '../..');
const which = (p) => { try { return execFileSync('sh', ['-c', `command -v ${p} || ls /usr/sbin/${p}`]).toString().trim().split('\n')[0]; } catch { return ''; } };
const nginxBin = which('nginx'), openssl = which('openssl');
if (!nginxBin || !openssl) { console.log(`SKIP: ${nginxBin ? 'openssl' : 'nginx'} is not installed (scripts/install-deps.sh)`); process.exit(77); }

const tmp = mkdtempSync(join(tmpdir(), 'gda-nginx-e2e-'));
chmodSync(tmp, 0o755);  // nginx's workers run as another user when started as root
const dataDir = join(tmp, 'data');
const freePort = () => new Promise((resolve) => { const s = createServer(); s.listen(0, '127.0.0.1', () => { const p = s.address().port; s.close(() => resolve(p)); }); });
let server = null, nginx = null;
try {
  execFileSync(openssl, ['req', '-x509', '-newkey', 'rsa:2048', '-nodes', '-days', '1', '-subj', '/CN=127.0.0.1',
    '-addext', 'subjectAltName=IP:127.0.0.1', '-keyout', join(tmp, 'key.pem'), '-out', join(tmp, 'cert.pem')], { stdio: 'pipe' });
  const ca = readFileSync(join(tmp, 'cert.pem'));

  // gda serve as the unit runs it: its ExecStart, with deploy/gda.json pointed at this tree and a temp data dir.
  const unit = readFileSync(join(root, 'deploy/systemd/gda.service'), 'utf8');
  const exec = /^ExecStart=(\S+) (.*)$/m.exec(unit)[2].split(' ');
  const config = JSON.parse(readFileSync(join(root, 'deploy/gda.json'), 'utf8'));
  assert.equal(config.pilot, false, 'production has no standalone pilot');
  assert.ok(!('admin-token' in config), 'the admin token is not in the config file');
  for (const [k, v] of Object.entries(config)) if (typeof v === 'string') config[k] = v.replace('/opt/gda/', root + '/');
  Object.assign(config, { 'data-dir': dataDir, port: 0, 'metrics-address': '' });
  writeFileSync(join(tmp, 'gda.json'), JSON.stringify(config));
  const args = exec.map((a) => (a === '/etc/gda/gda.json' ? join(tmp, 'gda.json') : a));
  execFileSync(gda, ['phase', 'create', 'web', '--shape', 'paper', '--split', 'train', '--data-dir', dataDir]);
  execFileSync(gda, ['phase', 'open', 'web', '--data-dir', dataDir]);
  server = await startServerProcess(gda, args);

  // nginx with the deploy config: loopback ports, the throwaway certificate, this gda as the upstream.
  const [httpPort, httpsPort] = [await freePort(), await freePort()];
  const site = readFileSync(join(root, 'deploy/nginx/gda.conf'), 'utf8')
    .replace(/^\s*listen \[::\].*$/gm, '')
    .replace(/listen 80;/, `listen 127.0.0.1:${httpPort};`)
    .replace(/listen 443 ssl http2;/, `listen 127.0.0.1:${httpsPort} ssl http2;`)
    .replace(/server 127\.0\.0\.1:8080;/, `server ${server.host};`)
    .replace(/\/etc\/letsencrypt\/live\/gda\.example\.org\/fullchain\.pem/, join(tmp, 'cert.pem'))
    .replace(/\/etc\/letsencrypt\/live\/gda\.example\.org\/privkey\.pem/, join(tmp, 'key.pem'));
  assert.ok(site.includes(`127.0.0.1:${httpsPort} ssl`) && site.includes(server.host), 'the test rewrote the config');
  writeFileSync(join(tmp, 'gda.conf'), site);
  for (const d of ['body', 'proxy', 'fastcgi', 'uwsgi', 'scgi']) { mkdirSync(join(tmp, d)); chmodSync(join(tmp, d), 0o777); }
  writeFileSync(join(tmp, 'nginx.conf'), `daemon off; worker_processes 1; pid ${tmp}/nginx.pid; error_log ${tmp}/error.log warn;
events { worker_connections 256; }
http { include /etc/nginx/mime.types; default_type application/octet-stream; access_log ${tmp}/access.log;
  client_body_temp_path ${tmp}/body; proxy_temp_path ${tmp}/proxy; fastcgi_temp_path ${tmp}/fastcgi;
  uwsgi_temp_path ${tmp}/uwsgi; scgi_temp_path ${tmp}/scgi;
  include ${tmp}/gda.conf; }
`);
  execFileSync(nginxBin, ['-t', '-p', tmp, '-c', join(tmp, 'nginx.conf')], { stdio: 'pipe' });
  nginx = spawn(nginxBin, ['-p', tmp, '-c', join(tmp, 'nginx.conf')], { stdio: ['ignore', 'inherit', 'inherit'] });
  const fetchTls = (path, headers = {}) => new Promise((resolve, reject) => {
    const req = request({ host: '127.0.0.1', port: httpsPort, path, ca, headers }, (res) => {
      const chunks = []; res.on('data', (c) => chunks.push(c)); res.on('end', () => resolve({ status: res.statusCode, headers: res.headers, body: Buffer.concat(chunks) }));
    });
    req.on('error', reject); req.end();
  });
  for (let i = 0; ; i++) {
    try { await fetchTls('/healthz'); break; } catch (e) { if (i > 100) throw e; await new Promise((r) => setTimeout(r, 100)); }
  }

  // Plain HTTP goes to HTTPS.
  const redirect = await new Promise((resolve) => httpGet({ host: '127.0.0.1', port: httpPort, path: '/x?y=1' }, resolve));
  assert.equal(redirect.statusCode, 301);
  assert.match(redirect.headers.location, /^https:\/\/127\.0\.0\.1\/x\?y=1$/);
  // The page: one CSP, framable by MTurk's worker and sandbox sites only; HSTS.
  const page = await fetchTls('/');
  assert.equal(page.status, 200);
  const csp = page.headers['content-security-policy'];
  assert.equal(typeof csp, 'string', 'exactly one Content-Security-Policy header');
  assert.match(csp, /frame-ancestors 'self' https:\/\/www\.mturk\.com https:\/\/workersandbox\.mturk\.com;/);
  assert.match(page.headers['strict-transport-security'], /max-age=\d+/);
  // Static files are gzipped, and arrive whole.
  const js = await fetchTls('/hit.js', { 'accept-encoding': 'gzip' });
  assert.equal(js.status, 200);
  assert.equal(js.headers['content-encoding'], 'gzip');
  const { gunzipSync } = await import('node:zlib');
  assert.equal(gunzipSync(js.body).toString(), readFileSync(join(root, 'web/hit.js'), 'utf8'));
  assert.equal((await fetchTls('/metrics')).status, 404, '/metrics is not served to the internet');

  // A browser WebSocket from another site is refused through the proxy; from the page's own host it is not.
  const origin = `https://127.0.0.1:${httpsPort}`;
  await assert.rejects(connect(`wss://127.0.0.1:${httpsPort}/ws`, { ca, headers: { Origin: 'https://evil.example' } }), /403/);
  const directory = JSON.parse((await fetchTls('/api/world')).body.toString());
  const hit = await runHit(`wss://127.0.0.1:${httpsPort}/ws`, directory, 1, { wsOptions: { ca, headers: { Origin: origin } } });
  assert.match(hit.code, /^GDA-[0-9a-f]{20}$/);
  assert.equal(hit.done, 3, 'every task got done through the proxy');
  const sql = (q) => execFileSync('sqlite3', [join(dataDir, 'gda.sqlite3'), q]).toString().trim();
  assert.equal(Number(sql("SELECT COUNT(*) FROM turns WHERE input IS NOT NULL")), hit.latencies.length, 'every turn stored');
  assert.equal(sql("SELECT stage FROM assignments WHERE assignment_id = 'OPSA0000000001'"), 'submitted');
  const log = readFileSync(join(tmp, 'access.log'), 'utf8');
  assert.match(log, /"GET \/ws HTTP\/1\.1" 101 /, 'the WebSocket went through nginx');
  assert.match(log, /"GET \/ws HTTP\/1\.1" 403 /, 'the foreign Origin was refused upstream');
  console.log(`ok: a whole HIT over wss:// through nginx, ${hit.latencies.length} turns`);
} finally {
  if (nginx) nginx.kill('SIGTERM');
  if (server) server.proc.kill('SIGTERM');
  await new Promise((r) => setTimeout(r, 300));
  rmSync(tmp, { recursive: true, force: true });
}
