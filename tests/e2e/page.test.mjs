// End-to-end test of the heelwave page: Debian's Chromium (playwright-core, no browser
// download) against www/ served on loopback. The numbers the page shows are checked against
// the same cases computed through the wasm module in Node. Saves screenshots in
// tests/e2e/screenshots/ (gitignored) for a person to look at.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import fs from 'node:fs';
import { fileURLToPath } from 'node:url';
import { serve } from './serve.mjs';
import { launchChromium, loadModule } from './harness.mjs';
import { everyFieldCases } from '../js/core.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
// HEELWAVE_WWW: another copy of the page (e.g. an older one, to see a test fail on it).
const www = path.resolve(process.env.HEELWAVE_WWW || path.resolve(here, '../../www'));
const shots = path.join(here, 'screenshots');
const CHARTS = ['chart-roll', 'chart-motions', 'chart-sweep', 'chart-gz', 'chart-profile'];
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

/** A fresh page (own context: own localStorage) that records errors and foreign requests. */
async function openPage({ viewport = { width: 1280, height: 900 }, url = server.url, scale = 1 } = {}) {
  const context = await browser.newContext({ viewport, deviceScaleFactor: scale });
  const page = await context.newPage();
  const errors = [];
  const foreign = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  const own = new URL(url).origin;
  page.on('request', (r) => { if (!r.url().startsWith(own) && !r.url().startsWith('blob:')) foreign.push(r.url()); });
  page.on('dialog', (d) => { errors.push(`dialog: ${d.message()}`); d.dismiss(); });
  await page.goto(url);
  const done = async () => {
    assert.deepEqual(errors, [], 'no console errors');
    assert.deepEqual(foreign, [], 'no requests beyond the page\'s own files');
    await context.close();
  };
  return { page, errors, done };
}

const status = (page) => page.textContent('#status');

async function waitStatus(page, prefix, timeout = 60000) {
  await page.waitForFunction((p) => document.getElementById('status').textContent.startsWith(p), prefix, { timeout });
  return status(page);
}

async function nonBlankPixels(page, id) {
  return page.evaluate((id) => {
    const c = document.getElementById(id);
    if (!c.width || !c.height) return 0;
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i] < 200 || d[i + 1] < 200 || d[i + 2] < 200) n++;
    return n;
  }, id);
}

/** The number in a result box whose label starts with `label`. */
async function boxNumber(page, list, label) {
  return page.evaluate(([list, label]) => {
    for (const div of document.querySelectorAll(`#${list} div`)) {
      if (div.querySelector('dt').textContent.startsWith(label)) {
        return Number(div.querySelector('dd').firstChild.textContent.replace(/,/g, ''));
      }
    }
    return NaN;
  }, [list, label]);
}

/** The scenario the page keeps in its URL. */
function scenarioOf(url) {
  const hash = new URL(url).hash.slice(1);
  return JSON.parse(new URLSearchParams(hash).get('s'));
}

/** The short following-sea case of the issue, entered through the form. */
async function enterFollowingCase(page) {
  await page.check('input[name="sea"][value="wave"]');
  await page.selectOption('#wave-by', 'omega');
  await page.fill('#wave-value', '0.6283');
  await page.selectOption('#height-by', 'steepness');
  await page.fill('#height-value', '0.025');
  await page.check('input[name="heading"][value="0"]');
  await page.fill('#speed-ms', '7.8');
  await page.fill('#duration', '40');
  await page.selectOption('#hydro', 'none');
  await page.fill('#sweep-from', '0');
  await page.fill('#sweep-to', '1');
  await page.fill('#sweep-step', '0.25');
}

const FOLLOWING = {
  hydrodynamics: 'none', speed_m_s: 7.8, duration_s: 40,
  wave: { omega_rad_s: 0.6283, steepness: 0.025, height_m: null, heading_deg: 0 },
};

test('the page loads the DTMB 5415 case, runs it and draws every chart', { timeout: 90000 }, async () => {
  const { page, done } = await openPage();
  await waitStatus(page, 'Simulation done');
  const text = await page.textContent('#hydro-table');
  const gm = Number(/GMt\s*([\d.]+)/.exec(text)[1]);
  assert.ok(gm > 1.92 && gm < 1.95, `GMt shown ${gm}`);
  const heel = await page.textContent('#heeling-table');
  const lever = Number(/Heeling lever \(sized for a 30° dynamic angle\)\s*([\d.]+)/.exec(heel)[1]);
  assert.ok(Math.abs(lever - 0.5) < 0.025, `lever shown ${lever}`);
  // The paper's loading is shown as the hull's own values.
  assert.equal(await page.inputValue('#displacement'), '8635');
  assert.equal(await page.inputValue('#kg'), '7.555');
  assert.equal(await page.inputValue('#kxx'), '6.932');
  assert.equal(await page.inputValue('#wave-value'), '0.6283');
  assert.equal(await page.inputValue('#height-value'), '0.02');
  assert.equal(await page.inputValue('#hydro'), 'strip');
  // Same case through the wasm module in Node.
  const expected = hw.simulate({ ...scenarioOf(page.url()) });
  const shown = await boxNumber(page, 'sim-numbers', 'Dynamic angle');
  assert.ok(Math.abs(shown - expected.dynamic_angle_deg) < 0.051, `dynamic angle ${shown} vs ${expected.dynamic_angle_deg}`);
  await page.check('#show-motions');
  for (const id of CHARTS) assert.ok(await nonBlankPixels(page, id) > 3000, `${id} is drawn`);
  await page.screenshot({ path: path.join(shots, 'default-desktop.png'), fullPage: true });
  await done();
});

test('start-up: the statics and the first run go side by side to the two workers started early; both match the core; the criteria come after the first result', { timeout: 90000 }, async () => {
  const { page, done } = await openPage();
  await waitStatus(page, 'Simulation done');
  await page.waitForSelector('#criteria-rows tr');
  await page.waitForFunction(() => performance.getEntriesByName('hw:sim-charts-drawn').length > 0);
  // The page's User Timing measures (engine.js): one span per worker job, on the page's clock.
  const t = await page.evaluate(() => Object.fromEntries(performance.getEntries()
    .filter((e) => e.name.startsWith('hw:'))
    .map((e) => [e.name.slice(3), [e.startTime, e.startTime + e.duration]])));
  for (const k of ['module-compiled', 'statics statics sent', 'run autoSimulate sent', 'statics script', 'run script', 'statics init', 'run init', 'statics statics', 'run autoSimulate', 'first-result', 'statics criteria sent', 'statics criteria']) {
    assert.ok(t[k], `measure hw:${k} (${Object.keys(t).join(', ')})`);
  }
  // boot.js made both workers while the module was still compiling; they instantiate it once it is.
  assert.ok(t['statics script'][0] < t['module-compiled'][0] && t['run script'][0] < t['module-compiled'][0], 'workers made before the compile ended');
  for (const w of ['statics', 'run']) assert.ok(t[`${w} init`][0] >= t[`${w} script`][1], `${w}: the core instantiated once the script has loaded`);
  // The first run is one job (estimate, then the run): no estimate of its own before it.
  assert.equal(t['run estimate'], undefined);
  assert.equal(t['run simulate'], undefined, 'the first run is the estimate-and-run job');
  // Side by side: both jobs were sent at once, each before the other's answer (when each
  // worker starts it depends on its own start-up).
  assert.ok(t['run autoSimulate sent'][0] < t['statics statics'][1], `run sent ${t['run autoSimulate sent']}, statics ${t['statics statics']}`);
  assert.ok(t['statics statics sent'][0] < t['run autoSimulate'][1], `statics sent ${t['statics statics sent']}, run ${t['run autoSimulate']}`);
  // The criteria wait for the first result.
  assert.ok(t['statics criteria sent'][0] >= t['first-result'][0], `criteria sent ${t['statics criteria sent'][0]}, first result ${t['first-result'][0]}`);
  // What they show is what the core computes for the case in the address.
  const s = scenarioOf(page.url());
  const hydro = hw.hydrostatics(s);
  const text = await page.textContent('#hydro-table');
  const gm = Number(/GMt\s*([\d.]+)/.exec(text)[1]);
  assert.ok(Math.abs(gm - hydro.gmt_m) < 0.0051, `GMt shown ${gm} vs ${hydro.gmt_m}`);
  const expected = hw.simulate(s);
  for (const [label, key] of [['Dynamic angle', 'dynamic_angle_deg'], ['Largest roll', 'max_roll_deg'], ['Static angle', 'static_angle_deg']]) {
    const shown = await boxNumber(page, 'sim-numbers', label);
    assert.ok(Math.abs(shown - expected[key]) < 0.051, `${label} ${shown} vs ${expected[key]}`);
  }
  for (const id of ['chart-roll', 'chart-gz', 'chart-profile']) assert.ok(await nonBlankPixels(page, id) > 3000, `${id} is drawn`);
  await done();
});

test('following sea: simulate and sweep show the numbers the core computes', { timeout: 120000 }, async () => {
  const { page, done } = await openPage();
  await waitStatus(page, 'Simulation done');
  await enterFollowingCase(page);
  await page.check('#show-motions');
  await page.click('#run-simulate');
  await waitStatus(page, 'Simulation done');
  const s = scenarioOf(page.url());
  assert.equal(s.speed_m_s, 7.8);
  assert.deepEqual(s.wave, FOLLOWING.wave);
  assert.equal(s.duration_s, 40);
  assert.equal(s.hydrodynamics, 'none');
  const expected = hw.simulate(s);
  const shown = {
    dyn: await boxNumber(page, 'sim-numbers', 'Dynamic angle'),
    stat: await boxNumber(page, 'sim-numbers', 'Static angle'),
    max: await boxNumber(page, 'sim-numbers', 'Largest roll'),
    mean: await boxNumber(page, 'sim-numbers', 'Mean roll'),
  };
  assert.ok(Math.abs(shown.dyn - expected.dynamic_angle_deg) < 0.051, `dynamic ${shown.dyn} vs ${expected.dynamic_angle_deg}`);
  assert.ok(Math.abs(shown.stat - expected.static_angle_deg) < 0.051, `static ${shown.stat}`);
  assert.ok(Math.abs(shown.max - expected.max_roll_deg) < 0.051, `max ${shown.max}`);
  assert.ok(Math.abs(shown.mean - expected.mean_roll_deg) < 0.051, `mean ${shown.mean}`);
  assert.ok(expected.dynamic_angle_deg > 20 && expected.dynamic_angle_deg < 40);
  assert.match(await page.textContent('#capsize-banner'), /No capsize/);

  await page.click('#run-sweep');
  const st = await waitStatus(page, 'Sweep done');
  assert.match(st, /5 crest positions/);
  const ref = hw.sweepPositions(s, [0, 0.25, 0.5, 0.75, 1], false);
  const largest = Math.max(...ref.dynamic_angle_deg);
  const shownLargest = await boxNumber(page, 'sweep-numbers', 'Largest dynamic angle');
  assert.ok(Math.abs(shownLargest - largest) < 0.051, `sweep largest ${shownLargest} vs ${largest}`);
  assert.ok(largest > 30 && largest < 40, `largest dynamic angle ${largest}`);
  assert.match(await page.textContent('#runs'), /following 7\.8 m\/s H=λ\/40/);
  for (const id of CHARTS) assert.ok(await nonBlankPixels(page, id) > 3000, `${id} is drawn`);
  await page.screenshot({ path: path.join(shots, 'following-sea-desktop.png'), fullPage: true });
  await page.evaluate(() => window.scrollTo(0, 0));
  await page.screenshot({ path: path.join(shots, 'following-sea-desktop-top.png') });
  for (const id of ['fig-roll', 'fig-motions', 'fig-sweep', 'fig-gz', 'fig-profile', 'results']) {
    await page.locator(`#${id}`).screenshot({ path: path.join(shots, `${id}.png`) });
  }
  // Downloads: CSV, JSON and a PNG of a chart.
  const [csv] = await Promise.all([page.waitForEvent('download'), page.click('#dl-csv')]);
  const csvText = fs.readFileSync(await csv.path(), 'utf8');
  assert.match(csvText.split('\n')[0], /^t_s,.*roll_deg/);
  const [json] = await Promise.all([page.waitForEvent('download'), page.click('#dl-json')]);
  const doc = JSON.parse(fs.readFileSync(await json.path(), 'utf8'));
  assert.ok(Math.abs(doc.simulation.result.dynamic_angle_deg - expected.dynamic_angle_deg) < 1e-9);
  const [png] = await Promise.all([page.waitForEvent('download'), page.click('button.png[data-canvas="chart-sweep"]')]);
  const bytes = fs.readFileSync(await png.path());
  assert.equal(bytes.subarray(1, 4).toString(), 'PNG');
  await done();
});

test('new user: following sea at 7.8 m/s, default sweep, shows angles above 30° quickly', { timeout: 120000 }, async () => {
  const { page, done } = await openPage();
  await waitStatus(page, 'Simulation done');
  await page.check('input[name="heading"][value="0"]');
  await page.fill('#speed-ms', '7.8');
  assert.equal(await page.inputValue('#speed-kn'), '15.162');
  await page.click('#run-sweep');
  const st = await waitStatus(page, 'Sweep done');
  const m = /(\d+) crest positions in ([\d.]+) s on (\d+) worker/.exec(st);
  assert.ok(m, st);
  assert.equal(Number(m[1]), 21);
  console.log(`# 21-position sweep in Chromium: ${m[2]} s on ${m[3]} workers (${st})`);
  // The time is reported, not asserted (timings belong to benchmarks: BENCHMARKS.md).
  const largest = await boxNumber(page, 'sweep-numbers', 'Largest dynamic angle');
  assert.ok(largest > 30, `largest dynamic angle ${largest}`);
  assert.match(await page.textContent('#sweep-numbers'), /Positions above 30\.0°\s*([1-9]\d*) of 21/);
  await page.locator('#fig-sweep').screenshot({ path: path.join(shots, 'new-user-sweep.png') });
  await done();
});

test('a bad value shows its message next to the field', { timeout: 60000 }, async () => {
  const { page, done } = await openPage();
  await waitStatus(page, 'Simulation done');
  await page.fill('#height-value', '0.2');
  await page.waitForFunction(() => /breaking limit/.test(document.getElementById('height-value-msg').textContent));
  const msg = await page.textContent('#height-value-msg');
  // In the page's words, with the limit and the fix; the core's own message as its tooltip.
  assert.match(msg, /^This wave would break: H\/λ = 0\.200 is steeper than the breaking limit 1\/7 \(0\.143\)\. Enter a lower steepness/);
  assert.match(await page.getAttribute('#height-value-msg', 'title'), /scenario field `wave\.steepness` = 0\.2: .*breaking limit/);
  assert.equal(await page.getAttribute('#height-value', 'aria-invalid'), 'true');
  await page.click('#run-simulate');
  await page.waitForFunction(() => document.getElementById('status').classList.contains('error'));
  assert.match(await page.textContent('#height-value-msg'), /breaking limit/);
  // A displacement too light for the hull to float: said next to the displacement typed,
  // with the fix.
  await page.fill('#height-value', '0.02');
  await page.fill('#displacement', '100');
  await page.waitForFunction(() => /^Too light: DTMB 5415 cannot float at 100 t/.test(document.getElementById('displacement-msg').textContent), null, { timeout: 30000 });
  assert.match(await page.textContent('#displacement-msg'), /Enter a larger displacement, or clear the box/);
  await page.fill('#displacement', '1e9');
  assert.match(await page.textContent('#displacement-msg'), /^must be above 0 and at most 10,000,000 t: change it, or clear the box/);
  await page.fill('#displacement', '');
  await page.fill('#height-value', '0.2');
  // Not a number: the page's own message.
  await page.fill('#kg', 'abc');
  await page.waitForFunction(() => /not a number/.test(document.getElementById('kg-msg').textContent));
  await page.locator('#fs-sea').screenshot({ path: path.join(shots, 'bad-steepness.png') });
  await page.fill('#kg', '');
  await page.fill('#height-value', '0.02');
  await page.waitForFunction(() => document.getElementById('height-value-msg').textContent === '');
  // A hydrodynamics choice the core cannot build yet says why, next to the select.
  await page.selectOption('#hydro', 'strip');
  await page.click('#run-simulate');
  await page.waitForFunction(() => !document.getElementById('run-simulate').disabled
    && (document.getElementById('hydro-msg').textContent !== '' || document.getElementById('status').textContent.startsWith('Simulation done')), null, { timeout: 60000 });
  const hydroMsg = await page.textContent('#hydro-msg');
  if (hydroMsg) assert.match(hydroMsg, /hydrodynamics/);
  await page.locator('#fs-run').screenshot({ path: path.join(shots, 'hydrodynamics-choice.png') });
  await done();
});

test('a copied link restores the case in a new page; a crafted link cannot inject markup', { timeout: 90000 }, async () => {
  const a = await openPage();
  await waitStatus(a.page, 'Simulation done');
  await enterFollowingCase(a.page);
  await a.page.selectOption('#wave-by', 'period');
  await a.page.fill('#wave-value', '9.5');
  await a.page.fill('#crest', '0.3');
  await a.page.selectOption('#moment-by', 'lever');
  await a.page.fill('#moment-value', '0.45');
  await a.page.check('input[name="shape"][value="pulse"]');
  await a.page.fill('#pulse', '1.5');
  await a.page.waitForFunction(() => location.hash.includes('0.3'));
  const url = a.page.url();
  await a.done();

  const b = await openPage({ url });
  await waitStatus(b.page, 'Simulation done');
  assert.equal(await b.page.inputValue('#wave-by'), 'period');
  assert.equal(await b.page.inputValue('#wave-value'), '9.5');
  assert.equal(await b.page.inputValue('#height-value'), '0.025');
  assert.ok(await b.page.isChecked('input[name="heading"][value="0"]'));
  assert.equal(await b.page.inputValue('#speed-ms'), '7.8');
  assert.equal(await b.page.inputValue('#crest'), '0.3');
  assert.equal(await b.page.inputValue('#moment-by'), 'lever');
  assert.equal(await b.page.inputValue('#moment-value'), '0.45');
  assert.ok(await b.page.isChecked('input[name="shape"][value="pulse"]'));
  assert.equal(await b.page.inputValue('#pulse'), '1.5');
  assert.equal(await b.page.inputValue('#duration'), '40');
  // Reloading keeps it too (URL and localStorage).
  await b.page.reload();
  await waitStatus(b.page, 'Simulation done');
  assert.equal(await b.page.inputValue('#crest'), '0.3');
  await b.done();

  const evil = { hull: '<img src=x onerror="window.__pwned=1">', foo: 1, wave: { omega_rad_s: '<b>x</b>', heading_deg: 0 }, heeling: { shape: '<script>' } };
  const c = await openPage({ url: `${server.url}#s=${encodeURIComponent(JSON.stringify(evil))}&ui=%7B%22bad%22%3A1%7D` });
  await waitStatus(c.page, 'Simulation done');
  const notice = await c.page.textContent('#notice');
  // In the form's words (the link's notes name the fields as the form labels them).
  assert.match(notice, /unknown field “foo” ignored/);
  assert.match(notice, /wave frequency ω: not a number/);
  assert.equal(await c.page.evaluate(() => document.querySelectorAll('main img, #notice img, #notice b').length), 0);
  assert.equal(await c.page.evaluate(() => window.__pwned), undefined);
  assert.equal(await c.page.inputValue('#hull'), 'dtmb5415');
  assert.ok(await c.page.isChecked('input[name="heading"][value="0"]'));
  await c.page.screenshot({ path: path.join(shots, 'crafted-link.png') });
  await c.done();
});

/** A 100 × 20 × 10 m box as a binary STL (12 facets). */
function boxStlBytes() {
  const c = [[0, -10, 0], [100, -10, 0], [100, 10, 0], [0, 10, 0], [0, -10, 10], [100, -10, 10], [100, 10, 10], [0, 10, 10]];
  const faces = [[0, 2, 1], [0, 3, 2], [4, 5, 6], [4, 6, 7], [0, 1, 5], [0, 5, 4], [1, 2, 6], [1, 6, 5], [2, 3, 7], [2, 7, 6], [3, 0, 4], [3, 4, 7]];
  const buf = Buffer.alloc(84 + 50 * faces.length);
  buf.writeUInt32LE(faces.length, 80);
  faces.forEach((f, i) => f.forEach((k, j) => c[k].forEach((x, d) => buf.writeFloatLE(x, 84 + 50 * i + 12 + 12 * j + 4 * d))));
  return buf;
}

/** `a` equals `b`, numbers to 1e-9 relative (the form shows 12 significant digits). */
function assertClose(a, b, at = 'scenario') {
  if (typeof b === 'number' && typeof a === 'number') {
    assert.ok(Math.abs(a - b) <= 1e-9 * Math.max(1, Math.abs(b)), `${at}: ${a} vs ${b}`);
    return;
  }
  if (b && typeof b === 'object' && a && typeof a === 'object') {
    assert.deepEqual(Object.keys(a).sort(), Object.keys(b).sort(), `${at}: keys`);
    for (const k of Object.keys(b)) assertClose(a[k], b[k], `${at}.${k}`);
    return;
  }
  assert.equal(a, b, at);
}

test('a crafted heavy link does not start a run: the page asks first, and runs only on yes', { timeout: 90000 }, async () => {
  // Two hours of simulated time at a tight tolerance: about 13 s of the reference core
  // (estimateCost), within the core's limit, so the core alone would run it.
  const heavy = {
    wave: { omega_rad_s: 0.6283, steepness: 0.02, height_m: null, heading_deg: 180 },
    duration_s: 7200, solver: { rtol: 1e-8, atol: 1e-6 },
  };
  const est = hw.estimateCost('simulate', heavy, null);
  assert.ok(est.within_limit && est.seconds > 5, `a heavy case within the limit: ${est.seconds} s`);
  const { page, done } = await openPage({ url: `${server.url}#s=${encodeURIComponent(JSON.stringify(heavy))}` });
  await page.waitForSelector('#ask-run', { state: 'visible', timeout: 30000 });
  const ask = await page.textContent('#ask-run-text');
  const m = ask.match(/^This case will take about (\d+) s of computing; run it\?$/);
  assert.ok(m, ask);
  // The figure is the core's estimate in this page's (WebAssembly) time.
  assert.ok(Math.abs(Number(m[1]) - est.seconds * 1.3) <= 1, `${m[1]} s vs ${est.seconds} s × 1.3`);
  assert.match(await page.textContent('#ask-run-why'), /7,200 s of simulated time, a solver tolerance of 1e-8/);
  // Nothing runs meanwhile: the statics are drawn, no simulation starts.
  await page.waitForFunction(() => /^Not run yet/.test(document.getElementById('status').textContent), null, { timeout: 30000 });
  await page.waitForTimeout(1500);
  assert.match(await status(page), /^Not run yet: this case is long/);
  assert.equal(await page.isEnabled('#run-simulate'), true, 'not busy');
  assert.equal(await page.isHidden('#progress-box'), true);
  assert.equal(await page.isVisible('#results-empty'), true, 'no result shown');
  // "Not now" leaves it unrun; a later yes (Run simulation) runs it, and Cancel stops it.
  await page.click('#ask-run-no');
  assert.equal(await page.isHidden('#ask-run'), true);
  assert.match(await status(page), /^Not run\. /);
  await page.waitForTimeout(500);
  assert.equal(await page.isEnabled('#run-simulate'), true);
  await page.click('#run-simulate');
  await waitStatus(page, 'Simulating', 5000);
  await page.click('#cancel');
  await waitStatus(page, 'Simulation cancelled', 5000);
  // The same link, answered yes: the run starts at once.
  await page.goto('about:blank');
  await page.goto(`${server.url}#s=${encodeURIComponent(JSON.stringify(heavy))}`);
  await page.waitForSelector('#ask-run', { state: 'visible', timeout: 30000 });
  await page.click('#ask-run-yes');
  assert.equal(await page.isHidden('#ask-run'), true);
  await waitStatus(page, 'Simulating', 5000);
  await page.click('#cancel');
  await waitStatus(page, 'Simulation cancelled', 5000);
  await done();
});

test('a light link still runs at once, without a question', { timeout: 60000 }, async () => {
  const light = { wave: { omega_rad_s: 0.6283, steepness: 0.02, height_m: null, heading_deg: 180 }, duration_s: 40 };
  const { page, done } = await openPage({ url: `${server.url}#s=${encodeURIComponent(JSON.stringify(light))}` });
  await waitStatus(page, 'Simulation done');
  assert.equal(await page.isHidden('#ask-run'), true);
  await done();
});

test('every field of the core\'s schema survives a link through the form (phase_at_g_deg too)', { timeout: 120000 }, async () => {
  const [a, b] = everyFieldCases(hw.schema().fields);
  // A scenario has a regular wave or a sea state, not both (the core refuses both): the
  // regular wave, then the sea state from a spectrum (Tp given: Tz is not used then, and
  // the form keeps one of them) and from explicit components (the spectrum's fields kept
  // as the link gave them).
  const spectrum = structuredClone(b);
  const listed = structuredClone(b);
  a.sea_state = null;
  spectrum.wave = null;
  Object.assign(spectrum.sea_state, { spectrum: 'jonswap', components: [], tz_s: null, heading_deg: 0 });
  listed.wave = null;
  Object.assign(listed.sea_state, { spectrum: 'components', heading_deg: 0 });
  const cases = [a, spectrum, listed];
  for (const [k, s] of cases.entries()) {
    // The form offers head and following sea only (the core refuses other headings).
    if (s.wave) s.wave.heading_deg = 0;
    const ui = {
      loadBy: s.loading.draft_m != null ? 'draft' : 'displacement', waveBy: k ? 'length' : 'period',
      heightBy: s.wave?.height_m != null ? 'height' : 'steepness', momentBy: s.heeling.lever_m != null ? 'lever' : 'angle',
    };
    const hash = `#s=${encodeURIComponent(JSON.stringify(s))}&ui=${encodeURIComponent(JSON.stringify(ui))}`;
    const { page, done } = await openPage({ url: `${server.url}${hash}` });
    // The page has read the link and written its own (after the first change it reacts to).
    await page.waitForFunction(() => !/^(Loading|Computing)/.test(document.getElementById('status').textContent), null, { timeout: 60000 });
    assert.equal(await page.textContent('#notice'), '', 'no part of the link was ignored');
    assertClose(scenarioOf(page.url()), s);
    await page.close();
    await done();
  }
});

test('framing: refused by the headers where the host sends them, hidden by the guard where not', { timeout: 120000 }, async () => {
  const withHeaders = await serve(www, { headers: true });
  try {
    // Not framed, under the headers of www/_headers: the page works as before.
    const { page, done } = await openPage({ url: withHeaders.url });
    await waitStatus(page, 'Simulation done');
    await done();
    const context = await browser.newContext();
    const top = await context.newPage();
    // A host with headers: frame-ancestors 'none' and X-Frame-Options keep the page out.
    await top.setContent(`<iframe id="f" src="${withHeaders.url}" width="800" height="600"></iframe>`);
    await top.waitForTimeout(1500);
    const blocked = top.frames().find((f) => f !== top.mainFrame());
    const inside = await blocked.evaluate(() => !!document.getElementById('form')).catch(() => false);
    assert.equal(inside, false, 'the framed page is not shown under frame-ancestors \'none\'');
    // A host without headers (GitHub Pages): the page hides itself and computes nothing.
    await top.setContent(`<iframe id="f" src="${server.url}" width="800" height="600"></iframe>`);
    const frame = await (await top.waitForSelector('#f')).contentFrame();
    await frame.waitForSelector('#framed a', { timeout: 30000 });
    await top.waitForTimeout(3000);
    const r = await frame.evaluate(() => ({
      framed: document.documentElement.dataset.framed,
      formShown: document.getElementById('form').getBoundingClientRect().height > 0,
      status: document.getElementById('status').textContent,
      link: document.querySelector('#framed a').href,
      target: document.querySelector('#framed a').target,
    }));
    assert.equal(r.framed, '1');
    assert.equal(r.formShown, false, 'the form is hidden in a frame');
    assert.match(r.status, /^Loading/, 'no computation started in a frame');
    assert.equal(r.link, server.url);
    assert.equal(r.target, '_blank');
    await context.close();
  } finally {
    await withHeaders.close();
  }
});

test('stale results: every result and chart of an old run says so, and one click runs it again', { timeout: 90000 }, async () => {
  const { page, done } = await openPage();
  await waitStatus(page, 'Simulation done');
  await page.check('#show-motions');
  const marks = () => page.evaluate(() => ({
    card: !document.getElementById('stale').hidden,
    figs: ['fig-roll', 'fig-motions', 'fig-profile'].map((id) => {
      const f = document.getElementById(id);
      return f.classList.contains('is-stale') && !f.querySelector('.stale-note').hidden
        && f.querySelector('.stale-note').getBoundingClientRect().height > 0;
    }),
  }));
  assert.deepEqual(await marks(), { card: false, figs: [false, false, false] });
  await page.fill('#speed-ms', '4');
  await page.waitForFunction(() => !document.getElementById('stale').hidden);
  assert.deepEqual(await marks(), { card: true, figs: [true, true, true] });
  await page.locator('#fig-roll').screenshot({ path: path.join(shots, 'stale-roll.png') });
  // Back to the case run: no longer stale; changed again and rerun from the chart: current.
  await page.fill('#speed-ms', '0');
  await page.waitForFunction(() => document.getElementById('stale').hidden);
  assert.deepEqual(await marks(), { card: false, figs: [false, false, false] });
  await page.fill('#speed-ms', '4');
  await page.click('#fig-profile .rerun');
  await waitStatus(page, 'Simulation done');
  assert.deepEqual(await marks(), { card: false, figs: [false, false, false] });
  assert.equal(scenarioOf(page.url()).speed_m_s, 4);
  await done();
});

test('small faults: sweep step 0 and knots "fast" get their message; nothing throws', { timeout: 60000 }, async () => {
  const { page, done } = await openPage();
  await waitStatus(page, 'Simulation done');
  await page.fill('#sweep-step', '0');
  assert.match(await page.textContent('#sweep-step-msg'), /must be above 0 and at most 1/);
  await page.click('#run-sweep');
  assert.match(await status(page), /^Not run: check the highlighted fields/);
  assert.equal(await page.getAttribute('#sweep-step', 'aria-invalid'), 'true');
  await page.fill('#sweep-step', '0.0001');
  assert.match(await page.textContent('#sweep-step-msg'), /gives 10001 crest positions: at most 201/);
  await page.fill('#sweep-step', '0.25');
  assert.equal(await page.textContent('#sweep-step-msg'), '');
  await page.fill('#speed-kn', 'fast');
  assert.match(await page.textContent('#speed-ms-msg'), /“fast” is not a number/);
  assert.equal(await page.getAttribute('#speed-kn', 'aria-invalid'), 'true');
  await page.fill('#speed-kn', '99');
  assert.match(await page.textContent('#speed-ms-msg'), /V in knots must be at least 0 and at most 58\.3 kn/);
  await page.fill('#speed-kn', '10');
  assert.equal(await page.textContent('#speed-ms-msg'), '');
  assert.equal(scenarioOf(page.url()).speed_m_s, 10 * 1852 / 3600);
  await done();
});

test('a moment in kN·m stays what was typed when the hull changes, and the lever follows the new ship', { timeout: 90000 }, async () => {
  const { page, done } = await openPage();
  await waitStatus(page, 'Simulation done');
  await page.selectOption('#moment-by', 'moment');
  await page.fill('#moment-value', '30000');
  await page.waitForFunction(() => /moment 30,000 kN·m/.test(document.getElementById('moment-info').textContent));
  // The issue's steps: the Wigley hull file, then a bare STL mesh (a box, no loading given).
  await page.setInputFiles('#hull-file', { name: 'wigley.hull.json', mimeType: 'application/json', buffer: fs.readFileSync(path.join(www, 'hulls/wigley.hull.json')) });
  await page.waitForFunction(() => /^wigley\.hull\.json/.test(document.getElementById('hull-name').textContent), null, { timeout: 30000 });
  const box = boxStlBytes();
  await page.setInputFiles('#hull-file', { name: 'box.stl', mimeType: 'application/octet-stream', buffer: box });
  await page.waitForFunction(() => /^box\.stl/.test(document.getElementById('hull-name').textContent), null, { timeout: 30000 });
  await page.waitForFunction(() => /^Ready/.test(document.getElementById('status').textContent), null, { timeout: 30000 });
  await page.waitForTimeout(800);
  hw.registerHullFile('box.stl', box);
  // The ship the page floats: the box cut into its time-domain mesh (mesh_stations).
  const disp = hw.hydrostatics({ hull: 'box.stl', mesh_stations: scenarioOf(page.url()).mesh_stations }).displacement_t;
  assert.equal(await page.inputValue('#moment-value'), '30000');
  const info = await page.textContent('#moment-info');
  assert.match(info, /moment 30,000 kN·m/, info);
  const lever = scenarioOf(page.url()).heeling.lever_m;
  assert.ok(Math.abs(lever - 30000 / (disp * 9.81)) < 1e-9, `lever ${lever} for Δ ${disp} t`);
  assert.match(info, /static \d/, 'the angles are shown');
  await done();
});

test('a link carries the sweep runs shown; a downloaded chart carries its case in a caption', { timeout: 120000 }, async () => {
  const { page, done } = await openPage();
  await waitStatus(page, 'Simulation done');
  await page.fill('#sweep-step', '0.5');
  await page.click('#run-sweep');
  await waitStatus(page, 'Sweep done');
  const runs = await page.textContent('#runs');
  assert.match(runs, /head 0 m\/s/);
  // The PNG: the chart with a caption strip below it naming the case.
  const size = await page.evaluate(() => { const c = document.getElementById('chart-roll'); return [c.width, c.height]; });
  const [png] = await Promise.all([page.waitForEvent('download'), page.click('button.png[data-canvas="chart-roll"]')]);
  const bytes = fs.readFileSync(await png.path());
  fs.writeFileSync(path.join(shots, 'roll-with-caption.png'), bytes);
  const w = bytes.readUInt32BE(16);
  const h = bytes.readUInt32BE(20);
  assert.equal(w, size[0]);
  assert.ok(h > size[1] + 20, `PNG ${w}×${h} for a ${size[0]}×${size[1]} chart: a caption strip`);
  const caption = await page.evaluate(() => import('./results.js').then((r) => import('./session.js').then(({ session }) => r.caseCaption(session.simCase, session.simStatics?.hydro, session.sim))));
  assert.match(caption, /^heelwave · DTMB 5415 · Δ 8,635 t, KG 7\.555 m · head sea ω 0\.6283 rad\/s, H\/λ 1\/50\.0 · V 0\.00 m\/s · lever 0\.502 m \(42,532 kN·m\), step, crest 0\.494 Lpp · hydrodynamics strip$/);
  // A new browser (nothing kept) opening the link shows the same runs.
  const url = page.url();
  assert.match(url, /&runs=/);
  const other = await openPage({ url });
  await waitStatus(other.page, 'Simulation done');
  assert.equal(await other.page.textContent('#runs'), runs);
  assert.ok(await nonBlankPixels(other.page, 'chart-sweep') > 3000);
  await other.done();
  await done();
});

test('help: what the page computes, a glossary of its terms, tooltips on the results, links into the model', { timeout: 90000 }, async () => {
  const { page, done } = await openPage();
  await waitStatus(page, 'Simulation done');
  assert.equal(await page.evaluate(() => document.getElementById('help').open), false, 'closed at first');
  // Every result box and table row has a tooltip and a "?" to its glossary entry.
  const r = await page.evaluate(() => [...document.querySelectorAll('#sim-numbers > div, #sim-more > div, #hydro-table tr, #heeling-table tr')]
    .map((d) => ({ label: d.firstChild.textContent, title: d.title, link: d.querySelector('a.term')?.getAttribute('href') })));
  assert.ok(r.length > 30, `${r.length} results`);
  for (const x of r) {
    assert.ok(x.title.length > 20, `tooltip of ${x.label}`);
    assert.ok(await page.$(x.link), `${x.label}: entry ${x.link}`);
  }
  // "?" of the dynamic angle opens its entry in place, beside the result; "All terms" opens
  // the help on it; the URL keeps the case.
  const before = page.url();
  await page.click('#sim-numbers > div:first-child a.term');
  assert.match(await page.textContent('#term-pop'), /first peak of the roll/);
  assert.equal(await page.evaluate(() => document.getElementById('help').open), false);
  await page.click('#term-pop a[href^="#g-"]');
  assert.equal(await page.evaluate(() => document.getElementById('help').open), true);
  assert.match(await page.textContent('#g-dynamic-angle'), /first peak of the roll/);
  assert.equal(page.url(), before);
  await page.screenshot({ path: path.join(shots, 'help-glossary.png') });
  // The model's description is a page of the site, with the sections the help links to.
  const links = await page.evaluate(() => [...document.querySelectorAll('#help a[href^="model.html"]')].map((a) => a.getAttribute('href')));
  assert.ok(links.length > 40, `${links.length} links into the model`);
  const model = await page.context().request.get(`${server.url}model.html`);
  assert.equal(model.status(), 200);
  const html = await model.text();
  for (const l of new Set(links)) {
    const id = l.split('#')[1];
    if (id) assert.ok(html.includes(`id="${id}"`), `model.html#${id}`);
  }
  await page.evaluate(() => window.scrollTo(0, 0));
  await page.screenshot({ path: path.join(shots, 'help-top.png') });
  await done();
});

test('guided cases: one click loads the paper\'s case and runs it; the paper\'s value beside heelwave\'s', { timeout: 150000 }, async () => {
  const { page, done } = await openPage();
  await waitStatus(page, 'Simulation done');
  await page.click('#guided > summary');
  assert.equal(await page.locator('#guided-list > li').count(), 6);
  await page.click('#guided-still');
  await page.waitForFunction(() => /heelwave:/.test(document.getElementById('guided-still-result').textContent), null, { timeout: 60000 });
  const s = scenarioOf(page.url());
  assert.equal(s.wave, null);
  const expected = hw.simulate(s).dynamic_angle_deg;
  const line = await page.textContent('#guided-still-result');
  assert.match(line, /^paper: slightly under 30° \(< 30°\) · heelwave: first peak (\d+\.\d\d)°, under the still-water energy balance 30\.00°/);
  assert.ok(Math.abs(Number(/first peak ([\d.]+)/.exec(line)[1]) - expected) < 0.006, `${line} vs ${expected}`);
  assert.ok(expected < 30);
  // A sweep case: the following sea of Fig. 15, the peak over the crest positions.
  await page.click('#guided-following');
  await page.waitForFunction(() => /heelwave:/.test(document.getElementById('guided-following-result').textContent), null, { timeout: 120000 });
  const f = scenarioOf(page.url());
  assert.equal(f.wave.heading_deg, 0);
  assert.equal(f.speed_m_s, 7.8);
  assert.match(await page.textContent('#guided-following-result'), /^paper: peak ≈ 34° · heelwave: largest dynamic angle 3\d\.\d\d°/);
  assert.match(await page.textContent('#runs'), /following 7\.8 m\/s H=λ\/50/);
  await page.evaluate(() => window.scrollTo(0, 0));
  await page.screenshot({ path: path.join(shots, 'guided.png') });
  await done();
});

/** The box of an element in the window (CSS pixels). */
const box = (page, sel) => page.evaluate((sel) => {
  const r = document.querySelector(sel).getBoundingClientRect();
  return { top: r.top, bottom: r.bottom, height: r.height, winH: innerHeight };
}, sel);

test('layout: Run is in view without scrolling on a 1366×900 desktop, wherever the page is scrolled', { timeout: 90000 }, async () => {
  const { page, done } = await openPage({ viewport: { width: 1366, height: 900 } });
  await waitStatus(page, 'Simulation done');
  for (const y of [0, 400, 2000]) {
    await page.evaluate((y) => window.scrollTo(0, y), y);
    await page.waitForTimeout(150);
    for (const sel of ['#run-simulate', '#run-sweep']) {
      const b = await box(page, sel);
      assert.ok(b.top >= 0 && b.bottom <= b.winH, `${sel} at ${b.top}–${b.bottom} with the page at ${y}`);
    }
  }
  // During a sweep the progress label is readable, and the status line follows the count.
  await page.evaluate(() => window.scrollTo(0, 0));
  await page.fill('#sweep-step', '0.1');
  await page.fill('#duration', '20');
  await page.click('#run-sweep');
  // Caught at the first count shown: the label, Cancel and the status line at that moment.
  const seen = await (await page.waitForFunction(() => {
    const l = document.getElementById('progress-label');
    if (!/of 11 crest positions done/.test(l.textContent)) return null;
    const a = l.getBoundingClientRect();
    const c = document.getElementById('cancel').getBoundingClientRect();
    return { overlap: !(a.top >= c.bottom || a.bottom <= c.top || a.left >= c.right || a.right <= c.left),
      inView: a.bottom <= innerHeight, status: document.getElementById('status').textContent };
  }, null, { timeout: 60000, polling: 'raf' })).jsonValue();
  assert.equal(seen.overlap, false, 'the progress label is not under Cancel');
  assert.ok(seen.inView, 'the progress label is in view');
  assert.match(seen.status, /of 11 crest positions done/, 'the status line follows the count');
  await waitStatus(page, 'Sweep done');
  await page.screenshot({ path: path.join(shots, 'desktop-1366x900.png') });
  await done();
});

test('layout: on a 390×844 phone the first result is in view after Run', { timeout: 90000 }, async () => {
  const { page, done } = await openPage({ viewport: { width: 390, height: 844 }, scale: 2 });
  await waitStatus(page, 'Simulation done');
  const run = await box(page, '#run-simulate');
  assert.ok(run.top >= 0 && run.bottom <= run.winH, 'Run is in view on the phone at the top of the page');
  await page.fill('#speed-ms', '3');
  await page.click('#run-simulate');
  await waitStatus(page, 'Simulation done');
  await page.waitForTimeout(300);
  const first = await box(page, '#sim-numbers');
  assert.ok(first.top >= 0 && first.top < first.winH - 60, `the first result at ${first.top} px of ${first.winH}`);
  await page.screenshot({ path: path.join(shots, 'phone-390x844-after-run.png') });
  await done();
});

test('a moment in kN·m becomes the lever M/(Δ g), and survives a reload', { timeout: 60000 }, async () => {
  const { page, done } = await openPage();
  await waitStatus(page, 'Simulation done');
  await page.selectOption('#moment-by', 'moment');
  const converted = Number(await page.inputValue('#moment-value'));
  assert.ok(Math.abs(converted - 42532) < 30, `30° lever as a moment: ${converted} kN·m`);
  await page.fill('#moment-value', '50000');
  const lever = 50000 / (8635 * 9.81);
  await page.waitForFunction((l) => {
    const m = /Heeling lever \(given\)\s*([\d.]+)/.exec(document.getElementById('heeling-table').textContent);
    return m && Math.abs(Number(m[1]) - l) < 0.0006;
  }, lever);
  assert.ok(Math.abs(scenarioOf(page.url()).heeling.lever_m - lever) < 1e-9);
  await page.reload();
  await waitStatus(page, 'Simulation done');
  assert.equal(await page.inputValue('#moment-by'), 'moment');
  assert.equal(await page.inputValue('#moment-value'), '50000');
  assert.equal(await page.isHidden('#notice'), true);
  await done();
});

test('Cancel stops a sweep and the page stays usable', { timeout: 90000 }, async () => {
  const { page, done } = await openPage();
  await waitStatus(page, 'Simulation done');
  await page.fill('#duration', '150');
  await page.check('#sweep-full');
  await page.click('#run-sweep');
  await page.waitForFunction(() => document.querySelectorAll('#status.busy').length === 1);
  await page.waitForTimeout(600);
  const during = page.workers().length;
  assert.ok(during >= 2, `workers during the sweep ${during}`);
  await page.click('#cancel');
  assert.match(await waitStatus(page, 'Sweep cancelled', 5000), /workers were stopped/);
  assert.equal(await page.isHidden('#progress-box'), true);
  assert.equal(await page.isEnabled('#run-sweep'), true);
  await page.waitForTimeout(300);
  assert.ok(page.workers().length < during, `workers after cancel ${page.workers().length} (during ${during})`);
  // Usable again: a short run (keyboard: Enter in a field submits the form).
  await page.fill('#duration', '20');
  await page.focus('#crest');
  await page.keyboard.press('Enter');
  await waitStatus(page, 'Simulation done');
  // And a new pool for the next sweep.
  await page.uncheck('#sweep-full');
  await page.fill('#sweep-step', '0.5');
  await page.click('#run-sweep');
  assert.match(await waitStatus(page, 'Sweep done'), /3 crest positions/);
  await done();
});

test('a worker that traps is replaced: its queued jobs fail with the message, the next job runs', { timeout: 60000 }, async () => {
  const { page, done } = await openPage();
  await waitStatus(page, 'Simulation done');
  const r = await page.evaluate(async () => {
    const { Engine, compileCore } = await import('./engine.js');
    const engine = new Engine(await compileCore());
    const first = engine.worker;
    const trapped = engine.call('trapForTest').then(() => 'resolved', (e) => e.message);
    const queued = engine.call('statics', { scenario: {} }).then(() => 'resolved', (e) => e.message);
    const out = { trapped: await trapped, queued: await queued };
    const next = await engine.call('statics', { scenario: {} });
    out.after = next.hydro.displacement_t;
    out.restarts = engine.restarts;
    out.replaced = engine.worker !== first;
    engine.terminate();
    return out;
  });
  assert.match(r.trapped, /unreachable executed \(test job\)/);
  assert.match(r.queued, /the core was restarted/);
  assert.equal(r.restarts, 1);
  assert.equal(r.replaced, true);
  assert.ok(Math.abs(r.after - 8635) < 50, `displacement after the restart ${r.after} t`);
  await done();
});

test('hull files: a binary STL is read as bytes and floated; an oversized file is refused', { timeout: 90000 }, async () => {
  const { page, done } = await openPage();
  await waitStatus(page, 'Simulation done');
  // A 100 × 20 × 10 m box as a binary STL (12 facets).
  const v = (x, y, z) => [x, y, z];
  const c = [v(0, -10, 0), v(100, -10, 0), v(100, 10, 0), v(0, 10, 0), v(0, -10, 10), v(100, -10, 10), v(100, 10, 10), v(0, 10, 10)];
  const faces = [[0, 2, 1], [0, 3, 2], [4, 5, 6], [4, 6, 7], [0, 1, 5], [0, 5, 4], [1, 2, 6], [1, 6, 5], [2, 3, 7], [2, 7, 6], [3, 0, 4], [3, 4, 7]];
  const buf = Buffer.alloc(84 + 50 * faces.length);
  buf.writeUInt32LE(faces.length, 80);
  faces.forEach((f, i) => {
    const o = 84 + 50 * i;
    f.forEach((k, j) => c[k].forEach((x, d) => buf.writeFloatLE(x, o + 12 + 12 * j + 4 * d)));
  });
  await page.setInputFiles('#hull-file', { name: 'box.stl', mimeType: 'application/octet-stream', buffer: buf });
  await page.waitForFunction(() => /box\.stl/.test(document.getElementById('hull-name').textContent), null, { timeout: 30000 });
  assert.match(await page.textContent('#notice'), /binary STL of 12 facets/);
  const table = await page.textContent('#hydro-table');
  const draft = Number(/Draft at midships\s*([\d.]+)/.exec(table)[1]);
  const kb = Number(/KB\s*([\d.]+)/.exec(table)[1]);
  assert.ok(Math.abs(draft - 4) < 1e-3, `draft ${draft}`);
  assert.ok(Math.abs(kb - 2) < 1e-3, `KB ${kb}`);
  assert.equal(await page.inputValue('#hull'), '__file__');
  assert.match(page.url(), /box\.stl/);
  await page.locator('#fs-ship').screenshot({ path: path.join(shots, 'hull-file.png') });
  // The file went to the workers once, as bytes: form changes send its name only.
  await page.evaluate(() => {
    window.posted = [];
    const post = Worker.prototype.postMessage;
    Worker.prototype.postMessage = function (m, ...rest) {
      window.posted.push({ type: m?.type, kind: m?.kind, hull: m?.scenario?.hull ?? null, bytes: m?.bytes?.byteLength ?? 0 });
      return post.call(this, m, ...rest);
    };
  });
  for (const v of ['3', '4', '5']) {
    await page.fill('#kg', v);
    await page.waitForFunction((k) => /KG\s*([\d.]+)/.exec(document.getElementById('hydro-table').textContent)?.[1] === Number(k).toFixed(3), v, { timeout: 30000 });
  }
  const posted = await page.evaluate(() => window.posted);
  const jobs = posted.filter((m) => m.type === 'job' && m.kind === 'statics');
  assert.ok(jobs.length >= 3, `${jobs.length} statics jobs`);
  for (const j of jobs) assert.equal(j.hull, 'box.stl', 'a job names the file, it does not carry it');
  assert.equal(posted.filter((m) => m.type === 'hull').length, 0, 'the statics worker already has the file');
  // Too large.
  await page.setInputFiles('#hull-file', { name: 'huge.stl', mimeType: 'application/octet-stream', buffer: Buffer.alloc(31e6, 32) });
  await page.waitForFunction(() => /up to 30\.0 MB/.test(document.getElementById('hull-msg').textContent));
  await done();
});

test('a big imported mesh runs on a time-domain mesh cut from it; the page shows its panels and what it changes', { timeout: 180000 }, async () => {
  const { page, done } = await openPage();
  await waitStatus(page, 'Simulation done');
  const stl = fs.readFileSync(path.join(here, '../../hulls/source/dtmb5415/dtmb5415_iges_fullscale_L142.0.stl'));
  await page.setInputFiles('#hull-file', { name: 'dtmb.stl', mimeType: 'application/octet-stream', buffer: stl });
  // Cut into 41 sections by default: a coarse mesh of under 3 000 panels, said by the field.
  await page.waitForFunction(() => /dtmb\.stl/.test(document.getElementById('hull-name').textContent), null, { timeout: 60000 });
  assert.equal(await page.isVisible('#f-mesh-stations'), true);
  assert.equal(await page.inputValue('#mesh-stations'), '41');
  const panels = Number((await page.textContent('#hull-name')).match(/([\d,]+) panels/)[1].replace(/,/g, ''));
  assert.ok(panels > 1000 && panels < 3000, `${panels} panels`);
  assert.equal(scenarioOf(page.url()).mesh_stations, 41);
  // The difference it makes, against the full mesh at this loading, computed by the core.
  await page.waitForFunction(() => /Against the full mesh/.test(document.getElementById('mesh-stations-info').textContent), null, { timeout: 90000 });
  const info = await page.textContent('#mesh-stations-info');
  assert.match(info, new RegExp(`^${panels.toLocaleString('en-GB')} panels cut from the file’s 49,776 \\(41 sections, coarse density\\)`), info);
  for (const what of ['enclosed volume', 'draft', 'GMt', 'GZ at 30°']) assert.ok(info.includes(what), `${what}: ${info}`);
  const gm = [...info.matchAll(/GMt [+−]([\d.]+) %/g)].map((m) => Number(m[1]));
  assert.ok(gm.length === 1 && gm[0] < 1, info);
  await page.locator('#fs-ship').screenshot({ path: path.join(shots, 'mesh-stations.png') });
  // It simulates on the cut mesh.
  await page.fill('#duration', '20');
  await page.click('#run-simulate');
  await waitStatus(page, 'Simulation done', 90000);
  // The file's own mesh on request: every facet, and the field says what that costs.
  await page.selectOption('#mesh-stations', '');
  await page.waitForFunction(() => /49776 panels|49,776 panels/.test(document.getElementById('hull-name').textContent), null, { timeout: 90000 });
  assert.match(await page.textContent('#mesh-stations-info'), /every one in every time step/);
  assert.equal(scenarioOf(page.url()).mesh_stations, null);
  // A built-in hull hides the field.
  await page.selectOption('#hull', 'dtmb5415');
  assert.equal(await page.isHidden('#f-mesh-stations'), true);
  await done();
});

test('phone-sized screen: one column, no sideways scrolling, readable charts', { timeout: 90000 }, async () => {
  const { page, done } = await openPage({ viewport: { width: 390, height: 844 }, scale: 2 });
  await waitStatus(page, 'Simulation done');
  await page.check('input[name="heading"][value="0"]');
  await page.fill('#speed-ms', '7.8');
  await page.fill('#sweep-step', '0.1');
  await page.click('#run-sweep');
  await waitStatus(page, 'Sweep done');
  const width = await page.evaluate(() => document.documentElement.scrollWidth);
  assert.ok(width <= 390, `page is ${width} px wide`);
  const cols = await page.evaluate(() => getComputedStyle(document.querySelector('.layout')).gridTemplateColumns.split(' ').length);
  assert.equal(cols, 1);
  for (const id of ['chart-roll', 'chart-sweep', 'chart-gz', 'chart-profile']) assert.ok(await nonBlankPixels(page, id) > 3000, `${id} is drawn`);
  await page.screenshot({ path: path.join(shots, 'phone.png'), fullPage: true });
  await page.evaluate(() => window.scrollTo(0, 0));
  await page.screenshot({ path: path.join(shots, 'phone-top.png') });
  await page.locator('#results').scrollIntoViewIfNeeded();
  await page.evaluate(() => document.getElementById('results').scrollIntoView({ block: 'start' }));
  await page.screenshot({ path: path.join(shots, 'phone-results.png') });
  await page.evaluate(() => document.getElementById('fig-roll').scrollIntoView({ block: 'start' }));
  await page.screenshot({ path: path.join(shots, 'phone-roll.png') });
  await page.evaluate(() => document.getElementById('fig-gz').scrollIntoView({ block: 'start' }));
  await page.screenshot({ path: path.join(shots, 'phone-gz-profile.png') });
  await page.locator('#fig-sweep').screenshot({ path: path.join(shots, 'phone-sweep.png') });
  // Keyboard: the form's controls are reachable and show focus.
  await page.focus('#hull');
  await page.keyboard.press('Tab');
  const focused = await page.evaluate(() => document.activeElement.id);
  assert.equal(focused, 'choose-file');
  await done();
});

/** Show the tab of an analysis and wait until its panel is visible. */
async function openAnalysis(page, tab) {
  await page.click(`#tab-${tab}`);
  await page.waitForFunction((t) => !document.getElementById(`panel-${t}`).hidden, tab);
}

async function waitAnalysis(page, name, timeout = 60000) {
  await page.waitForFunction((n) => !document.getElementById(`run-${n}`).disabled
    && (document.getElementById(`${n}-numbers`).children.length > 0 || document.getElementById(`${n}-msg`).textContent !== ''), name, { timeout });
  const msg = await page.textContent(`#${name}-msg`);
  assert.equal(msg, '', `${name}: ${msg}`);
}

/** The decay record of the issue, made by the wasm module in Node, as CSV. */
function decayCsv() {
  const sim = hw.simulate({ hydrodynamics: 'none', heeling: { lever_m: 0 }, initial_heel_deg: 10, duration_s: 100 });
  return `t_s,roll_deg\n${sim.series.t_s.map((t, i) => `${t},${sim.series.roll_deg[i]}`).join('\n')}\n`;
}

test('analyses: GM in waves, roll spectrum, Mathieu chart and decay fit', { timeout: 180000 }, async () => {
  const { page, done } = await openPage();
  await waitStatus(page, 'Simulation done');
  // The section is tabbed; the tabs work from the keyboard (arrows, Home, End).
  await page.focus('#tab-gm');
  await page.keyboard.press('ArrowRight');
  assert.equal(await page.evaluate(() => document.activeElement.id), 'tab-spectrum');
  assert.equal(await page.isVisible('#panel-spectrum'), true);
  assert.equal(await page.isHidden('#panel-gm'), true);
  await page.keyboard.press('End');
  // The last tab: the roll statistics of a sea state (probability.js).
  assert.equal(await page.getAttribute('#tab-rollstats', 'aria-selected'), 'true');
  await page.keyboard.press('Home');
  assert.equal(await page.getAttribute('#tab-gm', 'aria-selected'), 'true');

  // (1) GM in waves on the page's default wave (ω 0.6283, H/λ 1/50).
  await page.click('#run-gm');
  await waitAnalysis(page, 'gm');
  const gmMin = await boxNumber(page, 'gm-numbers', 'GM smallest');
  const gmMax = await boxNumber(page, 'gm-numbers', 'GM largest');
  const gm0 = await boxNumber(page, 'gm-numbers', 'Still-water GM');
  assert.ok(gmMin < gm0 && gm0 < gmMax, `GM ${gmMin} < ${gm0} < ${gmMax}`);
  const refGm = hw.gmWave(scenarioOf(page.url()), { from: 0, to: 1, step: 0.05 });
  assert.ok(Math.abs(gmMin - refGm.gm_min_m) < 0.0006 && Math.abs(gmMax - refGm.gm_max_m) < 0.0006, `GM ${gmMin}–${gmMax} vs ${refGm.gm_min_m}–${refGm.gm_max_m}`);
  assert.ok(await nonBlankPixels(page, 'chart-gm-wave') > 8000, 'GM chart drawn');
  await page.locator('#analyses').screenshot({ path: path.join(shots, 'analyses-gm-wave.png') });

  // (2) Roll spectrum of a 60 s head-sea run without hydrodynamics.
  await page.fill('#duration', '60');
  await page.selectOption('#hydro', 'none');
  await openAnalysis(page, 'spectrum');
  await page.click('#run-spectrum');
  await waitAnalysis(page, 'spectrum');
  const s = scenarioOf(page.url());
  assert.equal(s.duration_s, 60);
  assert.equal(s.hydrodynamics, 'none');
  const refSp = hw.spectrum(s);
  const wn = await boxNumber(page, 'spectrum-numbers', 'Natural roll frequency');
  const we = await boxNumber(page, 'spectrum-numbers', 'Encounter frequency');
  assert.ok(Math.abs(wn - refSp.natural_roll_frequency_rad_s) < 0.00006, `ω_n ${wn}`);
  assert.ok(Math.abs(we - 0.6283) < 0.00006, `ω_e ${we}`);
  assert.match(await page.textContent('#spectrum-numbers'), /Largest peak at 0\.6\d+ rad\/s/);
  assert.ok(await nonBlankPixels(page, 'chart-spectrum') > 8000, 'spectrum chart drawn');
  await page.locator('#analyses').screenshot({ path: path.join(shots, 'analyses-spectrum.png') });

  // (3) The Ince–Strutt chart with the operating point and its verdict (in the worker).
  await openAnalysis(page, 'mathieu');
  await page.click('#run-mathieu');
  await waitAnalysis(page, 'mathieu', 90000);
  const refM = hw.mathieu(scenarioOf(page.url()));
  const verdict = await page.textContent('#mathieu-verdict');
  assert.ok(verdict.includes(refM.operating_point.verdict), verdict);
  assert.match(verdict, /^The ship is (stable|parametrically unstable)/);
  // It says which GM in the wave it stands on (issue 18 item 11).
  assert.equal(refM.pressure, 'hydrostatic');
  assert.match(verdict, /GM in the wave is taken with the hydrostatic pressure below the local wave surface/);
  const delta = await boxNumber(page, 'mathieu-numbers', 'δ');
  assert.ok(Math.abs(delta - refM.operating_point.delta) < 0.00006, `δ ${delta}`);
  assert.ok(await nonBlankPixels(page, 'chart-mathieu') > 8000, 'Mathieu chart drawn');
  await page.locator('#analyses').screenshot({ path: path.join(shots, 'analyses-mathieu.png') });

  // (4) Roll-decay fit of a record made by the core, then "use in scenario".
  await openAnalysis(page, 'decay');
  await page.click('#run-decay');
  assert.match(await page.textContent('#decay-msg'), /Paste a record/);
  await page.fill('#decay-csv', 't,roll\n0,1\n0.2,oops\n');
  await page.click('#run-decay');
  await page.waitForFunction(() => document.getElementById('decay-msg').textContent !== '');
  assert.match(await page.textContent('#decay-msg'), /^Decay record.*line 3.*the roll “oops” is not a number/);
  assert.equal(await page.getAttribute('#decay-csv', 'aria-invalid'), 'true');
  assert.equal(await page.isDisabled('#decay-use'), true);
  await page.locator('#panel-decay').screenshot({ path: path.join(shots, 'analyses-decay-bad-csv.png') });
  // Loaded as a file.
  await page.setInputFiles('#decay-file', { name: 'decay.csv', mimeType: 'text/csv', buffer: Buffer.from(decayCsv()) });
  await page.waitForFunction(() => /decay\.csv loaded/.test(document.getElementById('decay-status').textContent));
  await page.click('#run-decay');
  await waitAnalysis(page, 'decay');
  const alpha = await boxNumber(page, 'decay-numbers', 'Linear damping α');
  const beta = await boxNumber(page, 'decay-numbers', 'Quadratic damping β');
  assert.ok(Math.abs(alpha / 0.0085 - 1) < 0.05, `α ${alpha}`);
  assert.ok(beta > 0.1 && beta < 0.15, `β ${beta}`);
  assert.ok((await boxNumber(page, 'decay-numbers', 'Natural period')) > 9, 'period');
  assert.ok(await nonBlankPixels(page, 'chart-decay') > 8000, 'decay chart drawn');
  await page.locator('#analyses').screenshot({ path: path.join(shots, 'analyses-decay.png') });
  await page.click('#decay-use');
  const fitted = hw.decayFit(decayCsv());
  assert.ok(Math.abs(Number(await page.inputValue('#alpha')) - fitted.alpha_per_s) < 1e-6);
  assert.ok(Math.abs(Number(await page.inputValue('#beta')) - fitted.beta_per_rad) < 1e-5);
  await page.waitForFunction((a) => {
    const s = JSON.parse(new URLSearchParams(location.hash.slice(1)).get('s'));
    return Math.abs(s.damping.alpha_per_s - a) < 1e-6;
  }, fitted.alpha_per_s);
  assert.equal(await page.evaluate(() => document.getElementById('alpha').classList.contains('auto')), false);
  // Every chart is still there after switching tabs back.
  await openAnalysis(page, 'gm');
  assert.ok(await nonBlankPixels(page, 'chart-gm-wave') > 8000, 'GM chart redrawn');
  // The results say when the form's case has changed since (here: the damping just written).
  assert.match(await page.textContent('#gm-status'), /inputs changed since/);
  // In still water GM in waves and the Mathieu chart need a wave (the core's table): their
  // buttons wait, each saying why next to it; the results shown are marked out of date.
  await page.check('input[name="sea"][value="still"]');
  assert.equal(await page.isDisabled('#run-gm'), true);
  assert.match(await page.textContent('#run-gm-need'), /^GM in the wave needs a wave: choose a regular wave under Sea\.$/);
  await openAnalysis(page, 'mathieu');
  assert.equal(await page.isDisabled('#run-mathieu'), true);
  assert.equal(await page.isVisible('#run-mathieu-need'), true);
  assert.match(await page.textContent('#run-mathieu-need'), /^The Mathieu chart needs a wave/);
  await page.waitForFunction(() => /inputs changed since/.test(document.getElementById('mathieu-status').textContent));
  await page.locator('#panel-mathieu').screenshot({ path: path.join(shots, 'analyses-mathieu-still-water.png') });
  // Back in a wave they run again.
  await page.check('input[name="sea"][value="wave"]');
  assert.equal(await page.isEnabled('#run-mathieu'), true);
  assert.equal(await page.isHidden('#run-mathieu-need'), true);
  await done();
});

test('a pasted decay record above the core\'s cap is refused before it reaches the box or a worker', { timeout: 60000 }, async () => {
  const { page, done } = await openPage();
  await waitStatus(page, 'Simulation done');
  await openAnalysis(page, 'decay');
  const cap = hw.limits().decay_csv.bytes;
  const r = await page.evaluate((cap) => {
    const t = document.getElementById('decay-csv');
    const line = '0.001,1.2345678901234\n';
    const text = `t_s,roll_deg\n${line.repeat(Math.ceil((cap + 10) / line.length))}`;
    const workers = [];
    const post = Worker.prototype.postMessage;
    Worker.prototype.postMessage = function (m, ...rest) { workers.push(m?.kind); return post.call(this, m, ...rest); };
    const dt = new DataTransfer();
    dt.setData('text/plain', text);
    const ev = new ClipboardEvent('paste', { clipboardData: dt, bubbles: true, cancelable: true });
    t.focus();
    t.dispatchEvent(ev);
    const onPaste = document.getElementById('decay-msg').textContent;
    document.getElementById('run-decay').click();
    return { refused: ev.defaultPrevented, onPaste, value: t.value, workers, invalid: t.getAttribute('aria-invalid') };
  }, cap);
  assert.equal(r.refused, true, 'the paste is stopped');
  assert.equal(r.value, '');
  assert.match(r.onPaste, /^Not pasted: the record is 12\.9 MB: a decay record may be up to 12\.9 MB \(200 000 samples/);
  assert.deepEqual(r.workers, [], 'nothing was sent to a worker');
  assert.equal(r.invalid, 'true');
  // A record typed or dropped in that grows past the cap is refused at Fit, in the page.
  const small = await page.evaluate((cap) => {
    const t = document.getElementById('decay-csv');
    t.value = 'x'.repeat(cap + 1);
    t.dispatchEvent(new Event('input', { bubbles: true }));
    return document.getElementById('decay-msg').textContent;
  }, cap);
  assert.match(small, /resample it/);
  await done();
});

test('analyses on a phone: tabs fit, no sideways scrolling, charts readable', { timeout: 120000 }, async () => {
  const { page, done } = await openPage({ viewport: { width: 390, height: 844 }, scale: 2 });
  await waitStatus(page, 'Simulation done');
  await page.click('#run-gm');
  await waitAnalysis(page, 'gm');
  await openAnalysis(page, 'decay');
  await page.fill('#decay-csv', decayCsv());
  await page.click('#run-decay');
  await waitAnalysis(page, 'decay');
  const width = await page.evaluate(() => document.documentElement.scrollWidth);
  assert.ok(width <= 390, `page is ${width} px wide`);
  assert.ok(await nonBlankPixels(page, 'chart-decay') > 8000, 'decay chart drawn');
  await page.evaluate(() => document.getElementById('analyses').scrollIntoView({ block: 'start' }));
  await page.screenshot({ path: path.join(shots, 'phone-analyses.png') });
  await page.locator('#analyses').screenshot({ path: path.join(shots, 'phone-analyses-decay.png') });
  await done();
});
