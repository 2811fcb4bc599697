// The worker's page as a hurried worker on a phone (375 px) and on a desktop
// (1280 px) sees it, in real headless Chromium against the real `gda serve`
// and the real agent: a whole HIT by clicks and typing, asserting what the page
// shows: nothing wider than the screen, the task panel and every picture of
// it visible, relocation's maps captioned From/To, object grids and choice
// lists with usable cells, the newest question on screen when a grid opens,
// the worker's picks shown as the picture (and name) they chose, buttons
// disabled while a reply is pending, a double click sending one input and no
// protocol error, the survey within the screen, a copy button for the code.
// usage: node narrow_screen_test.mjs GDA SHOTS_DIR
import { chromium } from 'playwright-core';
import { mkdirSync, writeFileSync } from 'node:fs';
import assert from 'node:assert/strict';
import { startServerWithPhase, chromiumArgs, catchSubmit, turkSubmitTo } from './server.mjs';
import { taskOf, reply } from '../server/hit/sim_worker.mjs';

const [gda, shots] = process.argv.slice(2);
mkdirSync(shots, { recursive: true });
const server = await startServerWithPhase(gda, 'narrow');
const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: chromiumArgs });

async function hit(width, n) {
  const height = width < 500 ? 740 : 800;
  const page = await browser.newPage({ viewport: { width, height } });
  const shot = (name) => page.screenshot({ path: `${shots}/w${width}_${name}.png`, fullPage: true });
  await catchSubmit(page);
  const inbox = [], sent = [];
  page.on('websocket', (ws) => {
    ws.on('framereceived', (f) => { try { inbox.push(JSON.parse(f.payload)); } catch {} });
    ws.on('framesent', (f) => { try { sent.push(JSON.parse(f.payload)); } catch {} });
  });
  const nextOf = async (type) => {
    for (let i = 0; i < 600; i++) {
      const k = inbox.findIndex((m) => m.type === type);
      if (k >= 0) return inbox.splice(k, 1)[0];
      await page.waitForTimeout(50);
    }
    throw new Error(`no ${type} message; got ${JSON.stringify(inbox.map((m) => m.type))}`);
  };
  const fits = async (where) => {
    const [sw, iw] = await page.evaluate(() => [document.documentElement.scrollWidth, window.innerWidth]);
    assert.ok(sw <= iw, `${width} px, ${where}: the page is ${sw} px wide`);
  };
  // The newest robot message is on screen (not scrolled away in the chat or the page).
  const newestVisible = async (where) => {
    const r = await page.evaluate(() => {
      const m = document.querySelector('#chat .msg.robot.newest'), chat = document.querySelector('#chat');
      if (!m) return null;
      const a = m.getBoundingClientRect(), c = chat.getBoundingClientRect();
      const body = m.querySelector('.body').getBoundingClientRect();
      return { top: a.top, bottom: a.bottom, ctop: c.top, cbottom: c.bottom, vh: window.innerHeight, words: body.width };
    });
    assert.ok(r, `${where}: no robot message`);
    assert.ok(r.bottom > Math.max(0, r.ctop) && r.top < Math.min(r.vh, r.cbottom), `${width} px, ${where}: the newest question is out of view ${JSON.stringify(r)}`);
    assert.ok(r.words >= 150, `${width} px, ${where}: the question's words get ${r.words} px`);
  };
  const directory = await (await page.request.get(server.url + 'api/world')).json();
  await page.goto(`${server.url}?assignmentId=NASG0000000000${n}&hitId=NHIT0000000000${n}&workerId=NWKR0000000000${n}&turkSubmitTo=${encodeURIComponent(turkSubmitTo)}`);
  await page.waitForSelector('#begin:not([hidden])');
  await fits('instructions');
  let state = await nextOf('state');
  await page.click('#begin');
  state = await nextOf('state');
  let doubleClicked = false, pickedObject = false, sawChoice = false;
  // Concept questions over the whole HIT: the framing once, and never the same
  // word about an object the worker has already answered for it.
  let framings = 0;
  const answered = new Set();
  const onConcept = (output, input) => {
    const q = output.question || {};
    if (/I'm still learning/.test(output.text)) framings++;
    if (q.kind === 'concept_yes_no') {
      const key = q.word + '/' + q.value;
      assert.ok(!answered.has(key), `asked '${q.word}' about ${q.value} again in one HIT`);
      answered.add(key);
    } else if (q.kind === 'concept_show' && input) {
      for (const o of input.kind === 'object' ? [input.oidx] : output.objects) answered.add(q.word + '/oidx_' + o);
    }
  };
  for (let t = 0; t < 3; t++) {
    const task = taskOf(state.tasks[t], directory);
    await page.waitForSelector('#task-pictures img');
    await page.waitForFunction(() => [...document.querySelectorAll('#task-pictures img')].every((i) => i.complete && i.naturalWidth > 0));
    const panel = await page.evaluate(() => {
      const p = document.querySelector('#task-panel').getBoundingClientRect();
      return { w: p.width, h: p.height, pics: [...document.querySelectorAll('#task-pictures figure')].map((f) => {
        const r = f.querySelector('img').getBoundingClientRect();
        return { w: r.width, h: r.height, caption: f.querySelector('figcaption').textContent, kind: f.className };
      }) };
    });
    assert.ok(panel.w >= Math.min(300, width * 0.3) && panel.h >= 150, `${width} px: task panel ${panel.w}x${panel.h}`);
    for (const p of panel.pics) assert.ok(p.w >= 40 && p.h >= 30, `${width} px: a task picture is ${p.w}x${p.h}`);
    if (state.tasks[t].type === 'relocation') {
      const maps = panel.pics.filter((p) => p.kind === 'map').map((p) => p.caption);
      assert.deepEqual(maps.map((c) => c.split(':')[0]), ['From', 'To'], `relocation captions ${maps}`);
    }
    const person = panel.pics.find((p) => p.kind === 'person');
    if (person) assert.ok(person.w <= 96, `the person's picture is not blown up (${person.w} px)`);
    if (person) assert.match(person.caption, /: \S/, 'the person is named beside the picture');
    await fits(`task ${t}`);
    let output = state.transcript[state.transcript.length - 1].output;
    for (let turn = 1; ; turn++) {
      let input = reply(output, task, directory, turn);
      if (!input) break;
      const asked = output;
      if (input.kind === 'text') {
        await page.waitForSelector('#text-form:not([hidden]) #text:not([disabled])');
        await page.fill('#text', input.text);
        await page.press('#text', 'Enter');
      } else if (input.kind === 'yes' || input.kind === 'no') {
        await page.waitForSelector(`#yes-no:not([hidden]) #${input.kind}:not([disabled])`);
        if (!doubleClicked) {
          // A double click: one input goes out, the buttons are disabled until the reply.
          doubleClicked = true;
          const before = sent.filter((m) => m.type === 'say').length;
          const disabledAfterClick = await page.evaluate((id) => { document.getElementById(id).click(); return document.getElementById('yes').disabled && document.getElementById('no').disabled; }, input.kind);
          assert.ok(disabledAfterClick, 'yes/no disabled while the reply is pending');
          await page.dblclick('#' + input.kind, { force: true }).catch(() => {});
          onConcept(output, input);
          const m = await nextOf('agent');
          output = m.output;
          await page.waitForTimeout(400);
          const says = sent.filter((x) => x.type === 'say').length - before;
          assert.equal(says, 1, `a double click sent ${says} inputs`);
          assert.equal(await page.locator('#chat .msg.note').count(), 0, 'no error shown: ' + await page.textContent('#chat'));
          continue;
        }
        await page.click('#' + input.kind);
      } else if (input.kind === 'none' || input.kind === 'object') {
        await page.waitForSelector('#objects:not([hidden]) button.none:not([disabled])');
        await page.waitForFunction(() => [...document.querySelectorAll('#objects img')].every((i) => i.complete));
        await page.waitForTimeout(100);
        await newestVisible('object grid');
        const cells = await page.evaluate(() => [...document.querySelectorAll('#objects button img')].map((i) => i.getBoundingClientRect().width));
        for (const w of cells) assert.ok(w >= 70, `${width} px: an object cell is ${w} px wide`);
        await fits('object grid');
        await shot(`objects_${t}`);
        if (!pickedObject) {
          pickedObject = true;
          const oidx = output.objects[0];
          await page.click(`#objects button[data-oidx="${oidx}"]`);
          input = { kind: 'object', oidx };
          onConcept(asked, input);
          input = null;
          await page.waitForFunction(() => document.querySelectorAll('#chat .msg.you').length > 0);
          const mine = await page.evaluate(() => { const m = [...document.querySelectorAll('#chat .msg.you')].pop(); return { text: m.textContent, imgs: m.querySelectorAll('img').length }; });
          assert.equal(mine.imgs, 1, 'the object the worker pointed at is shown as its picture');
          assert.doesNotMatch(mine.text, /object \d+/);
        } else {
          await page.click('#objects button.none');
        }
      } else if (input.kind === 'choice') {
        sawChoice = true;
        await page.waitForSelector('#choices:not([hidden]) button:not([disabled])');
        await page.waitForTimeout(100);
        await newestVisible('choice list');
        await fits('choice list');
        await shot(`choice_${t}`);
        await page.click(input.choice ? `#choices button[data-choice="${input.choice}"]` : '#choices button.none');
        const mine = await page.evaluate(() => { const m = [...document.querySelectorAll('#chat .msg.you')].pop(); return { text: m.textContent, imgs: m.querySelectorAll('img').length }; });
        assert.doesNotMatch(mine.text, /object \d+|room \d+|YOU room/i, `the pick shows as ${mine.text}`);
        if (input.choice && !['walk', 'bring', 'move'].includes(input.choice)) assert.equal(mine.imgs, 1, 'the pick is shown as its picture');
        if (!input.choice) assert.match(mine.text, /None of these/);
      }
      if (input) onConcept(asked, input);
      const m = await nextOf('agent');
      output = m.output;
    }
    onConcept(output, null);
    assert.equal(output.done, true, `task ${t} done`);
    for (const [role, value] of Object.entries(task)) assert.equal(output.action[role], value, `task ${t} ${role}`);
    await page.waitForSelector('#next:not([hidden])');
    writeFileSync(`${shots}/w${width}_task_${t}.txt`, await page.evaluate(() => [...document.querySelectorAll('#chat .msg')].map((m) => m.textContent).join('\n')));
    await fits(`task ${t} done`);
    await shot(`task_${t}_done`);
    await page.click('#next');
    state = await nextOf('state');
  }
  assert.ok(doubleClicked, 'a yes/no question was double-clicked');
  assert.equal(framings, 1, "the 'I'm still learning' framing once per HIT");
  await page.waitForSelector('#survey:not([hidden])');
  await fits('survey');
  const radios = await page.evaluate(() => [...document.querySelectorAll('#likert input')].map((i) => i.getBoundingClientRect().right));
  for (const r of radios) assert.ok(r <= width, `${width} px: a survey button ends at ${r}`);
  assert.match(await page.textContent("#likert"), /1 = strongly disagree.*7 = strongly agree/);
  await shot('survey');
  for (const item of state.survey_items) await page.check(`input[name="${item}"][value="5"]`);
  await page.click('#survey-form button');
  await page.waitForSelector('#done:not([hidden])');
  assert.match(await page.textContent('#code'), /^GDA-[0-9a-f]{20}$/);
  assert.equal(await page.isVisible('#copy-code'), true);
  await fits('done');
  await shot('done');
  await page.close();
  return { sawChoice, pickedObject };
}

try {
  const narrow = await hit(375, 1);
  const wide = await hit(1280, 2);
  console.log('ok: whole HITs at 375 px and 1280 px;', JSON.stringify({ narrow, wide }), 'screenshots in', shots);
} finally {
  await browser.close();
  await server.stop();
}
