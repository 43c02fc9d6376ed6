// End-to-end test of the built site (scripts/build-site.sh): served under a sub-path as a
// static host would (http://127.0.0.1:PORT/heelwave/, Cache-Control max-age as on GitHub
// Pages), installable (manifest and icons), working offline after the first visit (the
// service worker), and replaced by a newer build only after the user accepts the prompt.
// Debian's Chromium through playwright-core; no downloaded browser.
//
// Needs two builds of the same sources: HEELWAVE_SITE (default dist/site) and
// HEELWAVE_SITE_NEXT (default target/site-next, built with another HEELWAVE_BUILD_ID);
// scripts/test.sh makes both.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import crypto from 'node:crypto';
import os from 'node:os';
import path from 'node:path';
import fs from 'node:fs';
import { fileURLToPath } from 'node:url';
import { serve } from './serve.mjs';
import { launchChromium, loadModule } from './harness.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const root = path.resolve(here, '../..');
const site = path.resolve(root, process.env.HEELWAVE_SITE || 'dist/site');
const next = path.resolve(root, process.env.HEELWAVE_SITE_NEXT || 'target/site-next');
const shots = path.join(here, 'screenshots');
const BASE = '/heelwave/';
let server, browser, hw, build1, build2;

const readBuild = (dir) => JSON.parse(fs.readFileSync(path.join(dir, 'build.json'), 'utf8'));

before(async () => {
  for (const dir of [site, next]) {
    assert.ok(fs.existsSync(path.join(dir, 'build.json')), `${dir}: build it first (scripts/build-site.sh; see scripts/test.sh)`);
  }
  build1 = readBuild(site);
  build2 = readBuild(next);
  assert.notEqual(build1.id, build2.id, 'the two builds need different ids');
  // The reference numbers come from the module as cargo and wasm-bindgen leave it (www/pkg),
  // so the site's module (through wasm-opt) is checked against it too.
  const pkg = path.join(root, 'www/pkg');
  hw = await loadModule(pkg);
  fs.mkdirSync(shots, { recursive: true });
  server = await serve(site, { base: BASE, maxAge: 600 });
  browser = await launchChromium();
});

after(async () => {
  await browser?.close();
  await server?.close();
});

test('the site folder holds every file the service worker precaches, with their hashes', () => {
  const sw = fs.readFileSync(path.join(site, 'sw.js'), 'utf8');
  const stamped = /^const BUILD = (\{.*\});$/m.exec(sw);
  assert.ok(stamped, 'sw.js carries the stamped BUILD line');
  const inSw = JSON.parse(stamped[1]);
  assert.equal(inSw.id, build1.id);
  const urls = inSw.files.map((f) => f.url);
  for (const need of ['index.html', 'app.js', 'engine.js', 'worker.js', 'sw-client.js', 'style.css', 'update.css',
    'frame-guard.js', 'form.js', 'messages.js', 'runs.js', 'results.js', 'downloads.js', 'session.js', 'schema.js',
    'units.js', 'state.js', 'hullfile.js', 'analyses.js', 'charts.js', 'glossary.js', 'guided.js', 'officer.js', 'officer-ui.js',
    'model.html', 'help-figure.svg',
    'pkg/heelwave.js', 'pkg/heelwave_bg.wasm', 'pkg/first/heelwave.js', 'pkg/first/heelwave_bg.wasm',
    'manifest.webmanifest', 'favicon.svg',
    'icons/icon-192.png', 'icons/icon-512.png', 'icons/maskable-192.png', 'icons/maskable-512.png',
    'hulls/dtmb5415.hull.json', 'hulls/box_barge.hull.json', 'hulls/wigley.hull.json']) {
    assert.ok(urls.includes(need), `precached: ${need}`);
  }
  // The host's header rules go with the site but are not served, so not precached.
  assert.ok(fs.existsSync(path.join(site, '_headers')), 'the site carries _headers');
  assert.ok(!urls.includes('_headers'), '_headers is not precached');
  for (const { url, integrity } of inSw.files) {
    const bytes = fs.readFileSync(path.join(site, url));
    assert.equal(integrity, `sha256-${crypto.createHash('sha256').update(bytes).digest('base64')}`, `${url} hash`);
    assert.ok(!path.isAbsolute(url) && !url.includes('..'), `${url} is relative and inside the site`);
  }
  // Every script the page or a worker imports is precached (nothing only found online).
  for (const file of urls.filter((u) => u.endsWith('.js'))) {
    const text = fs.readFileSync(path.join(site, file), 'utf8');
    for (const m of text.matchAll(/(?:from\s+|import\s*\(\s*|new URL\(\s*)'(\.\/[^']+)'/g)) {
      const target = path.posix.normalize(path.posix.join(path.posix.dirname(file), m[1]));
      assert.ok(urls.includes(target), `${file} uses ${m[1]}: precached`);
    }
  }
  const html = fs.readFileSync(path.join(site, 'index.html'), 'utf8');
  assert.match(html, new RegExp(`<meta name="heelwave-build" content="${build1.id}">`));
  for (const m of html.matchAll(/(?:href|src)="([^"]+)"/g)) {
    assert.ok(!/^(\/|https?:)/.test(m[1]), `index.html links ${m[1]} relatively`);
    assert.ok(urls.includes(m[1].split('#')[0]), `index.html links ${m[1]}: precached`);
  }
  // The manifest's icons exist at their stated sizes (PNG IHDR width and height).
  const manifest = JSON.parse(fs.readFileSync(path.join(site, 'manifest.webmanifest'), 'utf8'));
  assert.equal(manifest.start_url, './');
  assert.equal(manifest.scope, './');
  const purposes = new Set();
  for (const icon of manifest.icons) {
    assert.ok(urls.includes(icon.src), `icon ${icon.src} precached`);
    purposes.add(icon.purpose);
    if (icon.type !== 'image/png') continue;
    const png = fs.readFileSync(path.join(site, icon.src));
    assert.equal(png.subarray(1, 4).toString(), 'PNG');
    const [w, h] = [png.readUInt32BE(16), png.readUInt32BE(20)];
    assert.equal(`${w}x${h}`, icon.sizes, `${icon.src} size`);
  }
  assert.ok(purposes.has('maskable') && purposes.has('any'));
  assert.ok(manifest.icons.some((i) => i.sizes === '192x192') && manifest.icons.some((i) => i.sizes === '512x512'));
});

test('the Pages workflow builds the site with the same script and publishes that folder', () => {
  const yml = fs.readFileSync(path.join(root, '.github/workflows/pages.yml'), 'utf8');
  const run = /^\s*- run: \.\/scripts\/build-site\.sh (\S+)\s*$/m.exec(yml);
  assert.ok(run, 'pages.yml runs ./scripts/build-site.sh OUT');
  assert.ok(fs.statSync(path.join(root, 'scripts/build-site.sh')).mode & 0o111, 'scripts/build-site.sh is executable');
  const upload = /uses: actions\/upload-pages-artifact@\S+\s+with:\s+path: (\S+)/.exec(yml);
  assert.ok(upload, 'pages.yml uploads a folder');
  assert.equal(upload[1], run[1], 'it publishes the folder the script built');
  assert.match(yml, /uses: actions\/deploy-pages@/);
});

/** A context that records the page's errors; the page opened at the site's URL. */
async function open(context, viewport) {
  const page = await context.newPage();
  if (viewport) await page.setViewportSize(viewport);
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('dialog', (d) => { errors.push(`dialog: ${d.message()}`); d.dismiss(); });
  await page.goto(server.url);
  return { page, errors };
}

async function waitStatus(page, prefix, timeout = 90000) {
  await page.waitForFunction((p) => document.getElementById('status').textContent.startsWith(p), prefix, { timeout });
  return page.textContent('#status');
}

/** Wait until this page is controlled by the service worker of `id` (offline-ready). */
async function waitControlled(page, id) {
  await page.waitForFunction((id) => navigator.serviceWorker.controller
    && document.getElementById('build').textContent === `build ${id} · works offline`, id, { timeout: 60000 });
}

const buildOfController = (page) => page.evaluate(() => new Promise((resolve) => {
  const ch = new MessageChannel();
  ch.port1.onmessage = (ev) => resolve(ev.data.id);
  navigator.serviceWorker.controller.postMessage({ type: 'build' }, [ch.port2]);
}));

/** The following-sea case entered through the form, run, then swept over 5 crest positions;
 * returns the page's own results document (the JSON download: every number at full precision). */
async function simulateAndSweep(page) {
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
  await page.click('#run-simulate');
  await waitStatus(page, 'Simulation done');
  await page.click('#run-sweep');
  assert.match(await waitStatus(page, 'Sweep done'), /5 crest positions/);
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#dl-json')]);
  const doc = JSON.parse(fs.readFileSync(await download.path(), 'utf8'));
  const shown = await page.textContent('#sim-numbers');
  return { doc, shown, sweep: doc.sweeps[doc.sweeps.length - 1] };
}

test('served under a sub-path: works offline after the first visit, same numbers; a new build replaces it only after the prompt',
  { timeout: 300000 }, async () => {
    server.setRoot(site);
    const context = await browser.newContext({ viewport: { width: 1366, height: 900 } });
    const { page, errors } = await open(context);
    await waitStatus(page, 'Simulation done');
    assert.equal(await page.textContent('#version'), hw.version());
    await waitControlled(page, build1.id);
    assert.equal(await buildOfController(page), build1.id);
    assert.deepEqual(await page.evaluate(() => caches.keys()), [`heelwave-${build1.id}`]);
    const cached = await page.evaluate(async () => (await (await caches.open((await caches.keys())[0])).keys()).length);
    assert.equal(cached, build1.files.length, 'every file of the build is in its cache');
    // Every request stayed under the sub-path: the site's URLs are all relative.
    assert.ok(server.requests.length > 10);
    assert.deepEqual(server.requests.filter((p) => !p.startsWith(BASE)), [], 'requests outside the sub-path');

    const online = await simulateAndSweep(page);
    const s = online.doc.simulation.scenario;
    assert.equal(s.hydrodynamics, 'none');
    const ref = hw.simulate(s);
    // Every output field, series included, to the last bit (JSON round trip, as the download).
    const refJson = JSON.parse(JSON.stringify(ref));
    for (const key of Object.keys(refJson)) {
      assert.deepEqual(online.doc.simulation.result[key], refJson[key], `site module = reference module: simulate ${key}`);
    }
    const refSweep = hw.sweepPositions(s, [0, 0.25, 0.5, 0.75, 1], false);
    assert.deepEqual(online.sweep.dynamic_angle_deg, refSweep.dynamic_angle_deg, 'site module = reference module, sweep');

    // Offline: the reload is answered by the service worker, and the same case gives the same
    // numbers. The browser is offline and the server drops every connection: Playwright's
    // offline mode does not cover the browser's own update check of sw.js, which may still try
    // (and fails, as at sea).
    await context.setOffline(true);
    server.setDown(true);
    const before = server.requests.length;
    await page.reload();
    await waitStatus(page, 'Simulation done');
    assert.equal(await page.textContent('#build'), `build ${build1.id} · works offline`);
    const offline = await simulateAndSweep(page);
    assert.deepEqual(server.requests.slice(before).filter((p) => p !== `${BASE}sw.js`), [], 'nothing but the update check tried the network while offline');
    assert.deepEqual(offline.doc.simulation.result, online.doc.simulation.result, 'offline simulation = online');
    assert.equal(offline.shown, online.shown);
    assert.deepEqual(offline.sweep.dynamic_angle_deg, online.sweep.dynamic_angle_deg, 'offline sweep = online');
    assert.deepEqual(offline.sweep.crest_position, online.sweep.crest_position);
    await page.screenshot({ path: path.join(shots, 'site-offline-desktop.png') });
    await context.setOffline(false);
    server.setDown(false);

    // A new deployment: the open page finds it (a reload checks sw.js past the HTTP cache),
    // installs it beside the running build, and asks. Until the user accepts, the page and its
    // workers keep the old build.
    server.setRoot(next);
    await page.reload();
    await waitStatus(page, 'Simulation done');
    await page.waitForSelector('#update:not([hidden])', { timeout: 60000 });
    assert.match(await page.textContent('#update'), /A new version of heelwave is ready/);
    assert.match(await page.textContent('#update-build'), new RegExp(`New: build ${build2.id}\\. This page: build ${build1.id}\\.`));
    assert.equal(await page.textContent('#build'), `build ${build1.id} · works offline`);
    assert.equal(await buildOfController(page), build1.id, 'the old build stays in control until accepted');
    assert.equal(await page.evaluate(() => document.querySelector('meta[name="heelwave-build"]').content), build1.id);
    const keys = await page.evaluate(() => caches.keys());
    assert.deepEqual([...keys].sort(), [`heelwave-${build1.id}`, `heelwave-${build2.id}`].sort());
    assert.match(await page.textContent('#update-live'), /new version/);
    await page.screenshot({ path: path.join(shots, 'update-prompt-desktop.png') });
    await page.locator('#update').screenshot({ path: path.join(shots, 'update-prompt.png') });
    // The old build still runs while the new one waits.
    await page.click('#run-simulate');
    await waitStatus(page, 'Simulation done');

    // Another reload without accepting: still the old build, prompt again.
    await page.reload();
    await waitStatus(page, 'Simulation done');
    await page.waitForSelector('#update:not([hidden])', { timeout: 30000 });
    assert.equal(await buildOfController(page), build1.id);
    // "Later" hides it.
    await page.click('#update-later');
    assert.equal(await page.isHidden('#update'), true);
    await page.reload();
    await page.waitForSelector('#update:not([hidden])', { timeout: 30000 });

    // Accept: the new build takes over and the page reloads into it.
    await Promise.all([page.waitForEvent('load', { timeout: 60000 }), page.click('#update-reload')]);
    await waitStatus(page, 'Simulation done');
    await waitControlled(page, build2.id);
    assert.equal(await buildOfController(page), build2.id);
    assert.equal(await page.evaluate(() => document.querySelector('meta[name="heelwave-build"]').content), build2.id);
    assert.deepEqual(await page.evaluate(() => caches.keys()), [`heelwave-${build2.id}`], 'the old build\'s cache is gone');
    assert.equal(await page.isHidden('#update'), true);
    // The new build runs the case (offline too) and gives the same numbers (same sources).
    await context.setOffline(true);
    server.setDown(true);
    await page.reload();
    await waitStatus(page, 'Simulation done');
    const after = await simulateAndSweep(page);
    assert.deepEqual(after.doc.simulation.result, online.doc.simulation.result);
    assert.deepEqual(after.sweep.dynamic_angle_deg, online.sweep.dynamic_angle_deg);
    await context.setOffline(false);
    server.setDown(false);
    assert.deepEqual(errors, [], 'no console errors');
    await context.close();
  });

test('a torn deployment is not installed; the update prompt on a phone and a desktop screen', { timeout: 180000 }, async () => {
  // A fresh browser profile: first visit on build 1, then build 2 deployed.
  server.setRoot(site);
  const context = await browser.newContext({ viewport: { width: 390, height: 844 }, deviceScaleFactor: 2, isMobile: true, hasTouch: true });
  const { page, errors } = await open(context);
  await waitStatus(page, 'Simulation done');
  await waitControlled(page, build1.id);
  // A torn deployment (the new sw.js, but a file still the old build's, as a CDN edge may
  // serve for a while): the new worker's install fails its integrity check, nothing is
  // offered, and the page keeps its build.
  const torn = fs.mkdtempSync(path.join(os.tmpdir(), 'heelwave-torn-'));
  fs.cpSync(next, torn, { recursive: true });
  fs.copyFileSync(path.join(site, 'index.html'), path.join(torn, 'index.html'));
  server.setRoot(torn);
  const state = await page.evaluate(async () => {
    const reg = await navigator.serviceWorker.getRegistration();
    await reg.update();
    const w = reg.installing || reg.waiting;
    if (!w) return 'no new worker';
    return new Promise((resolve) => {
      const done = () => { if (w.state === 'redundant' || w.state === 'installed') resolve(w.state); };
      w.addEventListener('statechange', done);
      done();
    });
  });
  assert.equal(state, 'redundant', 'a build whose files fail their hashes is not installed');
  assert.equal(await page.isHidden('#update'), true);
  assert.equal(await buildOfController(page), build1.id);
  fs.rmSync(torn, { recursive: true, force: true });
  // The whole new build deployed: offered.
  server.setRoot(next);
  await page.reload();
  await waitStatus(page, 'Simulation done');
  await page.waitForSelector('#update:not([hidden])', { timeout: 60000 });
  const box = await page.locator('#update').boundingBox();
  assert.ok(box.x >= 0 && box.x + box.width <= 390 && box.y + box.height <= 844, `prompt inside the phone screen ${JSON.stringify(box)}`);
  for (const id of ['#update-reload', '#update-later']) {
    const b = await page.locator(id).boundingBox();
    assert.ok(b.height >= 32 && b.width >= 80, `${id} large enough to tap: ${JSON.stringify(b)}`);
  }
  assert.equal(await page.evaluate(() => document.documentElement.scrollWidth), 390, 'no sideways scrolling');
  await page.screenshot({ path: path.join(shots, 'update-prompt-phone.png') });
  await page.setViewportSize({ width: 1366, height: 900 });
  await page.screenshot({ path: path.join(shots, 'update-prompt-desktop-wide.png') });
  await Promise.all([page.waitForEvent('load', { timeout: 60000 }), page.click('#update-reload')]);
  await waitControlled(page, build2.id);
  assert.deepEqual(errors, [], 'no console errors');
  await context.close();
});
