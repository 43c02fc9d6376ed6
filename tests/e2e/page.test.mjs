// End-to-end test of the heelwave page: Debian's Chromium (playwright-core, no browser
// download) against www/ served on loopback. Saves screenshots in tests/e2e/screenshots/.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import fs from 'node:fs';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { serve } from './serve.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const www = path.resolve(here, '../../www');
const shots = path.join(here, 'screenshots');
let server, browser;

before(async () => {
  assert.ok(fs.existsSync(path.join(www, 'pkg/heelwave_bg.wasm')), 'build the wasm first (scripts/build-wasm.sh)');
  fs.mkdirSync(shots, { recursive: true });
  server = await serve(www);
  browser = await chromium.launch({
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
      '--disable-background-networking', '--disable-component-update', '--disable-sync'],
  });
});

after(async () => {
  await browser?.close();
  await server?.close();
});

async function openPage(viewport = { width: 1200, height: 900 }) {
  const page = await browser.newPage({ viewport });
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(server.url);
  return { page, errors };
}

async function nonBlankPixels(page, id) {
  return page.evaluate((id) => {
    const c = document.getElementById(id);
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i] < 200 || d[i + 1] < 200 || d[i + 2] < 200) n++;
    return n;
  }, id);
}

test('the page loads the default DTMB 5415 case and shows its hydrostatics and GZ curve', async () => {
  const { page, errors } = await openPage();
  await page.waitForFunction(() => document.getElementById('status').textContent.startsWith('Ready'), null, { timeout: 30000 });
  const text = await page.textContent('#hydro-table');
  const gm = Number(/GMt\s*([\d.]+)/.exec(text)[1]);
  assert.ok(gm > 1.92 && gm < 1.95, `GMt shown ${gm}`);
  const heel = await page.textContent('#heeling-table');
  const lever = Number(/Heeling lever \(30° dynamic angle\)\s*([\d.]+)/.exec(heel)[1]);
  assert.ok(Math.abs(lever - 0.5) < 0.025, `lever shown ${lever}`);
  assert.ok(await nonBlankPixels(page, 'gz-chart') > 5000, 'GZ chart is drawn');
  await page.screenshot({ path: path.join(shots, 'hydrostatics.png'), fullPage: true });
  assert.deepEqual(errors, []);
  await page.close();
});
