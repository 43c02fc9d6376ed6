// Time the page's first answer in headless Chromium (Debian's, through playwright-core of
// tests/e2e): for a fresh visit of the page (an empty cache, its own profile), the load event,
// the module compiled and ready on the main thread, the statics drawn (hydrostatics, GZ) and
// the first result (the default case simulated and shown), from the navigation's start; the
// same with Chromium's CPU throttle (4×: a phone-like main thread). Medians of N visits, at
// the desktop size (1366×900) and the phone size (390×844), each row with the load average
// (1 min) when its visits ended: the first answer depends on what else the machine runs.
//
// Before the timings: the size of each page's WebAssembly modules (the first, pkg/first/, and
// the whole one, pkg/; raw and gzip -9) and the load average, which is printed again at the end.
//
//   node scripts/bench-page.mjs [N] [DIR…]    DIR: www (default), a built site (dist/site), or
//                                             several (their visits interleaved: a fair A/B
//                                             on a machine whose load changes)
//
// The moments are read off the page itself (so an older page can be timed too): the version
// in the footer (the module is ready), the hydrostatics table filled, the first result box.
// Where the page leaves User Timing marks and measures (`hw:…`: the module compiled and
// instantiated on the page's thread, each worker's core instantiated and its first jobs,
// the first run's charts drawn), their medians follow, each as start–end in ms from the
// navigation's start: where the time of the first answer goes.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import zlib from 'node:zlib';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const { chromium } = await import(path.join(root, 'tests/e2e/node_modules/playwright-core/index.mjs'));
const { serve } = await import(path.join(root, 'tests/e2e/serve.mjs'));

const n = Number(process.argv[2] || 5);
const dirs = (process.argv.length > 3 ? process.argv.slice(3) : ['www']).map((d) => path.resolve(root, d));
const loadavg = () => os.loadavg().map((x) => x.toFixed(2)).join(' ');
console.log(`load average (1, 5, 15 min) at the start: ${loadavg()} on ${os.cpus().length} cores`);
for (const d of dirs) {
  for (const m of ['pkg/first', 'pkg']) {
    const file = path.join(d, m, 'heelwave_bg.wasm');
    if (!fs.existsSync(file)) continue;
    const bytes = fs.readFileSync(file);
    const gz = zlib.gzipSync(bytes, { level: 9 }).length;
    console.log(`${path.relative(root, d) || d} ${m}/heelwave_bg.wasm: ${bytes.length} B, ${gz} B gzip -9`);
  }
}
const servers = await Promise.all(dirs.map((d) => serve(d)));
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
    '--disable-background-networking', '--disable-component-update', '--disable-sync'],
});

/** Installed before the page's scripts: note when each moment is first seen. */
function recorder() {
  window.__t = {};
  const seen = (k, ok) => { if (!(k in window.__t) && ok()) window.__t[k] = performance.now(); };
  const tick = () => {
    seen('module', () => document.getElementById('version')?.textContent);
    seen('statics', () => document.querySelector('#hydro-table tbody tr'));
    seen('first', () => document.querySelector('#sim-numbers div'));
    if (!('first' in window.__t)) setTimeout(tick, 5);
  };
  tick();
}

const SIZES = { desktop: { width: 1366, height: 900 }, phone: { width: 390, height: 844 } };

async function visit(server, throttle, size) {
  const context = await browser.newContext({ viewport: SIZES[size] });
  const page = await context.newPage();
  await page.addInitScript(recorder);
  if (throttle > 1) {
    const cdp = await context.newCDPSession(page);
    await cdp.send('Emulation.setCPUThrottlingRate', { rate: throttle });
  }
  await page.goto(server.url);
  await page.waitForFunction(() => 'first' in window.__t, null, { timeout: 120000 });
  await page.waitForFunction(() => performance.getEntriesByType('navigation')[0]?.loadEventEnd > 0);
  // The charts of the first run are drawn just after its numbers (a page that marks them).
  if (await page.evaluate(() => performance.getEntriesByName('hw:first-result').length > 0)) {
    await page.waitForFunction(() => performance.getEntriesByName('hw:sim-charts-drawn').length > 0, null, { timeout: 10000 }).catch(() => {});
  }
  const t = await page.evaluate(() => ({ load: performance.getEntriesByType('navigation')[0].loadEventEnd, ...window.__t }));
  t.marks = await page.evaluate(() => {
    const out = {};
    for (const e of performance.getEntries()) {
      if ((e.entryType === 'mark' || e.entryType === 'measure') && e.name.startsWith('hw:') && !(e.name in out)) {
        out[e.name] = [e.startTime, e.startTime + e.duration];
      }
    }
    return out;
  });
  await context.close();
  return t;
}

const median = (xs) => { const s = [...xs].sort((a, b) => a - b); return s[Math.floor(s.length / 2)]; };
const keys = ['load', 'module', 'statics', 'first'];
console.log(`${n} fresh visits of each page and throttle, interleaved; medians, ms from navigation start:`);
console.log('page | size | CPU throttle | load | module ready | statics drawn | first result | each first result | load average (1 min)');
for (const [size, throttle] of [['desktop', 1], ['phone', 1], ['desktop', 4], ['phone', 4]]) {
  const runs = dirs.map(() => []);
  for (let i = 0; i < n; i++) for (const [k, server] of servers.entries()) runs[k].push(await visit(server, throttle, size));
  dirs.forEach((d, k) => {
    const m = Object.fromEntries(keys.map((key) => [key, median(runs[k].map((r) => r[key]))]));
    const each = runs[k].map((r) => r.first.toFixed(0)).join(', ');
    console.log(`${path.relative(root, d) || d} | ${size} | ${throttle}× | ${keys.map((key) => m[key].toFixed(0)).join(' | ')} | ${each} | ${os.loadavg()[0].toFixed(2)}`);
  });
  dirs.forEach((d, k) => {
    const names = [...new Set(runs[k].flatMap((r) => Object.keys(r.marks)))];
    if (!names.length) return;
    const at = (name, i) => median(runs[k].filter((r) => r.marks[name]).map((r) => r.marks[name][i]));
    names.sort((a, b) => at(a, 1) - at(b, 1));
    console.log(`  ${path.relative(root, d) || d} ${size} at ${throttle}×, the page's marks (start–end, medians):`);
    for (const name of names) {
      const [a, b] = [at(name, 0), at(name, 1)];
      console.log(`    ${name.slice(3).padEnd(26)} ${a === b ? `${b.toFixed(0)}` : `${a.toFixed(0)}–${b.toFixed(0)} (${(b - a).toFixed(0)})`}`);
    }
  });
}
await browser.close();
for (const s of servers) await s.close();
console.log(`load average (1, 5, 15 min) at the end: ${loadavg()}`);
