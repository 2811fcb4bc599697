// Starts a server process (gda serve, or the fake-agent test server) and
// resolves with {proc, host, log} once it prints where it listens (log: what
// it printed until then).
import { spawn } from 'node:child_process';

export function startServerProcess(binary, args, timeoutMs = 60000) {
  const proc = spawn(binary, args, { stdio: ['ignore', 'pipe', 'pipe'] });
  let log = '';
  return new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error(`${binary} did not start:\n${log}`)), timeoutMs);
    const onData = (d) => {
      log += d;
      const m = /listening on http:\/\/([0-9.:]+)\//.exec(log);
      if (m) { clearTimeout(timer); resolve({ proc, host: m[1], log }); }
    };
    proc.stdout.on('data', onData);
    proc.stderr.on('data', onData);
    proc.on('exit', (code) => { clearTimeout(timer); reject(new Error(`${binary} exited (${code}):\n${log}`)); });
  });
}
