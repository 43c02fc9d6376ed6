// End-to-end tests of issue 29 (the page, round 3): a result always belongs to the case on
// the form, every result can be downloaded, the serve path serves the model's pages, plain
// words, headlines from their own rows, help beside the field, nothing left "checking…", the
// sea state's plausibility next to its fields. Debian's Chromium against www/ on loopback;
// HEELWAVE_WWW runs them against another copy of the page (an older one, to see them fail).
// Screenshots (desktop 1366×900, phone 390×844) go to tests/e2e/screenshots/.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import fs from 'node:fs';
import http from 'node:http';
import { spawn } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { serve } from './serve.mjs';
import { launchChromium, loadModule } from './harness.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const root = path.resolve(here, '../..');
const www = path.resolve(process.env.HEELWAVE_WWW || path.join(root, 'www'));
const shots = path.join(here, 'screenshots');
const DESKTOP = { width: 1366, height: 900 };
const PHONE = { width: 390, height: 844 };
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

async function openPage({ viewport = DESKTOP, url = server.url, init = null } = {}) {
  const context = await browser.newContext({ viewport, acceptDownloads: true });
  if (init) await context.addInitScript(init.fn, init.arg);
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  await page.goto(url);
  const done = async () => {
    assert.deepEqual(errors, [], 'no console errors');
    await context.close();
  };
  return { page, context, done };
}

const waitStatus = (page, prefix, timeout = 90000) => page.waitForFunction(
  (p) => document.getElementById('status').textContent.startsWith(p), prefix, { timeout },
);
const shot = (page, name) => page.screenshot({ path: path.join(shots, `${name}.png`) });

/** The cells of one CSV line (quoted cells with doubled quotes). */
function csvCells(line) {
  const out = [];
  const re = /("(?:[^"]|"")*"|[^,]*)(,|$)/g;
  for (let m; (m = re.exec(line)) && m[0] !== '';) {
    out.push(m[1].startsWith('"') ? m[1].slice(1, -1).replace(/""/g, '"') : m[1]);
    if (m[2] === '') break;
  }
  return out;
}

/** The text of a download the page offers on clicking `selector`. */
async function download(page, selector) {
  const [d] = await Promise.all([page.waitForEvent('download'), page.click(selector)]);
  const file = await d.path();
  return { name: d.suggestedFilename(), text: fs.readFileSync(file, 'utf8') };
}

// ---------------------------------------------------------------- 1

test('1. a run that fails voids every number, banner, chart and download of the case before', { timeout: 240000 }, async () => {
  const { page, done } = await openPage();
  await waitStatus(page, 'Simulation done');
  const before = await page.textContent('#results');
  const angle = /dynamic angle ([\d.]+)°/.exec(await page.textContent('#status'))[1];
  assert.ok(before.includes(angle), `the Results card shows ${angle}°`);
  assert.equal(await page.isDisabled('#dl-csv'), false);
  // Another ship from its dimensions, with radiation memory but no radiation coefficients
  // to fit it to: the core refuses the run. (This test first used the cargo form with strip
  // theory, which the core refused until issue 26 made strip theory cut every form.)
  await page.selectOption('#hull', 'dimensions');
  await page.selectOption('#hull-spec-form', 'cargo');
  for (const [id, v] of [['lpp-m', '120'], ['beam-m', '20'], ['draft-m', '7'], ['depth-m', '10'], ['block-coefficient', '0.7'], ['midship-coefficient', '0.97']]) {
    await page.fill(`#hull-spec-${id}`, v);
  }
  await page.selectOption('#hydro', 'none');
  await page.selectOption('#radiation', 'memory');
  await page.waitForTimeout(400);
  await page.click('#run-simulate');
  await page.waitForFunction(() => !document.getElementById('run-simulate').disabled
    && document.getElementById('status').classList.contains('error'), null, { timeout: 180000 });
  assert.match(await page.textContent('#status'), /^Not run: /);
  const results = await page.evaluate(() => document.getElementById('results').innerText);
  assert.ok(!results.includes(`${angle}°`) && !/\b29\.0\b/.test(results), `no number of the earlier ship: ${results}`);
  assert.doesNotMatch(results, /study mode/);
  assert.equal(await page.isHidden('#capsize-banner'), true);
  assert.equal(await page.textContent('#sim-numbers'), '');
  assert.match(await page.textContent('#results-empty'), /^No result for the inputs on the form: /);
  assert.equal(await page.isDisabled('#dl-csv'), true, 'no time series of another case');
  for (const id of ['chart-roll', 'chart-motions', 'chart-profile']) {
    assert.ok(await page.getAttribute(`#${id}`, 'data-empty'), `${id} shows its placeholder`);
  }
  await shot(page, 'r3-1-void-desktop');
  await page.setViewportSize(PHONE);
  await page.locator('#results').scrollIntoViewIfNeeded();
  await shot(page, 'r3-1-void-phone');
  await done();
});

// ---------------------------------------------------------------- 2

test('2. probability and roll statistics download as CSV and in the JSON, with the scenario of each', { timeout: 300000 }, async () => {
  const { page, done } = await openPage();
  await waitStatus(page, 'Simulation done');
  await page.check('input[name="sea"][value="irregular"]');
  await page.fill('#sea-state-hs-m', '4');
  await page.fill('#sea-period', '9');
  await page.fill('#sea-state-component-count', '16');
  await page.fill('#heel0', '3');
  await page.selectOption('#hydro', 'none');
  await page.click('#analyses summary').catch(() => {});
  await page.click('#tab-prob');
  await page.fill('#prob-onsets', '4');
  await page.fill('#prob-seeds', '1');
  await page.fill('#prob-record', '120');
  await page.click('#run-prob');
  await page.waitForFunction(() => /^Done/.test(document.getElementById('prob-status').textContent), null, { timeout: 240000 });
  const p = await download(page, '#dl-prob-csv');
  assert.equal(p.name, 'heelwave-probability.csv');
  const scenario = JSON.parse(csvCells(p.text.split('\n')[1])[1]);
  assert.equal(scenario.sea_state.hs_m, 4);
  const direct = hw.probability(scenario, { onsets: 4, seeds: 1, record_s: 120, confidence: 0.95, thresholds_deg: [], downflooding_deg: null });
  const sections = p.text.trim().split('\n\n');
  assert.equal(sections.length, 4, 'the case, the samples, the exceedance table, the convergence');
  const samples = sections[1].split('\n');
  assert.match(samples[0], /^sample,seed,onset_index,t_moment_s,roll_at_onset_deg,dynamic_angle_deg,capsized,without_peak$/);
  assert.equal(samples.length - 1, direct.dynamic_angle_deg.length);
  samples.slice(1).forEach((line, i) => assert.equal(Number(line.split(',')[5]), direct.dynamic_angle_deg[i]));
  const ex = sections[2].split('\n');
  assert.match(ex[0], /^threshold,threshold_deg,exceed,n,probability,lower,upper,confidence$/);
  assert.equal(ex.length - 1, direct.exceedance.length);
  assert.ok(sections[3].startsWith('threshold,threshold_deg,n,probability,lower,upper'));
  // Roll statistics.
  await page.click('#tab-rollstats');
  await page.fill('#rs-seeds', '1');
  await page.fill('#rs-record', '300');
  await page.click('#run-rollstats');
  await page.waitForFunction(() => /^Done/.test(document.getElementById('rollstats-status').textContent)
    || document.getElementById('rollstats-msg').textContent, null, { timeout: 240000 });
  assert.equal(await page.textContent('#rollstats-msg'), '');
  const rs = await download(page, '#dl-rollstats-csv');
  const rsSections = rs.text.trim().split('\n\n');
  assert.equal(rsSections.length, 3);
  assert.match(rsSections[1], /^fit,shape,scale_deg,largest_in_an_hour_deg\n"rayleigh",/);
  assert.ok(rsSections[2].split('\n').length > 10, 'the roll maxima');
  const json = JSON.parse((await download(page, '#dl-json')).text);
  assert.equal(json.probability.scenario.sea_state.hs_m, 4);
  assert.deepEqual(json.probability.result.dynamic_angle_deg, direct.dynamic_angle_deg);
  assert.equal(json.roll_stats.options.record_s, 300);
  assert.equal(json.roll_stats.scenario.initial_heel_deg, 3);
  assert.ok(json.roll_stats.result.maxima_deg.length > 10);
  await page.locator('#panel-rollstats').screenshot({ path: path.join(shots, 'r3-2-rollstats-download.png') });
  await done();
});

// ---------------------------------------------------------------- 3

/** GET `url`: {status, body}. */
const get = (url) => new Promise((resolve, reject) => {
  http.get(url, (res) => {
    let body = '';
    res.setEncoding('utf8');
    res.on('data', (d) => { body += d; });
    res.on('end', () => resolve({ status: res.statusCode, body }));
  }).on('error', reject);
});

test('3. the README\'s serve command serves the help and model pages the page links to', { timeout: 600000 }, async () => {
  const port = 8182 + Math.floor(Math.random() * 50);
  // A fresh checkout has no rendered model page: serve.sh must make it.
  fs.rmSync(path.join(root, 'www/model.html'), { force: true });
  // HEELWAVE_SERVE_SH: another serve script (an older one, to see the test fail on it).
  const child = spawn(path.resolve(root, process.env.HEELWAVE_SERVE_SH || 'scripts/serve.sh'), [], {
    env: { ...process.env, HEELWAVE_PORT: String(port) }, detached: true, stdio: ['ignore', 'pipe', 'pipe'],
  });
  let log = '';
  child.stdout.on('data', (d) => { log += d; });
  child.stderr.on('data', (d) => { log += d; });
  try {
    const url = `http://127.0.0.1:${port}/`;
    const t0 = Date.now();
    for (;;) {
      try { if ((await get(url)).status === 200) break; } catch (e) { /* not up yet */ }
      assert.ok(child.exitCode === null, `serve.sh ended: ${log.slice(-2000)}`);
      assert.ok(Date.now() - t0 < 540000, 'serve.sh serves within 9 min');
      await new Promise((r) => { setTimeout(r, 1000); });
    }
    // Every link into the model the page makes (its HTML, its scripts, the glossary).
    const sources = fs.readdirSync(path.join(root, 'www')).filter((f) => /\.(js|html)$/.test(f))
      .map((f) => fs.readFileSync(path.join(root, 'www', f), 'utf8')).join('\n');
    const { TERMS } = await import(path.join(root, 'www/glossary.js'));
    const anchors = new Set([...sources.matchAll(/model\.html#([a-z0-9-]+)/g)].map((m) => m[1]));
    for (const t of TERMS) if (t[2]) anchors.add(t[2]);
    assert.ok(anchors.size > 5, `${anchors.size} sections linked`);
    const model = await get(`${url}model.html`);
    assert.equal(model.status, 200, 'model.html is served');
    const missing = [...anchors].filter((a) => !model.body.includes(`id="${a}"`));
    assert.deepEqual(missing, [], 'every section the page links to is in model.html');
    // The page's own links in a browser, after its start-up.
    const page = await browser.newPage();
    await page.goto(url);
    await page.waitForFunction(() => document.querySelectorAll('#glossary a[href^="model.html"]').length > 0, null, { timeout: 60000 });
    const hrefs = await page.evaluate(() => [...new Set([...document.querySelectorAll('a[href^="model.html"]')].map((a) => a.getAttribute('href')))]);
    for (const h of hrefs) assert.equal((await get(`${url}${h.split('#')[0]}`)).status, 200, h);
    await page.goto(`${url}model.html#the-probability-of-a-dynamic-angle`);
    await page.screenshot({ path: path.join(shots, 'r3-3-model-served.png') });
    await page.close();
  } finally {
    try { process.kill(-child.pid, 'SIGTERM'); } catch (e) { /* already gone */ }
  }
});

// ---------------------------------------------------------------- 4

test('4. a core message reaches the page in the form\'s words: no field path, no backtick', { timeout: 120000 }, async () => {
  const { page, done } = await openPage();
  await waitStatus(page, 'Simulation done');
  await page.fill('#kg', '-3');
  await page.click('#run-simulate');
  await page.waitForFunction(() => document.getElementById('kg-msg').textContent !== '', null, { timeout: 30000 });
  const kg = await page.textContent('#kg-msg');
  assert.doesNotMatch(kg, /`|loading\.|kg_m/);
  // The wind cause without its windage: the core's message names the fields in words.
  await page.fill('#kg', '');
  await page.selectOption('#moment-by', 'wind');
  await page.waitForFunction(() => [...document.querySelectorAll('.inputs .msg')].some((m) => m.textContent), null, { timeout: 30000 });
  await page.click('#run-simulate');
  await page.waitForTimeout(1500);
  const shown = await page.evaluate(() => [...document.querySelectorAll('.msg, #status, #criteria-verdict, #results-empty')]
    .map((m) => m.textContent).filter(Boolean).join('\n'));
  assert.doesNotMatch(shown, /`|\b[a-z]+_[a-z0-9_]+\b|\b(criteria|heeling|loading|wave|sea_state)\.[a-z]/, shown);
  await shot(page, 'r3-4-plain-words');
  await done();
});

// ---------------------------------------------------------------- 5

test('5. the criteria headline counts the rows it sits on; a guided case\'s text is the core\'s numbers of its chart', { timeout: 300000 }, async () => {
  const { page, done } = await openPage();
  await page.waitForFunction(() => Number(document.getElementById('criteria-card').dataset.seq || 0) > 0, null, { timeout: 90000 });
  const verdict = await page.textContent('#criteria-verdict');
  const cells = await page.$$eval('#criteria-rows tr:not(.group) td:last-child', (tds) => tds.map((t) => t.textContent));
  const passing = cells.filter((c) => c === 'pass').length;
  const other = cells.filter((c) => /the other way passes/.test(c)).length;
  if (/^PASSES/.test(verdict)) {
    assert.match(verdict, new RegExp(`${passing} of ${cells.length} rows pass`), verdict);
    if (other) assert.match(verdict, new RegExp(`${other} rows? (is a way|are ways) of a criterion that its other way meets`), verdict);
    else assert.doesNotMatch(verdict, /other way/);
    assert.doesNotMatch(verdict, /Every criterion checked passes/);
  }
  await page.locator('#criteria-card').screenshot({ path: path.join(shots, 'r3-5-criteria-headline.png') });
  // The following-sea sweep of Fig. 15: the text says where the chart peaks.
  await waitStatus(page, 'Simulation done');
  await page.click('#guided > summary');
  await page.click('#guided-following');
  await page.waitForFunction(() => /heelwave:/.test(document.getElementById('guided-following-result').textContent), null, { timeout: 240000 });
  const line = await page.textContent('#guided-following-result');
  const m = /largest dynamic angle ([\d.]+)° .*with the crest at x\/Lpp = ([\d.]+)/.exec(line);
  assert.ok(m, line);
  // The sweep's own summary (from the same result as the chart) agrees.
  const big = await page.evaluate(() => [...document.querySelectorAll('#sweep-numbers div')].map((d) => d.textContent).find((t) => t.startsWith('Largest')));
  const b = /crest at ([\d.]+)\)([\d.]+)°/.exec(big);
  assert.equal(b[1], m[2], `${big} vs ${line}`);
  assert.ok(Math.abs(Number(b[2]) - Number(m[1])) <= 0.05, `${big} vs ${line}`);
  const look = await page.textContent('#guided-list li:nth-child(4) .info');
  assert.doesNotMatch(look, /crest amidships.*exceeds/, 'no claim the numbers may not bear out');
  await page.locator('#guided').screenshot({ path: path.join(shots, 'r3-5-guided.png') });
  await done();
});

// ---------------------------------------------------------------- 6

const rect = (page, sel) => page.evaluate((sel) => {
  const r = document.querySelector(sel).getBoundingClientRect();
  return { top: r.top, bottom: r.bottom, left: r.left, right: r.right };
}, sel);

test('6. help opens beside its field, under its message, with a way back; on a phone the message stays above the Run bar', { timeout: 120000 }, async () => {
  for (const [name, viewport] of [['desktop', DESKTOP], ['phone', PHONE]]) {
    const { page, done } = await openPage({ viewport });
    await waitStatus(page, 'Simulation done');
    // A bad value and the field's "?": the help sits under the message, which stays visible.
    await page.fill('#kg', 'abc');
    await page.waitForFunction(() => /not a number/.test(document.getElementById('kg-msg').textContent));
    const scrollBefore = await page.evaluate(() => window.scrollY);
    await page.click('label[for="kg"] a.term');
    await page.waitForSelector('#term-pop');
    assert.equal(await page.evaluate(() => document.getElementById('term-pop').closest('.field')?.querySelector('#kg') !== null), true, 'the help is in the field of KG');
    const msg = await rect(page, '#kg-msg');
    const pop = await rect(page, '#term-pop');
    assert.ok(pop.top >= msg.bottom - 0.5, `the help (top ${pop.top}) is under the message (bottom ${msg.bottom})`);
    assert.ok(Math.abs((await page.evaluate(() => window.scrollY)) - scrollBefore) < 600, 'no jump down the page');
    assert.match(await page.textContent('#term-pop'), /KG/);
    await shot(page, `r3-6-help-in-place-${name}`);
    await page.click('#term-pop button');
    assert.equal(await page.$('#term-pop'), null, 'Back closes it');
    assert.equal(await page.evaluate(() => document.activeElement?.matches('label[for="kg"] a.term')), true, 'and goes back to the link');
    await page.fill('#kg', '');
    if (name === 'phone') {
      // A field just above the sticky Run bar: its message must not end under the bar.
      await page.evaluate(() => {
        const el = document.getElementById('heel0');
        const bar = document.getElementById('run-bar').getBoundingClientRect();
        window.scrollBy(0, el.getBoundingClientRect().bottom - bar.top + 2);
      });
      await page.focus('#heel0');
      await page.fill('#heel0', '500');
      await page.waitForFunction(() => document.getElementById('heel0-msg').textContent !== '');
      await page.waitForTimeout(300);
      const m = await rect(page, '#heel0-msg');
      const bar = await rect(page, '#run-bar');
      assert.ok(m.bottom <= bar.top + 0.5, `the message (bottom ${m.bottom}) is above the Run bar (top ${bar.top})`);
      await shot(page, 'r3-6-phone-message-above-run-bar');
    }
    await done();
  }
});

// ---------------------------------------------------------------- 7

test('7. a stored bad value opens with its field marked and nothing left checking', { timeout: 120000 }, async () => {
  // KG above the deck, in the schema's range: only the core refuses it.
  const scenario = { loading: { kg_m: 20 } };
  const hash = `#s=${encodeURIComponent(JSON.stringify(scenario))}`;
  for (const [name, viewport] of [['desktop', DESKTOP], ['phone', PHONE]]) {
    const { page, done } = await openPage({
      viewport, url: `${server.url}`,
      init: { fn: (h) => { if (!sessionStorage.getItem('seeded')) { localStorage.setItem('heelwave.case.v1', h); sessionStorage.setItem('seeded', '1'); } }, arg: hash },
    });
    await page.waitForFunction(() => document.getElementById('kg').getAttribute('aria-invalid') === 'true', null, { timeout: 60000 });
    assert.match(await page.textContent('#kg-msg'), /above the deck/);
    // Within 15 s every "checking" and "computing" state has ended in a result or a reason.
    await page.waitForFunction(() => !document.querySelector('.verdict-line.busy, #status.busy, .ana-status.busy')
      && !/Computing|Checking/.test(document.getElementById('chart-gz').dataset.empty || ''), null, { timeout: 15000 });
    assert.match(await page.textContent('#criteria-verdict'), /not checked, because/);
    assert.match(await page.getAttribute('#chart-gz', 'data-empty'), /not computed, because/);
    assert.match(await page.textContent('#hydro-table'), /Not computed, because/);
    await shot(page, `r3-7-stored-bad-${name}`);
    await done();
  }
});

// ---------------------------------------------------------------- 8

test('8. a sea state of Hs 30 m at Tp 10 s gets the core\'s breaking-limit message by its fields, before and at Run, and nothing runs', { timeout: 180000 }, async () => {
  // The core holds a sea to the regular wave's breaking limit (Hs/λp against 1/7: λp = 156 m
  // at Tp 10 s, so Hs 30 m is 0.192). Its statics (hydrostatics resolve the whole scenario)
  // refuse it after the change, before any Run, and the page says so in its words by the
  // Hs field; Run is refused by the core with the same message, and no result appears.
  const plain = (t) => {
    assert.match(t, /^This sea would break: its steepness Hs\/λp = 30 m \/ 156 m = 0\.192 \(λp the wave length at the peak period 10 s\) is over the breaking limit 1\/7 \(0\.143\)\. Enter a lower Hs or a longer period\.$/, t);
    assert.doesNotMatch(t, /`|sea_state|hs_m|tp_s|omega_\w+|_rad_s/, t);
  };
  const seaMsg = (page) => page.evaluate(() => ['sea-state-hs-m-msg', 'sea-period-msg']
    .map((id) => document.getElementById(id).textContent).filter(Boolean).join(' '));
  for (const [name, viewport] of [['desktop', DESKTOP], ['phone', PHONE]]) {
    const { page, done } = await openPage({ viewport });
    await waitStatus(page, 'Simulation done');
    await page.check('input[name="sea"][value="irregular"]');
    await page.fill('#sea-state-hs-m', '30');
    await page.fill('#sea-period', '10');
    // Before Run: the message by the field, the field marked, no "Ready" in the status line.
    await page.waitForFunction(() => /break/.test(document.getElementById('sea-state-hs-m-msg').textContent), null, { timeout: 30000 });
    plain(await seaMsg(page));
    assert.equal(await page.getAttribute('#sea-state-hs-m', 'aria-invalid'), 'true');
    assert.match(await page.getAttribute('#sea-state-hs-m-msg', 'title'), /^heelwave core: scenario field `sea_state\.hs_m` = 30: gives a significant steepness/);
    assert.doesNotMatch(await page.textContent('#status'), /^Ready/);
    await page.locator('#f-sea-state-hs-m').scrollIntoViewIfNeeded();
    await shot(page, `r3-8-sea-breaking-${name}`);
    // Run: refused, the same words by the field and in the status line, no result.
    await page.click('#run-simulate');
    await page.waitForFunction(() => !document.getElementById('run-simulate').disabled
      && /^Not run: /.test(document.getElementById('status').textContent), null, { timeout: 60000 });
    plain((await page.textContent('#status')).replace(/^Not run: /, ''));
    plain(await seaMsg(page));
    assert.equal(await page.textContent('#sim-numbers'), '', 'no result of the refused sea');
    assert.match(await page.textContent('#results-empty'), /^No result for the inputs on the form: /);
    assert.equal(await page.isDisabled('#dl-csv'), true);
    if (name === 'phone') {
      // The message stays above the sticky Run bar.
      await page.locator('#sea-state-hs-m').scrollIntoViewIfNeeded();
      const m = await rect(page, '#sea-state-hs-m-msg');
      const bar = await rect(page, '#run-bar');
      assert.ok(m.bottom <= bar.top + 0.5, `the message (bottom ${m.bottom}) is above the Run bar (top ${bar.top})`);
    }
    await shot(page, `r3-8-sea-breaking-run-${name}`);
    // A sea that does not break clears the message.
    await page.fill('#sea-state-hs-m', '4');
    await page.waitForFunction(() => document.getElementById('sea-state-hs-m-msg').textContent === '', null, { timeout: 30000 });
    await done();
  }
});

// ---------------------------------------------------------------- 9

test('9. probability progress from the first second, and an estimate within 1.5× of the run', { timeout: 300000 }, async () => {
  const { page, done } = await openPage();
  await waitStatus(page, 'Simulation done');
  await page.check('input[name="sea"][value="irregular"]');
  await page.fill('#sea-state-hs-m', '4');
  await page.fill('#sea-period', '9');
  await page.fill('#sea-state-component-count', '24');
  await page.fill('#heel0', '3');
  await page.selectOption('#hydro', 'none');
  await page.click('#tab-prob');
  await page.fill('#prob-onsets', '8');
  await page.fill('#prob-seeds', '2');
  await page.fill('#prob-record', '300');
  await page.click('#run-prob');
  // A run of more than a few seconds is asked about first: its question gives the estimate.
  await page.waitForFunction(() => !document.getElementById('prob-ask').hidden
    || /s of about \d+ s/.test(document.getElementById('prob-progress-label').textContent), null, { timeout: 60000 });
  if (await page.isVisible('#prob-ask')) {
    assert.match(await page.textContent('#prob-ask-text'), /about \d+ s/);
    await page.click('#prob-ask-yes');
  }
  const clicked = Date.now();
  await page.waitForFunction(() => /s of about \d+ s/.test(document.getElementById('prob-progress-label').textContent), null, { timeout: 5000 });
  assert.ok(Date.now() - clicked < 1500, 'the progress line is there within the first second');
  const first = await page.evaluate(() => ({ label: document.getElementById('prob-progress-label').textContent, bar: document.getElementById('prob-progress').value }));
  // The line every half second until the end: it must move from the start (the record's share
  // before any onset can be done) and never stand still for long (no stall between the
  // realisations), and once measured say the time left from this run.
  const samples = [];
  for (;;) {
    const s = await page.evaluate(() => ({
      hidden: document.getElementById('prob-progress-box').hidden,
      label: document.getElementById('prob-progress-label').textContent,
      t: performance.now(),
    }));
    if (s.hidden) break;
    samples.push(s);
    if (samples.length === 2) await shot(page, 'r3-9-probability-record-desktop');
    await page.waitForTimeout(500);
    assert.ok(samples.length < 600, 'the run ends');
  }
  const progressOf = (l) => { const m = /^(\d+) of \d+ onsets(?: · simulating the sea’s record (\d+) of \d+: (\d+) %)?/.exec(l); return m ? [Number(m[1]), Number(m[2] ?? 0), Number(m[3] ?? 0)] : null; };
  const moved = samples.map((x) => progressOf(x.label));
  assert.ok(moved.every(Boolean), `every line reads its progress: ${samples.map((x) => x.label).join(' | ')}`);
  const early = samples.filter((x) => x.t - samples[0].t < 3000).map((x) => progressOf(x.label));
  assert.ok(early.some(([d, , pct]) => d > 0 || pct > 0), `progress within the first 3 s: ${samples.slice(0, 6).map((x) => x.label).join(' | ')}`);
  // Never more than 4 s without the onsets or the record's share moving.
  let last = samples[0];
  for (const x of samples) {
    if (x.label.replace(/ · \d+ s.*$/, '') !== last.label.replace(/ · \d+ s.*$/, '')) last = x;
    assert.ok(x.t - last.t < 4000, `no stall: "${last.label}" for ${((x.t - last.t) / 1000).toFixed(1)} s`);
  }
  assert.ok(samples.some((x) => /s left \(measured on this run\)/.test(x.label)), 'the time left is measured on the run');
  assert.match(first.label, /about \d+ s \(the core’s estimate/, 'the first estimate says its basis');
  const statusAt = await page.textContent('#prob-status');
  assert.match(statusAt, /^Done in ([\d.]+) s/, await page.textContent('#prob-msg'));
  const measured = Number(/^Done in ([\d.]+) s/.exec(statusAt)[1]);
  const said = Number(/about (\d+) s/.exec(first.label)[1]);
  assert.ok(measured / said < 1.5 && said / measured < 1.5, `estimated about ${said} s, took ${measured} s`);
  await page.locator('#panel-prob').screenshot({ path: path.join(shots, 'r3-9-probability-done.png') });
  await done();
});

// ---------------------------------------------------------------- issue 26: the damping
test('the roll damping a run used is shown beside the roll: the hull file\'s, or Ikeda\'s estimate for a ship from its dimensions', { timeout: 240000 }, async () => {
  const { page, done } = await openPage();
  await waitStatus(page, 'Simulation done');
  // Beside the roll numbers, not folded away under "More about this run".
  assert.ok(await page.isVisible('#sim-damping'), 'the damping line is on screen with the roll');
  assert.match(await page.textContent('#sim-damping'), /the hull file’s α and β/);
  await page.selectOption('#hull', 'dimensions');
  await page.selectOption('#hull-spec-form', 'cargo');
  for (const [id, v] of [['lpp-m', '120'], ['beam-m', '20'], ['draft-m', '7'], ['depth-m', '10'], ['block-coefficient', '0.7'], ['midship-coefficient', '0.9899']]) {
    await page.fill(`#hull-spec-${id}`, v);
  }
  // Until the new hull's statics land, the DTMB 5415's hydrostatics are dimmed, not shown as
  // this form's.
  assert.ok(await page.evaluate(() => document.getElementById('hydro-card').classList.contains('is-stale')), 'the earlier hull\'s hydrostatics are dimmed');
  await page.selectOption('#hydro', 'none');
  await page.waitForTimeout(400);
  await page.click('#run-simulate');
  await page.waitForFunction(() => !document.getElementById('run-simulate').disabled
    && /^Simulation done/.test(document.getElementById('status').textContent), null, { timeout: 180000 });
  assert.ok(await page.isVisible('#sim-damping'));
  await page.waitForFunction(() => !document.getElementById('hydro-card').classList.contains('is-stale')
    && /cargo/.test(document.getElementById('hull-name').textContent), null, { timeout: 60000 });
  const more = await page.textContent('#sim-damping');
  assert.match(more, /Ikeda/, more);
  const alpha = Number(/α ([\d.]+) per second/.exec(more)?.[1]);
  assert.ok(alpha > 0, `a nonzero α: ${more}`);
  assert.match(more, /β [\d.]+ per radian/, more);
  // The shares are the core's components' (the same run's `damping` in the JSON), whole
  // percentages adding up to 100.
  const pcts = [...more.matchAll(/(\d+) %/g)].map((m) => Number(m[1]));
  assert.ok(/eddies \d+ %/.test(more) && /friction \d+ %/.test(more), more);
  assert.equal(pcts.reduce((a, b) => a + b, 0), 100, more);
  await page.locator('#sim-damping').scrollIntoViewIfNeeded();
  await shot(page, 'r3-damping-desktop');
  await page.setViewportSize(PHONE);
  await page.locator('#sim-damping').scrollIntoViewIfNeeded();
  await shot(page, 'r3-damping-phone');
  await done();
});

test('any heading: a link\'s beam sea opens as a beam sea and runs with its note, another angle can be typed, a sea state refuses an oblique heading by the heading', { timeout: 300000 }, async () => {
  const beam = { wave: { omega_rad_s: 0.6283, steepness: 0.01, height_m: null, heading_deg: 90 }, duration_s: 40 };
  const { page, done } = await openPage({ url: `${server.url}#s=${encodeURIComponent(JSON.stringify(beam))}` });
  await page.waitForFunction(() => document.querySelector('input[name="heading"][value="90"]')?.checked, null, { timeout: 60000 });
  await waitStatus(page, 'Simulation done', 180000);
  const notes = await page.textContent('#sim-notes');
  assert.match(notes, /beam sea from starboard/, notes);
  assert.match(notes, /sway and yaw restrained/, notes);
  // The roll of a beam sea is the waves' own: the ship rolls with no heeling moment too.
  await page.locator('#heading-group').scrollIntoViewIfNeeded();
  await shot(page, 'r3-heading-desktop');
  // Another angle, typed: it is the run's heading and the link's.
  await page.fill('#heading-other', '-60');
  await page.waitForFunction(() => document.querySelector('input[name="heading"][value="other"]').checked);
  await page.waitForFunction(() => /heading_deg%22%3A-60|heading_deg":-60/.test(decodeURIComponent(location.hash)) || /"heading_deg":-60/.test(decodeURIComponent(location.hash)), null, { timeout: 30000 });
  // Out of the core's range: its message by the heading, nothing runs.
  await page.fill('#heading-other', '400');
  await page.waitForFunction(() => /must be/.test(document.getElementById('heading-other-msg').textContent), null, { timeout: 30000 });
  await page.fill('#heading-other', '-60');
  // A sea state at an oblique heading: the core's refusal lands by the heading.
  await page.check('input[name="sea"][value="irregular"]');
  await page.check('input[name="heading"][value="90"]');
  await page.click('#run-simulate');
  await page.waitForFunction(() => document.getElementById('heading-msg').textContent.length > 0, null, { timeout: 60000 });
  const msg = await page.textContent('#heading-msg');
  assert.doesNotMatch(msg, /`|scenario field/, msg);
  await page.setViewportSize(PHONE);
  await page.locator('#heading-group').scrollIntoViewIfNeeded();
  await shot(page, 'r3-heading-phone');
  await done();
});
