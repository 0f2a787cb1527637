// Opens the report of `sitstand reproduce` in headless Chromium (Debian's /usr/bin/chromium,
// driven by playwright-core; no browser is downloaded) and checks what a reader would see:
// the page renders without console errors, loads nothing from the network, every figure is
// there, the Fig. 5 scatter has one point per feasible movement, the sensitivity band of a
// sensitivity run in the output directory is drawn, and hovering / clicking a point shows and
// plays that movement. Screenshots go to the test's temporary folder.
//
// Run: ./scripts/test.sh (after the Rust tests), or `cargo build --release` then
// `cd tests/browser && npm ci && npm test`. SITSTAND_BIN and CHROMIUM override the paths.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { chromium } from 'playwright-core';

const here = path.dirname(fileURLToPath(import.meta.url));
const root = path.resolve(here, '..', '..');
const bin = process.env.SITSTAND_BIN || path.join(root, 'target', 'release', 'sitstand');
const browserPath = process.env.CHROMIUM || '/usr/bin/chromium';

const FIGURES = [
  'fig3a_seat_off_grid', 'fig3b_seat_off_sticks', 'fig4_kinematics',
  'fig5a_hjcf_vs_seat_off_hip', 'fig5b_hjcf_vs_hip_moment',
  'fig5c_extensor_force_vs_seat_off_hip', 'fig5d_hip_moment_vs_seat_off_hip',
  'fig6a_normal', 'fig6b_min_hjcf', 'fig6c_max_hjcf',
];

test('report.html renders, shows every figure and plays a clicked movement', async (t) => {
  assert.ok(fs.existsSync(bin), `no sitstand binary at ${bin}: run cargo build --release`);
  assert.ok(fs.existsSync(browserPath), `no Chromium at ${browserPath}: apt-get install chromium`);
  const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'sitstand-browser-'));
  const out = path.join(tmp, 'out');
  fs.mkdirSync(out);
  // A sensitivity run's per-movement spread in DIR (a short run: the band is what is checked),
  // then the study written over it: a study joins a sensitivity run of itself.
  const sens = spawnSync(bin, ['sensitivity', '--trials', '8', '--out', out], { encoding: 'utf8' });
  assert.equal(sens.status, 0, `sitstand sensitivity failed:\n${sens.stderr}`);
  const run = spawnSync(bin, ['reproduce', '--out', out], { encoding: 'utf8' });
  assert.equal(run.status, 0, `sitstand reproduce failed:\n${run.stderr}`);
  const summary = JSON.parse(fs.readFileSync(path.join(out, 'summary.json'), 'utf8'));
  // Columns by their header names: the CSV's schema is declared once, in the library.
  const uncertainty = path.join(out, 'movements_uncertainty.csv');
  const [header, ...lines] = fs.readFileSync(uncertainty, 'utf8').trim().split('\n');
  const col = Object.fromEntries(header.split(',').map((name, i) => [name, i]));
  for (const name of ['objective', 'peak_hjcf_p025_n_per_kg', 'peak_hjcf_p975_n_per_kg']) {
    assert.ok(name in col, `${name} is a column of ${uncertainty}`);
  }
  // The movements solvable with the nominal parameters, per objective (movements.csv).
  const [mHeader, ...mLines] = fs.readFileSync(path.join(out, 'movements.csv'), 'utf8').trim().split('\n');
  const mCol = Object.fromEntries(mHeader.split(',').map((name, i) => [name, i]));
  const nominal = new Set();
  for (const c of mLines.map((l) => l.split(','))) {
    for (const key of Object.keys(summary.objectives)) {
      if (c[mCol[`feasible_${key}`]] === 'true') nominal.add(`${key} ${c[mCol.hip_x_cm]} ${c[mCol.trunk_deg]}`);
    }
  }
  const bandRows = lines.map((l) => l.split(','))
    .filter((c) => c[col.peak_hjcf_p025_n_per_kg] !== '' && c[col.peak_hjcf_p975_n_per_kg] !== '');

  const context = await chromium.launchPersistentContext(path.join(tmp, 'profile'), {
    executablePath: browserPath,
    headless: true,
    viewport: { width: 1400, height: 1000 },
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
      '--disable-background-networking', '--disable-component-update', '--disable-sync'],
  });
  t.after(() => context.close());
  const requests = [];
  await context.route('**/*', (route) => {
    const url = route.request().url();
    if (url.startsWith('file:') || url.startsWith('data:')) return route.continue();
    requests.push(url);
    return route.abort();
  });
  const page = context.pages()[0] || await context.newPage();
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));

  await page.goto(pathToFileURL(path.join(out, 'report.html')).href, { waitUntil: 'load' });
  assert.match(await page.title(), /sitstand/);

  // Opens with the paper-vs-sitstand table.
  const firstSection = await page.locator('main > section').first().getAttribute('id');
  assert.equal(firstSection, 'comparison');
  assert.ok(await page.locator('#comparison-table tbody tr').count() >= 20);
  assert.match(await page.locator('#in-vivo').innerText(), /Bergmann/);
  assert.ok((await page.locator('#deviations').innerText()).length > 40, 'deviations rendered');
  assert.match(await page.locator('#provenance').innerText(), /Configuration digest/);

  // Every figure is present and drawn at a visible size.
  for (const id of FIGURES) {
    const svg = page.locator(`figure#${id} > svg`);
    assert.equal(await svg.count(), 1, `${id} present`);
    const box = await svg.boundingBox();
    assert.ok(box && box.width > 200 && box.height > 150, `${id} has a size: ${JSON.stringify(box)}`);
  }

  // One point per feasible movement and objective; the sensitivity band is drawn.
  for (const [key, o] of Object.entries(summary.objectives)) {
    const n = await page.locator(`#fig5a_hjcf_vs_seat_off_hip .pt[data-objective="${key}"]`).count();
    assert.equal(n, o.movements_feasible, `Fig. 5a points of ${key}`);
    // A whisker only for a movement with a nominal point (solvable with the nominal parameters):
    // the intervals of movements solvable in only some draws are counted, not drawn (issue 13).
    const band = page.locator(`#fig5a_hjcf_vs_seat_off_hip .band[data-objective="${key}"] line`);
    const withPoint = bandRows.filter((c) => c[col.objective] === key
      && nominal.has(`${key} ${c[col.hip_x_cm]} ${c[col.trunk_deg]}`));
    assert.ok(withPoint.length > 0, `movements with a point and an interval under ${key}`);
    assert.equal(await band.count(), withPoint.length, `band of ${key}`);
  }

  // Hover a point: its seat-off posture and values appear.
  // A point that nothing covers (the objectives' markers overlap): hit-test each point's centre.
  await page.locator('#fig5a_hjcf_vs_seat_off_hip').scrollIntoViewIfNeeded();
  const pick = await page.evaluate(() => {
    const pts = Array.from(document.querySelectorAll('#fig5a_hjcf_vs_seat_off_hip .pt'));
    for (let i = Math.floor(pts.length / 3); i < pts.length; i++) {
      const r = pts[i].getBoundingClientRect();
      const hit = document.elementFromPoint(r.left + r.width / 2, r.top + r.height / 2);
      if (hit === pts[i]) return { k: pts[i].getAttribute('data-k'), o: pts[i].getAttribute('data-objective') };
    }
    return null;
  });
  assert.ok(pick, 'some Fig. 5a point can be pointed at');
  const pt = page.locator(`#fig5a_hjcf_vs_seat_off_hip .pt[data-k="${pick.k}"][data-objective="${pick.o}"]`);
  const k = Number(pick.k);
  const m = await page.evaluate((k) => window.sitstandReport.data.movements.find((x) => x.k === k), k);
  await pt.hover();
  await page.locator('#hover-card').waitFor({ state: 'visible' });
  assert.equal(await page.locator('#hover-card').getAttribute('data-k'), String(k));
  const hoverTitle = await page.locator('#hover-title').innerText();
  assert.ok(hoverTitle.includes(`Hip ${m.x} cm behind the ankle, trunk ${m.trunk}°`), hoverTitle);
  assert.match(await page.locator('#hover-values').innerText(), new RegExp(`${m.peaks[0][0].toFixed(1)} N/kg`));
  assert.equal(await page.locator('#hover-stick .stick').count(), 1);
  // The script's stick figure puts the hip where the posture says (0.513 m high, x cm behind).
  const hip = await page.evaluate((q) => window.sitstandReport.stick(q).hip, m.q);
  assert.ok(Math.abs(hip[0] + m.x / 100) < 2e-3 && Math.abs(hip[1] - 0.513) < 2e-3, `hip at ${hip}`);
  assert.ok(await page.locator(`.pt.hl[data-k="${k}"]`).count() >= 4, 'the movement is marked in every Fig. 5 panel');

  // Click it: the player shows that movement and plays it to the end with its force curves.
  await pt.click();
  const player = page.locator('#player');
  await player.waitFor({ state: 'visible' });
  assert.equal(await player.getAttribute('data-k'), String(k));
  assert.ok((await page.locator('#player-title').innerText()).includes(`Hip ${m.x} cm`));
  assert.ok(await page.locator('#player-curves path.curve').count() >= 3, 'force curves drawn');
  const last = String((await page.evaluate(() => window.sitstandReport.data.times_s.length)) - 1);
  await page.waitForFunction((last) => document.getElementById('player').getAttribute('data-frame') === last, last, { timeout: 10000 });
  assert.match(await page.locator('#player-time').innerText(), /t = 1\.55 s/);

  const shot = path.join(tmp, 'report.png');
  await page.screenshot({ path: shot });
  const full = path.join(tmp, 'report-full.png');
  await page.screenshot({ path: full, fullPage: true });
  for (const f of [shot, full]) {
    const bytes = fs.readFileSync(f);
    assert.equal(bytes.subarray(1, 4).toString(), 'PNG');
    assert.ok(bytes.length > 20000, `${f} has content`);
  }
  console.log(`screenshots: ${shot} ${full}`);

  assert.deepEqual(errors, [], 'no console errors');
  assert.deepEqual(requests, [], 'nothing loaded from the network');
});
