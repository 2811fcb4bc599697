// The HIT page loads in real headless Chromium from a real server.
import { chromium } from 'playwright-core';
import { mkdirSync } from 'node:fs';
import assert from 'node:assert/strict';
import { startServer, chromiumArgs } from './server.mjs';

const [gda, shots] = process.argv.slice(2);
mkdirSync(shots, { recursive: true });
const server = await startServer(gda);
const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: chromiumArgs });
try {
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  const response = await page.goto(server.url);
  assert.equal(response.status(), 200);
  assert.match(await page.title(), /robot dialog/i);
  // No phase is open on a fresh server: the page says so politely.
  await page.waitForFunction(() => /not taking new workers/.test(document.querySelector('#status').textContent));
  await page.screenshot({ path: `${shots}/page_loads.png` });
  const health = await page.request.get(server.url + 'healthz');
  assert.equal((await health.json()).status, 'ok');
  console.log('ok: page loads, screenshot in', shots);
} finally {
  await browser.close();
  await server.stop();
}
