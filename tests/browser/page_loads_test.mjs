// The HIT page loads in real headless Chromium from a real server: a fresh
// server opens its "default" phase and shows the instructions; a server whose
// only phase is closed says politely that it takes no new workers.
import { chromium } from 'playwright-core';
import { mkdirSync } from 'node:fs';
import { execFileSync } from 'node:child_process';
import assert from 'node:assert/strict';
import { startServer, chromiumArgs } from './server.mjs';

const [gda, shots] = process.argv.slice(2);
mkdirSync(shots, { recursive: true });
const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: chromiumArgs });
try {
  let server = await startServer(gda, ['--pilot']);  // no MTurk parameters: the pilot page
  try {
    const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
    const response = await page.goto(server.url);
    assert.equal(response.status(), 200);
    assert.match(await page.title(), /robot dialog/i);
    await page.waitForSelector('#begin:not([hidden])');
    await page.screenshot({ path: `${shots}/page_loads.png` });
    const health = await page.request.get(server.url + 'healthz');
    assert.equal((await health.json()).status, 'ok');
  } finally {
    await server.stop();
  }
  server = await startServer(gda, ['--pilot'], {
    before: (dataDir) => {
      execFileSync(gda, ['phase', 'create', 'over', '--data-dir', dataDir]);
      execFileSync(gda, ['phase', 'close', 'over', '--data-dir', dataDir]);
    },
  });
  try {
    const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
    await page.goto(server.url);
    await page.waitForFunction(() => /not taking new workers/.test(document.querySelector('#status').textContent));
    await page.screenshot({ path: `${shots}/page_closed.png` });
  } finally {
    await server.stop();
  }
  console.log('ok: page loads (default phase, closed phase), screenshots in', shots);
} finally {
  await browser.close();
}
