// The HIT's words in one place: a changed copy of hits/hit_text.json changes
// both the page (instructions, survey wording and scale labels, the fields'
// maxlength) and the server (a message over the file's limit is refused, one
// at it is taken); a broken file stops gda serve at start with "file: what".
// usage: node hit_text_test.mjs GDA GDA_FAKE_SERVE SHOTS_DIR
import { chromium } from 'playwright-core';
import { execFileSync, spawnSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import assert from 'node:assert/strict';
import WebSocket from 'ws';
import { startServer, chromiumArgs } from './server.mjs';

const [gda, fakeServe, shots] = process.argv.slice(2);
mkdirSync(shots, { recursive: true });
const source = join(dirname(fileURLToPath(import.meta.url)), '../../hits/hit_text.json');
const dir = mkdtempSync(join(tmpdir(), 'gda-hit-text-'));
const text = JSON.parse(readFileSync(source, 'utf8'));
text.limits.max_input_chars = 40;
text.limits.max_comment_chars = 33;
text.instructions.title = 'Instructions (test copy)';
text.survey.items[1].text = 'The test robot understood me.';
text.survey.scale.min_label = 'not at all';
const changed = join(dir, 'changed.json');
writeFileSync(changed, JSON.stringify(text));

// --- a broken file is refused at start, naming the file and what is wrong
const broken = join(dir, 'broken.json');
const cases = [
  ['{"format": "gda-hit-text", ', /not valid JSON/],
  [JSON.stringify({ ...text, limits: { max_input_chars: 0, max_comment_chars: 5 } }), /limits\.max_input_chars/],
  [JSON.stringify({ ...text, version: 99 }), /newer/],
  [JSON.stringify({ ...text, survey: { ...text.survey, items: text.survey.items.slice(1) } }), /survey\.items/],
];
for (const [body, why] of cases) {
  writeFileSync(broken, body);
  for (const [bin, sub] of [[gda, ['serve']], [fakeServe, []]]) {
    const data = join(dir, 'data-broken');
    const r = spawnSync(bin, [...sub, '--port', '0', '--data-dir', data, '--hit-text', broken], { timeout: 20000 });
    const out = r.stdout.toString() + r.stderr.toString();
    assert.notEqual(r.status, 0, `${bin} started with a broken HIT text:\n${out}`);
    assert.ok(out.includes(`${broken}: `), `the error names the file:\n${out}`);
    assert.match(out, why);
  }
}

const server = await startServer(fakeServe, ['--hit-text', changed, '--pilot'], {
  before: (dataDir) => {
    execFileSync(gda, ['phase', 'create', 't1', '--shape', 'paper', '--split', 'train', '--data-dir', dataDir]);
    execFileSync(gda, ['phase', 'open', 't1', '--data-dir', dataDir]);
  },
  subcommand: null,
});
const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: chromiumArgs });
try {
  // --- the page: what the file says
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  await page.goto(`${server.url}?assignmentId=ASSIGNMENT_ID_NOT_AVAILABLE&hitId=H1`);
  await page.waitForSelector('#preview-note:not([hidden])');
  assert.equal(await page.textContent('#instructions-title'), 'Instructions (test copy)');
  assert.match(await page.textContent('#instructions-text'), /Navigation: a floor plan with a red X/);
  assert.equal(await page.locator('#instructions-text span.role-goal').count(), 1, 'the example marks the role');
  for (const id of ['text', 'init-command', 'init-rephrasing'])
    assert.equal(await page.evaluate((i) => document.getElementById(i).maxLength, id), 40, id);
  assert.equal(await page.evaluate(() => document.getElementById('comment').maxLength), 33);
  await page.screenshot({ path: `${shots}/hit_text_instructions.png` });

  // --- the server: the same limit (characters, not bytes)
  const ws = new WebSocket(`${server.url.replace('http', 'ws')}ws`);
  const inbox = [];
  let wake = null;
  ws.on('message', (d) => { inbox.push(JSON.parse(d.toString())); if (wake) wake(); });
  await new Promise((r) => ws.once('open', r));
  const next = async (types) => {
    for (;;) {
      const i = inbox.findIndex((m) => types.includes(m.type));
      if (i >= 0) return inbox.splice(i, 1)[0];
      await new Promise((r) => { wake = r; setTimeout(r, 200); });
    }
  };
  ws.send(JSON.stringify({ type: 'hello', mode: 'pilot', assignment_id: 'hittext1' }));
  let state = await next(['state']);
  ws.send(JSON.stringify({ type: 'begin' }));
  state = await next(['state']);
  assert.equal(state.stage, 'tasks');
  ws.send(JSON.stringify({ type: 'say', turn: 1, input: { kind: 'text', text: 'é'.repeat(41) } }));
  const refused = await next(['agent', 'error']);
  assert.equal(refused.type, 'error', JSON.stringify(refused));
  assert.equal(refused.code, 'too_large');
  assert.match(refused.message, /at most 40 characters/);
  ws.send(JSON.stringify({ type: 'say', turn: 1, input: { kind: 'text', text: 'go to the kitchen'.padEnd(40, '!').replace(/!/g, 'é') } }));
  const taken = await next(['agent', 'error']);
  assert.equal(taken.type, 'agent', JSON.stringify(taken));
  ws.close();

  // --- /api/hit serves the file as the page reads it (the survey renders from it)
  const api = await (await fetch(`${server.url}api/hit`)).json();
  assert.equal(api.limits.max_input_chars, 40, '/api/hit serves the file');
  assert.equal(api.survey.items[1].text, 'The test robot understood me.');
} finally {
  await browser.close();
  await server.stop();
  rmSync(dir, { recursive: true, force: true });
}
console.log('hit text test passed');
