// End-to-end tests of the officer's parts of the page (issue 14, item 5): the criteria card
// at the top of the results with every row and a failing verdict for a loading that fails,
// the roll banner that does not read like a pass then, a weight shifted across as the
// heeling cause, the GZ chart of the criteria with the weather criterion's areas and marks,
// and a hull from its dimensions. Debian's Chromium through playwright-core, the page of
// www/ on loopback (the set-up of page.test.mjs).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import fs from 'node:fs';
import { fileURLToPath } from 'node:url';
import { serve } from './serve.mjs';
import { launchChromium, loadModule } from './harness.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const www = path.resolve(process.env.HEELWAVE_WWW || path.resolve(here, '../../www'));
const shots = path.join(here, 'screenshots');
let server, browser, hw;

before(async () => {
  hw = await loadModule(path.join(www, 'pkg'));
  fs.mkdirSync(shots, { recursive: true });
  server = await serve(www);
  browser = await launchChromium();
});

after(async () => {
  await browser?.close();
  await server?.close();
});

async function openPage({ viewport = { width: 1366, height: 900 }, scale = 1 } = {}) {
  const context = await browser.newContext({ viewport, deviceScaleFactor: scale });
  const page = await context.newPage();
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(server.url);
  const done = async () => {
    assert.deepEqual(errors, [], 'no console errors');
    await context.close();
  };
  return { page, done };
}

async function waitStatus(page, prefix, timeout = 90000) {
  await page.waitForFunction((p) => document.getElementById('status').textContent.startsWith(p), prefix, { timeout });
}

const verdictSeq = (page) => page.evaluate(() => Number(document.getElementById('criteria-card').dataset.seq || 0));

/** Wait for a criteria verdict newer than number `after` (not "Checking…", not a stale one). */
async function waitVerdict(page, after = 0, timeout = 90000) {
  await page.waitForFunction((after) => {
    const v = document.getElementById('criteria-verdict');
    return Number(document.getElementById('criteria-card').dataset.seq || 0) > after
      && /^(PASSES|DOES NOT PASS)/.test(v.textContent) && !/before the last change/.test(v.textContent);
  }, after, { timeout });
  return page.textContent('#criteria-verdict');
}

function scenarioOf(url) {
  return JSON.parse(new URLSearchParams(new URL(url).hash.slice(1)).get('s'));
}

/** The core's own verdict on a scenario, for the page to be checked against. */
function coreCriteria(s) {
  return hw.criteria(s, { time_domain: false });
}

test('the criteria card is at the top of the results; a raised KG fails, and the roll banner does not read as a pass', { timeout: 180000 }, async () => {
  const { page, done } = await openPage();
  await waitStatus(page, 'Simulation done');
  const first = await page.evaluate(() => document.querySelector('.outputs').firstElementChild.id);
  assert.equal(first, 'criteria-card', 'the criteria card comes first in the results');
  let verdict = await waitVerdict(page);
  const rows0 = await page.$$eval('#criteria-rows tr:not(.group)', (trs) => trs.map((tr) => [...tr.children].map((c) => c.textContent)));
  assert.ok(rows0.length >= 6, `${rows0.length} rows`);
  for (const r of rows0) assert.equal(r.length, 8, 'rule, clause, quantity, value, required, unit, margin, pass');
  assert.ok(rows0.some((r) => /2\.2/.test(r[1])), 'the general criteria of IS Code 2.2');
  // The page's rows are the core's for the same scenario.
  const s0 = scenarioOf(page.url());
  const c0 = coreCriteria(s0);
  assert.equal(rows0.length, c0.rows.length);
  assert.equal(/^PASSES/.test(verdict), c0.all_pass, verdict);

  // KG raised far enough to fail the general criteria (GM and the areas shrink).
  const seq = await verdictSeq(page);
  await page.fill('#kg', '9.2');
  verdict = await waitVerdict(page, seq);
  assert.match(verdict, /^DOES NOT PASS — FAILS \d+ of \d+/, verdict);
  const c1 = coreCriteria(scenarioOf(page.url()));
  assert.equal(c1.all_pass, false, 'the core fails this loading too');
  const failed = await page.$$eval('#criteria-rows tr.fail', (trs) => trs.length);
  const altPasses = (r) => r.alternative && c1.rows.some((o) => o.alternative === r.alternative && o.pass);
  assert.equal(failed, c1.rows.filter((r) => !r.pass && !altPasses(r)).length, 'every failing row is marked');
  assert.equal(await page.getAttribute('#criteria-verdict', 'class'), 'verdict-line fail');

  await page.click('#run-simulate');
  await waitStatus(page, 'Simulation done');
  await page.waitForFunction(() => !document.getElementById('capsize-banner').classList.contains('neutral'), null, { timeout: 30000 });
  const banner = await page.evaluate(() => ({ cls: document.getElementById('capsize-banner').className, text: document.getElementById('capsize-banner').textContent }));
  assert.notEqual(banner.cls, 'banner good', banner.text);
  assert.doesNotMatch(banner.text, /safe/i);
  assert.match(banner.text, /largest roll/i);
  assert.match(banner.text, /deck-edge|downflooding|40°|vanishing/, 'the roll is placed against the angles that matter');
  await page.screenshot({ path: path.join(shots, 'officer-kg-fails-1366x900.png') });
  await done();
});

test('a weight shifted across is the heeling cause: only its fields, its lever w·d/Δ, the link carries it', { timeout: 180000 }, async () => {
  const { page, done } = await openPage();
  await waitStatus(page, 'Simulation done');
  await page.selectOption('#moment-by', 'weight_shift');
  assert.equal(await page.isVisible('#heeling-cause-weight-t'), true);
  assert.equal(await page.isVisible('#heeling-cause-transverse-m'), true);
  assert.equal(await page.isVisible('#heeling-cause-outreach-m'), false, 'a crane field is not shown');
  assert.equal(await page.isVisible('#moment-value'), false, 'nor the lever box');
  await page.fill('#heeling-cause-weight-t', '100');
  await page.fill('#heeling-cause-transverse-m', '8');
  await page.waitForFunction(() => /100 t moved 8 m across/.test(document.getElementById('moment-info').textContent), null, { timeout: 60000 });
  const s = scenarioOf(page.url());
  assert.deepEqual(s.heeling.cause, { kind: 'weight_shift', weight_t: 100, transverse_m: 8 });
  const he = hw.heeling(s);
  const disp = hw.hydrostatics(s).displacement_t;
  assert.ok(Math.abs(he.lever_m - (100 * 8) / disp) < 1e-6, `lever ${he.lever_m} against w·d/Δ ${(100 * 8) / disp}`);
  await page.click('#run-simulate');
  await waitStatus(page, 'Simulation done');
  await page.click('#criteria-more summary');
  await page.waitForFunction(() => /cause-lever/.test(document.getElementById('chart-criteria-gz').dataset.marks || ''), null, { timeout: 60000 });
  const m1 = await page.textContent('#moment-cause');
  assert.match(m1, /^Heeling moment: /);
  const lever1 = Number(await page.evaluate(() => document.getElementById('moment-info').textContent.match(/lever ([\d.]+) m/)[1]));
  // Twice the weight: twice the moment.
  await page.fill('#heeling-cause-weight-t', '200');
  await page.waitForFunction((l) => {
    const m = document.getElementById('moment-info').textContent.match(/lever ([\d.]+) m/);
    return m && Math.abs(Number(m[1]) - 2 * l) < 0.002;
  }, lever1, { timeout: 60000 });
  // The link brings the cause back.
  await page.reload();
  await waitStatus(page, 'Simulation done');
  assert.equal(await page.inputValue('#moment-by'), 'weight_shift');
  assert.equal(await page.inputValue('#heeling-cause-weight-t'), '200');
  await done();
});

test('the GZ chart of the criteria shows areas a and b, φ0, φ1, φ2, 30° and 40°', { timeout: 180000 }, async () => {
  const { page, done } = await openPage();
  await waitStatus(page, 'Simulation done');
  await waitVerdict(page);
  const seq = await verdictSeq(page);
  await page.fill('#criteria-windage-area-m2', '1800');
  await page.fill('#criteria-windage-height-m', '7');
  await page.fill('#criteria-downflooding-angle-deg', '45');
  await waitVerdict(page, seq);
  const rows = await page.$$eval('#criteria-rows tr:not(.group)', (trs) => trs.map((tr) => tr.children[1].textContent));
  assert.ok(rows.some((c) => /^2\.3/.test(c)), `a weather criterion row: ${rows.join(', ')}`);
  await page.click('#criteria-more summary');
  await page.waitForFunction(() => /area-a/.test(document.getElementById('chart-criteria-gz').dataset.marks || ''), null, { timeout: 10000 });
  const marks = (await page.getAttribute('#chart-criteria-gz', 'data-marks')).split(' ');
  for (const m of ['area-a', 'area-b', 'lw1', 'lw2', 'phi0', 'phi1', 'phi2', '30', '40', 'phif']) assert.ok(marks.includes(m), `mark ${m} in ${marks}`);
  const label = await page.getAttribute('#chart-criteria-gz', 'aria-label');
  const c = coreCriteria(scenarioOf(page.url()));
  assert.match(label, new RegExp(`area a ${c.weather.area_a_m_rad.toFixed(4)}`));
  const s = scenarioOf(page.url());
  assert.equal(s.criteria.windage_area_m2, 1800);
  assert.equal(s.criteria.downflooding_angle_deg, 45);
  await page.locator('#criteria-card').screenshot({ path: path.join(shots, 'officer-criteria-card.png') });
  await done();
});

test('the weather criterion in the time domain: offered with the windage, runs the gust, the core\'s numbers; cleared when the loading changes', { timeout: 240000 }, async () => {
  for (const [name, viewport] of [['desktop', { width: 1366, height: 900 }], ['phone', { width: 390, height: 844 }]]) {
    const { page, done } = await openPage({ viewport });
    await waitStatus(page, 'Simulation done');
    await waitVerdict(page);
    assert.equal(await page.isVisible('#weather-td'), false, 'not offered without the windage');
    const seq = await verdictSeq(page);
    await page.fill('#criteria-windage-area-m2', '1800');
    await page.fill('#criteria-windage-height-m', '7');
    await waitVerdict(page, seq);
    await page.waitForSelector('#weather-td', { state: 'visible', timeout: 10000 });
    await page.click('#run-weather-td');
    await page.waitForFunction(() => /^(Done|Could not|Cancelled)/.test(document.getElementById('weather-td-status').textContent), null, { timeout: 180000 });
    assert.match(await page.textContent('#weather-td-status'), /^Done in/);
    const core = hw.criteria(scenarioOf(page.url()), { time_domain: true }).weather_time_domain;
    const boxes = await page.$$eval('#weather-td-numbers > div', (ds) => ds.map((d) => [d.querySelector('dt').textContent, d.querySelector('dd').textContent]));
    const box = (label) => boxes.find(([l]) => l.startsWith(label))?.[1] ?? '';
    assert.ok(box('Energy balance').startsWith(core.area_balance_angle_deg.toFixed(1)), `${box('Energy balance')} vs ${core.area_balance_angle_deg}`);
    const sw = core.still_water;
    assert.ok(box('First swing after the gust, in still water').startsWith(sw.capsized ? 'capsizes' : sw.dynamic_angle_deg.toFixed(1)), JSON.stringify(boxes));
    assert.ok(box('Largest roll after the gust, in still water').startsWith(sw.max_roll_deg.toFixed(1)));
    // The default case has the paper's wave: the gust also runs in it.
    const wv = core.wave;
    assert.ok(wv, 'the default case has a wave');
    assert.ok(box('First swing after the gust, in the wave').startsWith(wv.capsized ? 'capsizes' : wv.dynamic_angle_deg.toFixed(1)), JSON.stringify(boxes));
    const notes = await page.textContent('#weather-td-notes');
    assert.match(notes, /In still water/);
    assert.match(notes, /In the wave/);
    await page.locator('#weather-td').screenshot({ path: path.join(shots, `officer-weather-td-${name}.png`) });
    // Another loading: the answer of the old one goes.
    const seq2 = await verdictSeq(page);
    await page.fill('#criteria-windage-area-m2', '2400');
    await waitVerdict(page, seq2);
    assert.equal(await page.$$eval('#weather-td-numbers > div', (ds) => ds.length), 0);
    await done();
  }
});

test('a hull from its dimensions runs', { timeout: 240000 }, async () => {
  const { page, done } = await openPage();
  await waitStatus(page, 'Simulation done');
  await page.selectOption('#hull', 'dimensions');
  assert.equal(await page.isVisible('#hull-spec-lpp-m'), true);
  await page.selectOption('#hull-spec-form', 'parametric');
  for (const [id, v] of [['lpp-m', '100'], ['beam-m', '16'], ['draft-m', '6'], ['depth-m', '9'], ['block-coefficient', '0.6'], ['midship-coefficient', '0.95']]) {
    await page.fill(`#hull-spec-${id}`, v);
  }
  await page.selectOption('#hydro', 'none');
  await page.fill('#duration', '30');
  await page.waitForFunction(() => /^Ready/.test(document.getElementById('status').textContent), null, { timeout: 120000 });
  const s = scenarioOf(page.url());
  assert.equal(s.hull, 'dimensions');
  assert.equal(s.hull_spec.lpp_m, 100);
  const disp = Number((await page.textContent('#hydro-table')).match(/Displacement[^\d]*([\d,]+)/)[1].replace(/,/g, ''));
  assert.ok(disp > 5000 && disp < 7000, `displacement ${disp} t of a 100 × 16 × 6 m hull of CB 0.6 (≈ 5904 t)`);
  await page.click('#run-simulate');
  await waitStatus(page, 'Simulation done', 180000);
  await waitVerdict(page);
  await done();
});
