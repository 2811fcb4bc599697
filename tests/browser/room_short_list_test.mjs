// A hurried worker on a phone (375 px) names a kind of room the building has
// five of ("go to the pod"): the page offers the five pods at once, each as its
// map with its name, within the screen and large enough to tap, with "None of
// these"; a tap on one is confirmed as that room. Real headless Chromium
// against the real `gda serve` and the Initial agent.
// usage: node room_short_list_test.mjs GDA SHOTS_DIR
import { chromium } from 'playwright-core';
import { mkdirSync } from 'node:fs';
import assert from 'node:assert/strict';
import { startServerWithPhase, chromiumArgs, catchSubmit, turkSubmitTo } from './server.mjs';

const [gda, shots] = process.argv.slice(2);
mkdirSync(shots, { recursive: true });
const server = await startServerWithPhase(gda, 'pods');
const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: chromiumArgs });
try {
  const page = await browser.newPage({ viewport: { width: 375, height: 740 } });
  await catchSubmit(page);
  await page.goto(`${server.url}?assignmentId=NASGPODS0000001&hitId=NHITPODS0000001&workerId=NWKRPODS0000001` +
                  `&turkSubmitTo=${encodeURIComponent(turkSubmitTo)}`);
  await page.waitForSelector('#begin:not([hidden])');
  await page.click('#begin');
  await page.waitForSelector('#text-form:not([hidden]) #text:not([disabled])');
  await page.fill('#text', 'go to the pod');
  await page.press('#text', 'Enter');
  await page.waitForSelector('#choices:not([hidden]) button:not([disabled])');
  await page.waitForFunction(() => [...document.querySelectorAll('#choices img')].every((i) => i.complete && i.naturalWidth > 0));
  const list = await page.evaluate(() => ({
    width: document.documentElement.scrollWidth,
    cells: [...document.querySelectorAll('#choices button')].map((b) => {
      const r = b.getBoundingClientRect();
      return { choice: b.dataset.choice || '', text: b.textContent.trim(), w: r.width, h: r.height, left: r.left,
               right: r.right, imgs: b.querySelectorAll('img').length };
    }),
  }));
  await page.screenshot({ path: `${shots}/pods_375.png`, fullPage: true });
  assert.ok(list.width <= 375, `the page is ${list.width} px wide`);
  const pods = list.cells.filter((c) => c.choice).map((c) => c.choice).sort();
  assert.deepEqual(pods, ['3408', '3410', '3424', '3504', '3518'], 'the five pods, no other room');
  assert.ok(list.cells.some((c) => !c.choice && /None of these/.test(c.text)), '"None of these" is offered');
  for (const c of list.cells) {
    assert.ok(c.left >= 0 && c.right <= 375, `${c.choice || 'none'} is off the screen: ${c.left}..${c.right}`);
    assert.ok(c.w >= 80 && c.h >= 40, `${c.choice || 'none'} is ${c.w}x${c.h} px: too small to tap`);
    if (c.choice) {
      assert.equal(c.imgs, 1, `${c.choice} is shown as its map`);
      assert.match(c.text, new RegExp(`Pod ${c.choice}`), `${c.choice} is named`);
    }
  }
  await page.click('#choices button[data-choice="3408"]');
  await page.waitForFunction(() => /You want me to go to here/.test(document.body.textContent));
} finally {
  await browser.close();
  await server.stop();
}
console.log('room short list: ok');
