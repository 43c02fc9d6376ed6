// End-to-end tests of the sea states in the page (issue 16 item 4), in Debian's Chromium
// against www/ on loopback: the sea choice and its fields from the core's schema (in the
// link, with plain-words messages), a simulation in a sea state drawing the sea's elevation
// at G beside the roll, the probability of a dynamic angle split over the workers' pool
// (histogram, exceedance with its band, the numbers of a direct wasm call with the same
// seed), Cancel stopping every worker of the pool, and the roll statistics. The cases are
// small (few components, no radiation or diffraction, short records) so each run takes
// seconds. Screenshots go to tests/e2e/screenshots/ (gitignored).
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

/** A small sea-state case: 16 components, no radiation or diffraction, a short run. */
const SMALL = {
  sea_state: { spectrum: 'jonswap', hs_m: 4, tp_s: 9, component_count: 16, seed: 7, heading_deg: 180 },
  hydrodynamics: 'none', duration_s: 30, heeling: { lever_m: 0.3 },
};

async function openPage({ viewport = { width: 1366, height: 900 }, hash = '' } = {}) {
  const context = await browser.newContext({ viewport });
  const page = await context.newPage();
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(server.url + hash);
  await page.waitForFunction(() => /^(Ready|Simulation done|Not run)/.test(document.getElementById('status').textContent), null, { timeout: 90000 });
  const done = async () => {
    assert.deepEqual(errors, [], 'no console errors');
    await context.close();
  };
  return { page, errors, done };
}

const linkOf = (scenario, ui = null) => `#s=${encodeURIComponent(JSON.stringify(scenario))}${ui ? `&ui=${encodeURIComponent(JSON.stringify(ui))}` : ''}`;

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

/** Pixels of a canvas within a few levels of the colour `rgb`. */
async function colourPixels(page, id, rgb) {
  return page.evaluate(([id, rgb]) => {
    const c = document.getElementById(id);
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if (Math.abs(d[i] - rgb[0]) < 12 && Math.abs(d[i + 1] - rgb[1]) < 12 && Math.abs(d[i + 2] - rgb[2]) < 12) n++;
    return n;
  }, [id, rgb]);
}

/** Pixels of the band's fill colour (200, 220, 240) in a canvas. */
async function bandPixels(page, id) {
  return page.evaluate((id) => {
    const c = document.getElementById(id);
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if (Math.abs(d[i] - 200) < 4 && Math.abs(d[i + 1] - 220) < 4 && Math.abs(d[i + 2] - 240) < 4) n++;
    return n;
  }, id);
}

test('choosing a sea state in the form: fields from the core, in the link, a plain message, and a simulation draws the sea at G', { timeout: 240000 }, async () => {
  const { page, done } = await openPage();
  await page.check('input[name="sea"][value="irregular"]');
  assert.equal(await page.isVisible('#sea-fields'), true);
  assert.equal(await page.isVisible('#wave-fields'), false);
  // The fields and their defaults are the core's.
  const defaults = Object.fromEntries(hw.schema().fields.filter((f) => f.path.startsWith('sea_state.')).map((f) => [f.path.slice(10), f]));
  assert.equal(await page.inputValue('#sea-state-hs-m'), String(defaults.hs_m.default));
  assert.equal(await page.inputValue('#sea-period'), String(defaults.tp_s.default));
  assert.equal(await page.inputValue('#sea-state-spectrum'), defaults.spectrum.default);
  assert.equal(await page.textContent('#f-sea-state-hs-m .unit'), 'm');
  // Out of range: the limit in words next to the field, and nothing runs.
  await page.fill('#sea-state-hs-m', '45');
  await page.click('#run-simulate');
  const msg = await page.textContent('#sea-state-hs-m-msg');
  assert.match(msg, /must be above 0 and at most 30 m/);
  assert.match(await page.textContent('#status'), /^Not run/);
  // The explicit components: a line that does not read is named.
  await page.selectOption('#sea-state-spectrum', 'components');
  assert.equal(await page.isVisible('#sea-state-components'), true);
  await page.fill('#sea-state-components', '1.5, 0.63\nabc, 1');
  await page.click('#run-simulate');
  assert.match(await page.textContent('#sea-state-components-msg'), /line 2: “abc” is not a number/);
  await page.selectOption('#sea-state-spectrum', 'jonswap');
  await page.fill('#sea-state-hs-m', '4');
  await page.fill('#sea-period', '9');
  await page.fill('#sea-state-component-count', '16');
  await page.fill('#sea-state-seed', '7');
  await page.selectOption('#hydro', 'none');
  await page.fill('#duration', '30');
  // The link carries the sea.
  await page.waitForFunction(() => /sea_state/.test(decodeURIComponent(location.hash)));
  const link = JSON.parse(new URLSearchParams(await page.evaluate(() => location.hash.slice(1))).get('s'));
  assert.equal(link.wave, null);
  assert.deepEqual({ hs: link.sea_state.hs_m, tp: link.sea_state.tp_s, n: link.sea_state.component_count, seed: link.sea_state.seed },
    { hs: 4, tp: 9, n: 16, seed: 7 });
  assert.equal(await page.isVisible('#fig-sea'), false, 'no sea chart before a run in a sea state');
  await page.click('#run-simulate');
  await page.waitForFunction(() => document.getElementById('status').textContent.startsWith('Simulation done'), null, { timeout: 120000 });
  assert.equal(await page.isVisible('#fig-sea'), true);
  // The sea chart is the whole module's: drawn once that module has loaded on the page (its
  // placeholder says "Drawing…" until then; up to 20 s).
  for (let i = 0; i < 100 && await nonBlankPixels(page, 'chart-sea') <= 2000; i++) await page.waitForTimeout(200);
  assert.ok(await nonBlankPixels(page, 'chart-sea') > 2000, 'the sea chart is drawn');
  const sim = await page.evaluate(async () => (await import('./session.js')).session.sim);
  assert.ok(sim.sea_state, 'the run was in the sea state');
  const eta = sim.series.wave_elevation_at_g_m;
  const rms = Math.sqrt(eta.reduce((a, v) => a + v * v, 0) / eta.length);
  assert.ok(rms > 0.3 && rms < 2.5, `the sea at G moves (rms ${rms} m for Hs 4 m)`);
  // The same run through the core in Node: the same dynamic angle.
  const direct = hw.simulate(JSON.parse(JSON.stringify(link)));
  assert.ok(Math.abs(direct.dynamic_angle_deg - sim.dynamic_angle_deg) < 1e-9, `${direct.dynamic_angle_deg} vs ${sim.dynamic_angle_deg}`);
  // The exported chart's caption says the sea.
  const caption = await page.evaluate(async () => {
    const { caseCaption } = await import('./results.js');
    const { session } = await import('./session.js');
    return caseCaption(session.simCase, null, session.sim);
  });
  assert.match(caption, /head sea JONSWAP Hs 4[.,]00 m Tp 9[.,]0 s γ 3[.,]3, 16 components, seed 7/);
  await page.screenshot({ path: path.join(shots, 'sea-simulate-1366.png'), fullPage: false });
  // A reload restores the sea from the link.
  await page.reload();
  await page.waitForFunction(() => document.getElementById('sea-state-seed')?.value === '7');
  assert.equal(await page.isChecked('input[name="sea"][value="irregular"]'), true);
  assert.equal(await page.inputValue('#sea-state-component-count'), '16');
  await done();
});

test('a small probability run on the pool: histogram and exceedance with its band, the numbers of a direct wasm call', { timeout: 300000 }, async () => {
  const { page, done } = await openPage({ hash: linkOf(SMALL, { probability: { onsets: 6, seeds: 2, record_s: 60, confidence: 0.9 } }) });
  await page.click('#tab-prob');
  assert.equal(await page.inputValue('#prob-onsets'), '6', 'the options come from the link');
  const workersBefore = page.workers().length;
  await page.click('#run-prob');
  await page.waitForFunction(() => /^Done in/.test(document.getElementById('prob-status').textContent), null, { timeout: 240000 });
  const shown = await page.evaluate(async () => {
    const { session } = await import('./session.js');
    const p = session.probability;
    return { scenario: p.scenario, options: p.options, result: p.result, workers: p.workers };
  });
  assert.ok(shown.workers >= 2, `split over ${shown.workers} workers`);
  assert.ok(page.workers().length >= workersBefore + 1, 'the pool\'s workers run beside the page\'s');
  const r = shown.result;
  assert.equal(r.dynamic_angle_deg.length, 12);
  assert.deepEqual(r.seeds, [7, 8]);
  // The same options in one call of the core in Node: the same samples and numbers.
  const { part, ...options } = shown.options;
  assert.equal(part, undefined);
  const direct = hw.probability(shown.scenario, options);
  assert.deepEqual(r.t_moment_s, direct.t_moment_s);
  r.dynamic_angle_deg.forEach((a, i) => assert.ok(Math.abs(a - direct.dynamic_angle_deg[i]) < 1e-9, `${i}: ${a} vs ${direct.dynamic_angle_deg[i]}`));
  assert.equal(r.exceedance.length, direct.exceedance.length);
  r.exceedance.forEach((e, i) => {
    const d = direct.exceedance[i];
    assert.equal(e.name, d.name);
    assert.equal(e.exceed, d.exceed);
    assert.ok(Math.abs(e.lower - d.lower) < 1e-12 && Math.abs(e.upper - d.upper) < 1e-12);
    assert.equal(e.confidence, 0.9);
  });
  assert.deepEqual(r.histogram_counts, direct.histogram_counts);
  // The table of the thresholds shows the same numbers.
  const rows = await page.$$eval('#prob-rows tr', (trs) => trs.map((tr) => [...tr.cells].map((c) => c.textContent)));
  const names = rows.map((x) => x[0]);
  for (const n of ['30°', '40°', /^deck edge \d+[.,]\d°$/, /^vanishing \d+[.,]\d°$/]) assert.ok(names.some((x) => (n instanceof RegExp ? n.test(x) : x === n)), `${n} in ${names.join(', ')}`);
  const row30 = rows[names.indexOf('30°')];
  const e30 = direct.exceedance.find((e) => e.name === '30°');
  assert.equal(row30[1], `${e30.exceed} of 12`);
  assert.equal(await page.textContent('#prob-interval-h'), '90 % interval');
  // The charts: the histogram, the exceedance with its shaded band, the convergence.
  for (const id of ['chart-prob-hist', 'chart-prob-exceed', 'chart-prob-conv']) {
    assert.ok(await nonBlankPixels(page, id) > 2000, `${id} drawn`);
  }
  assert.ok(await bandPixels(page, 'chart-prob-exceed') > 500, 'the confidence band is drawn');
  const box = await page.$eval('#prob-numbers', (dl) => dl.textContent);
  assert.match(box, /Samples12 \(6 onsets × 2\)/);
  await page.locator('#panel-prob').screenshot({ path: path.join(shots, 'sea-probability-1366.png') });
  // A change of the sea marks the result out of date.
  await page.fill('#sea-state-seed', '9');
  await page.waitForFunction(() => !document.getElementById('prob-stale').hidden);
  // Without a sea state the button waits and says what to do (the rerun of the stale note too).
  await page.check('input[name="sea"][value="wave"]');
  assert.equal(await page.isDisabled('#run-prob'), true);
  assert.equal(await page.isDisabled('#prob-rerun'), true);
  assert.match(await page.textContent('#run-prob-need'), /needs a sea state: choose “sea state \(irregular\)”/);
  await done();
});

test('Cancel stops every worker of the pool; a long run is priced and asked about first', { timeout: 240000 }, async () => {
  const { page, done } = await openPage({ hash: linkOf(SMALL, { probability: { onsets: 400, seeds: 4, record_s: 3000, confidence: 0.95 } }) });
  await page.click('#tab-prob');
  const before = page.workers().length;
  await page.click('#run-prob');
  // Priced by the core: long, so the page asks.
  await page.waitForSelector('#prob-ask:not([hidden])', { timeout: 60000 });
  assert.match(await page.textContent('#prob-ask-text'), /This run will take about \d+ s on \d workers? \(400 onsets × 4 realisations of 3000 s/);
  await page.click('#prob-ask-yes');
  await page.waitForFunction(() => !document.getElementById('cancel-prob').disabled);
  const during = page.workers().length;
  assert.ok(during >= before + 2, `the pool runs (${before} workers before, ${during} during)`);
  await page.click('#cancel-prob');
  await page.waitForFunction(() => /Cancelled: every worker was stopped/.test(document.getElementById('prob-msg').textContent));
  // Every worker of the pool is gone; the page's own stay.
  for (let i = 0; i < 50 && page.workers().length > before; i++) await page.waitForTimeout(100);
  assert.equal(page.workers().length, before, 'the pool\'s workers were terminated');
  assert.equal(await page.isDisabled('#run-prob'), false);
  assert.equal(await page.isHidden('#prob-progress-box'), true);
  await done();
});

test('roll statistics without the moment in a sea state', { timeout: 240000 }, async () => {
  const scenario = { ...SMALL, initial_heel_deg: 5 };
  const { page, done } = await openPage({ hash: linkOf(scenario, { rollStats: { seeds: 1, record_s: 120 } }) });
  await page.click('#tab-rollstats');
  assert.equal(await page.inputValue('#rs-record'), '120');
  await page.click('#run-rollstats');
  await page.waitForFunction(() => /^Done in/.test(document.getElementById('rollstats-status').textContent), null, { timeout: 200000 });
  const text = await page.textContent('#rollstats-numbers');
  const direct = hw.rollStats(scenario, { seeds: 1, record_s: 120 });
  const shown = direct.weibull.largest_in_an_hour_deg.toLocaleString('en-GB', { minimumFractionDigits: 1, maximumFractionDigits: 1 });
  assert.ok(text.includes(`Largest roll in an hour (Weibull)${shown}`), `${text} has ${shown}`);
  // The chart of the maxima: the observed points (blue at 80 % over white), the Weibull fit (green) and the
  // Rayleigh fit (orange) are drawn, not the placeholder.
  await page.locator('#chart-rollstats').scrollIntoViewIfNeeded();
  assert.ok(await nonBlankPixels(page, 'chart-rollstats') > 3000, 'the roll maxima chart is drawn');
  for (const [name, rgb] of [['observed', [51, 142, 193]], ['Weibull', [0, 158, 115]], ['Rayleigh', [213, 94, 0]]]) {
    assert.ok(await colourPixels(page, 'chart-rollstats', rgb) > 150, `${name} drawn`);
  }
  assert.ok(direct.maxima_deg.length >= 10, `${direct.maxima_deg.length} maxima`);
  await page.locator('#panel-rollstats').screenshot({ path: path.join(shots, 'sea-rollstats-1366.png') });
  await done();
  // On a phone.
  const phone = await openPage({ viewport: { width: 390, height: 844 }, hash: linkOf(scenario, { rollStats: { seeds: 1, record_s: 120 } }) });
  await phone.page.click('#tab-rollstats');
  await phone.page.click('#run-rollstats');
  await phone.page.waitForFunction(() => /^Done in/.test(document.getElementById('rollstats-status').textContent), null, { timeout: 200000 });
  await phone.page.locator('#chart-rollstats').scrollIntoViewIfNeeded();
  assert.ok(await colourPixels(phone.page, 'chart-rollstats', [0, 158, 115]) > 80, 'the Weibull fit drawn on a phone');
  await phone.page.locator('#panel-rollstats').screenshot({ path: path.join(shots, 'sea-rollstats-390.png') });
  await phone.done();
});

test('in a sea state the runs that need a regular wave wait, saying why, from a link too; they run again in a regular wave', { timeout: 240000 }, async () => {
  const blocked = ['run-sweep', 'run-gm', 'run-mathieu'];
  const table = hw.commandSeas();
  for (const [id, command] of [['run-sweep', 'sweep'], ['run-gm', 'gm-wave'], ['run-mathieu', 'mathieu']]) {
    assert.equal(table.find((c) => c.command === command).sea_state, false, `${id}: the core refuses ${command} in a sea state`);
  }
  for (const viewport of [{ width: 1366, height: 900 }, { width: 390, height: 844 }]) {
    // A link with a sea state opens with those buttons disabled.
    const { page, done } = await openPage({ viewport, hash: linkOf(SMALL) });
    assert.equal(await page.isChecked('input[name="sea"][value="irregular"]'), true);
    for (const id of blocked) {
      assert.equal(await page.isDisabled(`#${id}`), true, `${id} disabled`);
      assert.match(await page.getAttribute(`#${id}`, 'aria-describedby'), new RegExp(`${id}-need`));
    }
    assert.equal(await page.isVisible('#run-sweep-need'), true);
    // The form's run bar (always in view) says it short, with the way to the Probability tab.
    assert.equal(await page.textContent('#run-sweep-need'), 'The crest sweep needs a regular wave or still water, not a sea state. Open the Probability tab');
    assert.match(await page.textContent('#run-gm-need'), /^GM in the wave needs a regular wave: .*“Probability \(sea state\)” tab/);
    // The runs a sea state allows are not stopped.
    for (const id of ['run-simulate', 'run-spectrum', 'run-prob', 'run-rollstats']) assert.equal(await page.isEnabled(`#${id}`), true, `${id} enabled`);
    assert.equal(await page.isHidden('#run-prob-need'), true);
    const wide = viewport.width > 700;
    await page.locator('#run-bar').screenshot({ path: path.join(shots, `sea-sweep-disabled-${viewport.width}.png`) });
    await page.click('#tab-gm');
    await page.locator('#panel-gm').screenshot({ path: path.join(shots, `sea-gm-disabled-${viewport.width}.png`) });
    // The note's button opens the Probability tab.
    await page.click('#run-gm-need button');
    assert.equal(await page.getAttribute('#tab-prob', 'aria-selected'), 'true');
    assert.equal(await page.isVisible('#panel-prob'), true);
    // A regular wave: enabled, the reasons gone; a sea state again: disabled again.
    await page.check('input[name="sea"][value="wave"]');
    for (const id of blocked) assert.equal(await page.isEnabled(`#${id}`), true, `${id} enabled in a wave`);
    assert.equal(await page.isHidden('#run-sweep-need'), true);
    await page.check('input[name="sea"][value="irregular"]');
    for (const id of blocked) assert.equal(await page.isDisabled(`#${id}`), true, `${id} disabled again`);
    if (wide) {
      // Still water: the sweep runs, GM in the wave needs a wave.
      await page.check('input[name="sea"][value="still"]');
      assert.equal(await page.isEnabled('#run-sweep'), true);
      assert.match(await page.textContent('#run-gm-need'), /needs a wave: choose a regular wave/);
    }
    await done();
  }
});

test('the radiation choice: memory from a link is priced, runs at once with its fit, and with no radiation coefficients says what to choose', { timeout: 300000 }, async () => {
  const memory = { wave: {}, radiation: 'memory' };
  const est = hw.estimateCost('simulate', memory, null);
  const constant = hw.estimateCost('simulate', { wave: {} }, null);
  // The fit's 46 strip-theory frequencies (1.8 s priced, about 1.1 s measured natively): more
  // than the constant case, less than the page's question (5 s in the page), so it runs.
  assert.ok(est.seconds > constant.seconds + 1, `the fit is priced: ${est.seconds} s against ${constant.seconds} s`);
  assert.ok(est.seconds * 1.3 < 5, `priced ${est.seconds} s: the page would ask`);
  const { page, done } = await openPage({ hash: linkOf(memory) });
  await page.waitForFunction(() => document.getElementById('status').textContent.startsWith('Simulation done'), null, { timeout: 240000 });
  assert.equal(await page.isVisible('#ask-run'), false, 'not asked about');
  assert.equal(await page.inputValue('#radiation'), 'memory', 'the link sets the choice');
  assert.equal(await page.isVisible('#f-radiation'), true);
  assert.match(await page.textContent('#sim-notes'), /radiation memory \(Cummins form\) for heave and pitch/);
  const sim = await page.evaluate(async () => (await import('./session.js')).session.sim);
  const direct = hw.simulate(memory);
  assert.ok(Math.abs(direct.dynamic_angle_deg - sim.dynamic_angle_deg) < 1e-9, `${direct.dynamic_angle_deg} vs ${sim.dynamic_angle_deg}`);
  // No radiation coefficients: the core's refusal in the page's words, next to the choice
  // (which a link keeps as it was given: the form does not change it behind the visitor).
  await page.selectOption('#hydro', 'none');
  await page.click('#run-simulate');
  await page.waitForFunction(() => document.getElementById('radiation-msg').textContent.length > 0, null, { timeout: 60000 });
  assert.match(await page.textContent('#radiation-msg'), /choose strip theory under Radiation and diffraction, or constant radiation forces/);
  await page.selectOption('#radiation', 'constant');
  await page.waitForFunction(() => /"radiation":"constant"/.test(decodeURIComponent(location.hash)));
  await done();
});
