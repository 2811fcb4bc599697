// `gda report` in real headless Chromium: the page opens from disk with no
// network, its plots and photos render, and its numbers (dialogs, success,
// questions per phase and task) equal those this test computes from the store
// with sqlite3.
import { chromium } from 'playwright-core';
import { mkdirSync, mkdtempSync, rmSync } from 'node:fs';
import { execFileSync } from 'node:child_process';
import { tmpdir } from 'node:os';
import { join, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import assert from 'node:assert/strict';
import { chromiumArgs } from './server.mjs';

const [gda, shots] = process.argv.slice(2);
mkdirSync(shots, { recursive: true });
const study = join(dirname(fileURLToPath(import.meta.url)), '..', 'fixtures', 'study');
const tmp = mkdtempSync(join(tmpdir(), 'gda-report-'));
const data = join(tmp, 'store');
const out = join(tmp, 'report');
const db = join(data, 'gda.sqlite3');
const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: chromiumArgs });
try {
  execFileSync(gda, ['import-study', join(study, 'icra2019/fold0/train'), '--phase', 'f0', '--data-dir', data], { stdio: 'ignore' });
  execFileSync(gda, ['import-study', join(study, 'v2/fold2/train'), '--phase', 'v2', '--data-dir', data], { stdio: 'ignore' });
  execFileSync(gda, ['report', '--data-dir', data, '--out', out], { stdio: 'ignore' });

  // The figures from the store: task and chosen per dialog, compared here.
  const rows = execFileSync('sqlite3', ['-json', db,
    "SELECT a.phase, a.condition, d.task, d.chosen, d.status, " +
    "(SELECT json_group_array(json_extract(t.output, '$.question.kind')) FROM turns t WHERE t.dialog = d.id AND t.turn > 0) AS kinds " +
    "FROM dialogs d JOIN assignments a ON a.id = d.assignment"]).toString();
  const clean = (o) => Object.fromEntries(Object.entries(o).filter(([, v]) => v !== null).sort());
  const expected = {};
  for (const r of JSON.parse(rows)) {
    const task = clean(JSON.parse(r.task));
    const chosen = r.chosen === null ? null : clean(JSON.parse(r.chosen));
    const right = chosen !== null && JSON.stringify(chosen) === JSON.stringify(task);
    const questions = JSON.parse(r.kinds).filter((k) => k && !['concept_show', 'concept_yes_no', 'done'].includes(k)).length;
    for (const key of [task.action, 'all']) {
      const id = `${r.phase}/${r.condition}/${key}`;
      const e = (expected[id] ??= { dialogs: 0, acted: 0, ok: 0, questions: 0 });
      e.dialogs++;
      if (chosen !== null) e.acted++;
      if (right) { e.ok++; e.questions += questions; }
    }
  }
  assert.ok(Object.keys(expected).length >= 4, 'the fixture store has dialogs');

  const page = await browser.newPage({ viewport: { width: 1400, height: 1000 } });
  const fetched = [];
  page.on('request', (req) => { if (!req.url().startsWith('file://')) fetched.push(req.url()); });
  await page.goto('file://' + join(out, 'index.html'));
  await page.waitForSelector('#conditions');
  assert.deepEqual(fetched, [], 'the report fetches nothing from the network');
  assert.ok(await page.locator('svg.plot').count() >= 2, 'plots render');
  const photo = page.locator('#worker-table figure.obj img').first();
  if (await photo.count()) {
    assert.ok(await photo.evaluate((img) => img.complete && img.naturalWidth > 0), 'object photos load from disk');
  }
  const cell = async (k) => {
    const loc = page.locator(`[data-k="${k}"]`);
    return (await loc.count()) ? (await loc.first().textContent()).trim() : null;
  };
  let checked = 0;
  for (const [id, e] of Object.entries(expected)) {
    assert.equal(Number(await cell(`${id}/dialogs`)), e.dialogs, `${id} dialogs`);
    if (e.acted) {
      const shown = parseFloat(await cell(`${id}/success`));
      assert.equal(shown.toFixed(3), (e.ok / e.acted).toFixed(3), `${id} success`);
      checked++;
    }
    if (e.ok) assert.equal(parseFloat(await cell(`${id}/questions`)).toFixed(2), (e.questions / e.ok).toFixed(2), `${id} questions`);
  }
  assert.ok(checked >= 3, 'success cells were compared');
  await page.screenshot({ path: `${shots}/report.png`, fullPage: false });
  console.log(`ok: ${checked} success cells equal the store's`);
} finally {
  await browser.close();
  rmSync(tmp, { recursive: true, force: true });
}
