// A whole HIT in real headless Chromium against the real `gda serve` with the
// real agent (the Initial agent): instructions, the three tasks, the survey
// and the submission. The worker acts only through the page (typing, the
// yes/no buttons, the object grid, the choice picker); what to answer comes
// from the simulated worker of tests/server/hit/sim_worker.mjs, fed the agent's
// messages as they arrive over the page's WebSocket. A screenshot per stage.
// usage: node real_agent_hit_test.mjs GDA SHOTS_DIR
import { chromium } from 'playwright-core';
import { mkdirSync } from 'node:fs';
import assert from 'node:assert/strict';
import { startServerWithPhase, chromiumArgs, catchSubmit, turkSubmitTo } from './server.mjs';
import { taskOf, reply } from '../server/hit/sim_worker.mjs';

const [gda, shots] = process.argv.slice(2);
mkdirSync(shots, { recursive: true });
const server = await startServerWithPhase(gda, 'real');
const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: chromiumArgs });
const shot = (page, name) => page.screenshot({ path: `${shots}/real_${name}.png` });
try {
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  const submit = turkSubmitTo;
  const posted = await catchSubmit(page);
  // What the server sends the page, as it arrives.
  const inbox = [];
  page.on('websocket', (ws) => ws.on('framereceived', (f) => { try { inbox.push(JSON.parse(f.payload)); } catch {} }));
  const nextOf = async (type) => {
    for (let i = 0; i < 600; i++) {
      const k = inbox.findIndex((m) => m.type === type);
      if (k >= 0) return inbox.splice(k, 1)[0];
      await page.waitForTimeout(50);
    }
    throw new Error(`no ${type} message; got ${JSON.stringify(inbox.map((m) => m.type))}`);
  };
  const directory = await (await page.request.get(server.url + 'api/world')).json();

  await page.goto(`${server.url}?assignmentId=RASG00000000001&hitId=RHIT0000000001&workerId=RWKR0000000001&turkSubmitTo=${encodeURIComponent(submit)}`);
  await page.waitForSelector('#begin:not([hidden])');
  let state = await nextOf('state');
  await page.click('#begin');
  state = await nextOf('state');
  for (let t = 0; t < 3; t++) {
    const task = taskOf(state.tasks[t], directory);
    let output = state.transcript[state.transcript.length - 1].output;
    for (let turn = 1; ; turn++) {
      const input = reply(output, task, directory, turn);
      if (!input) break;
      if (input.kind === 'text') {
        await page.waitForSelector('#text-form:not([hidden])');
        await page.fill('#text', input.text);
        await page.press('#text', 'Enter');
      } else if (input.kind === 'yes' || input.kind === 'no') {
        await page.waitForSelector('#yes-no:not([hidden])');
        await page.click('#' + input.kind);
      } else if (input.kind === 'none') {
        await page.waitForSelector('#objects:not([hidden]) button.none');
        if (t === 1) await shot(page, 'concept_question');
        await page.click('#objects button.none');
      } else if (input.kind === 'object') {
        await page.click(`#objects button[title="object ${input.oidx}"]`);
      } else if (input.kind === 'choice') {
        await page.waitForSelector('#choices:not([hidden]) button');
        await shot(page, `choice_${t}`);
        await page.click(input.choice ? `#choices button[data-choice="${input.choice}"]` : '#choices button.none');
      }
      const m = await nextOf('agent');
      output = m.output;
    }
    assert.equal(output.done, true, `task ${t} done`);
    for (const [role, value] of Object.entries(task)) assert.equal(output.action[role], value, `task ${t} ${role}`);
    await page.waitForSelector('#next:not([hidden])');
    await shot(page, `task_${t}_done`);
    await page.click('#next');
    state = await nextOf('state');
  }
  await page.waitForSelector('#survey:not([hidden])');
  for (const item of ['tasks_easy', 'understood', 'frustrated', 'object_qs', 'use_navigation', 'use_delivery', 'use_relocation'])
    await page.check(`input[name="${item}"][value="6"]`);
  await page.click('#survey-form button');
  await page.waitForSelector('#done:not([hidden])');
  const code = await page.textContent('#code');
  assert.match(code, /^GDA-[0-9a-f]{20}$/);
  await shot(page, 'submitted');
  await page.click('#submit-form button');
  await page.waitForFunction(() => document.body.textContent.includes('submitted'));
  assert.match(posted(), new RegExp('completionCode=' + code));
  console.log('ok: a whole HIT with the real agent in Chromium; screenshots in', shots);
} finally {
  await browser.close();
  await server.stop();
}
