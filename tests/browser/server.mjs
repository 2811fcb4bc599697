// Starts `gda serve` on a free loopback port with a fresh data dir and resolves
// when it reports where it listens. The caller stops it with stop().
import { execFileSync, spawn } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

// options.before(dataDir) runs first (e.g. `gda phase create`); options.subcommand
// null starts a binary that takes no subcommand (gda_fake_serve).
export async function startServer(gda, extraArgs = [], options = {}) {
  const dataDir = mkdtempSync(join(tmpdir(), 'gda-browser-'));
  if (options.before) options.before(dataDir);
  const sub = options.subcommand === null ? [] : ['serve'];
  const proc = spawn(gda, [...sub, '--port', '0', '--data-dir', dataDir, ...extraArgs], { stdio: ['ignore', 'pipe', 'pipe'] });
  let log = '';
  const url = await new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error('gda serve did not start:\n' + log)), 20000);
    const onData = (chunk) => {
      log += chunk;
      const m = /listening on (http:\/\/[0-9.:]+\/)/.exec(log);
      if (m) { clearTimeout(timer); resolve(m[1]); }
    };
    proc.stdout.on('data', onData);
    proc.stderr.on('data', onData);
    proc.on('exit', (code) => reject(new Error(`gda serve exited with ${code}:\n${log}`)));
  });
  return {
    url, dataDir, proc,
    async stop() {
      proc.kill('SIGTERM');
      await new Promise((r) => proc.once('exit', r));
      rmSync(dataDir, { recursive: true, force: true });
    },
  };
}

// startServer with one open phase named `phase` (the paper's HIT on the
// training split with the Initial agent), as a fresh deployment serves it.
export function startServerWithPhase(gda, phase, extraArgs = []) {
  return startServer(gda, extraArgs, {
    before: (dataDir) => {
      execFileSync(gda, ['phase', 'create', phase, '--shape', 'paper', '--split', 'train', '--data-dir', dataDir]);
      execFileSync(gda, ['phase', 'open', phase, '--data-dir', dataDir]);
    },
  });
}

export const chromiumArgs = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking'];

// MTurk's sandbox, as far as a HIT page can see it: the form POST to
// {turkSubmitTo}/mturk/externalSubmit is answered locally (nothing leaves the
// machine) and recorded. Returns the turkSubmitTo URL and a getter for the body.
export const turkSubmitTo = 'https://workersandbox.mturk.com';
export async function catchSubmit(page) {
  let posted = null;
  await page.route(`${turkSubmitTo}/**`, (route) => {
    posted = route.request().postData();
    route.fulfill({ status: 200, contentType: 'text/html', body: '<p>submitted</p>' });
  });
  return () => posted;
}
