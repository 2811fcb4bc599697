// A whole HIT in real headless Chromium against a real server (the HIT service
// with the scripted test agent, gda_fake_serve): preview, instructions, the
// three dialogs (with a reload in the middle), the survey and the form POST to
// turkSubmitTo/mturk/externalSubmit, with a screenshot of each stage.
// usage: node whole_hit_test.mjs GDA GDA_FAKE_SERVE SHOTS_DIR
import { chromium } from 'playwright-core';
import { mkdirSync } from 'node:fs';
import { execFileSync } from 'node:child_process';
import assert from 'node:assert/strict';
import { startServer, chromiumArgs, catchSubmit, turkSubmitTo } from './server.mjs';

const [gda, fakeServe, shots] = process.argv.slice(2);
mkdirSync(shots, { recursive: true });
const server = await startServer(fakeServe, [], {
  before: (dataDir) => {
    execFileSync(gda, ['phase', 'create', 'b1', '--shape', 'paper', '--split', 'train', '--data-dir', dataDir]);
    execFileSync(gda, ['phase', 'open', 'b1', '--data-dir', dataDir]);
  },
  subcommand: null,
});
const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: chromiumArgs });
const shot = (page, name) => page.screenshot({ path: `${shots}/${name}.png` });
try {
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  const submit = turkSubmitTo;
  const posted = await catchSubmit(page);
  // Preview: instructions and the example, no dialog, no start button.
  await page.goto(`${server.url}?assignmentId=ASSIGNMENT_ID_NOT_AVAILABLE&hitId=H1`);
  await page.waitForSelector('#preview-note:not([hidden])');
  assert.equal(await page.isHidden('#begin'), true);
  await shot(page, '1_preview');

  const q = `assignmentId=ASG100000000001&hitId=HIT100000000001&workerId=WKR100000000001&turkSubmitTo=${encodeURIComponent(submit)}`;
  await page.goto(`${server.url}?${q}`);
  await page.waitForSelector('#begin:not([hidden])');
  await shot(page, '2_instructions');
  await page.click('#begin');

  // Navigation: the map with the goal; a command (with markup, which must stay text), a confirmation.
  await page.waitForSelector('#task-pictures img');
  await page.fill('#text', '<img src=x onerror="window.pwned=1">go to the kitchen');
  await page.press('#text', 'Enter');
  await page.waitForSelector('#yes-no:not([hidden])');
  assert.match(await page.textContent('#chat'), /<img src=x/);
  assert.equal(await page.evaluate(() => window.pwned), undefined);
  assert.equal(await page.locator('#chat span.role-goal').count(), 1);
  await shot(page, '3_navigation_confirm');
  // Reload mid-dialog: the conversation so far comes back.
  await page.reload();
  await page.waitForSelector('#yes-no:not([hidden])');
  assert.match(await page.textContent('#chat'), /You want me to go to here/);
  await page.click('#yes');
  await page.waitForSelector('#next:not([hidden])');
  await page.click('#next');

  // Delivery: the object photo and the person; a concept question over the grid.
  await page.waitForFunction(() => document.querySelector('#task-title').textContent === 'Delivery');
  await page.fill('#text', 'bring the rattling can to bob');
  await page.press('#text', 'Enter');
  await page.waitForSelector('#objects:not([hidden]) button');
  assert.equal(await page.locator('#objects button').count(), 9);  // 8 nearby + none of them
  await shot(page, '4_delivery_objects');
  await page.click('#objects button.none');
  await page.waitForSelector('#text-form:not([hidden])');
  await page.fill('#text', 'bring it to bob');
  await page.press('#text', 'Enter');
  await page.waitForSelector('#yes-no:not([hidden])');
  await page.click('#yes');
  await page.waitForSelector('#next:not([hidden])');
  await page.click('#next');

  await page.waitForFunction(() => document.querySelector('#task-title').textContent === 'Relocation');
  assert.equal(await page.locator('#task-pictures img').count(), 3);
  await page.fill('#text', 'move it');
  await page.press('#text', 'Enter');
  await page.waitForSelector('#yes-no:not([hidden])');
  await shot(page, '5_relocation');
  await page.click('#yes');
  await page.waitForSelector('#next:not([hidden])');
  await page.click('#next');

  await page.waitForSelector('#survey:not([hidden])');
  for (const item of ['tasks_easy', 'understood', 'frustrated', 'object_qs', 'use_navigation', 'use_delivery', 'use_relocation'])
    await page.check(`input[name="${item}"][value="5"]`);
  await page.fill('#comment', 'nice robot');
  await shot(page, '6_survey');
  await page.click('#survey-form button');
  await page.waitForSelector('#done:not([hidden])');
  const code = await page.textContent('#code');
  assert.match(code, /^GDA-[0-9a-f]{20}$/);
  await shot(page, '7_done');
  await page.click('#submit-form button');
  await page.waitForFunction(() => document.body.textContent.includes('submitted'));
  assert.match(posted(), /assignmentId=ASG100000000001/);
  assert.match(posted(), new RegExp('completionCode=' + code));
  console.log('ok: whole HIT from preview to submit; screenshots in', shots);
} finally {
  await browser.close();
  await server.stop();
}
