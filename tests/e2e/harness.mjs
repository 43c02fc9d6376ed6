// What the end-to-end tests share: Debian's Chromium launched the same way for every test
// file (playwright-core, never a downloaded browser), and heelwave's wasm module loaded in
// Node from a built pkg folder, for the reference numbers the page is checked against.
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { chromium } from 'playwright-core';

/** Headless Chromium (CHROMIUM, or /usr/bin/chromium), with the network noise turned off. */
export function launchChromium() {
  return chromium.launch({
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
      '--disable-background-networking', '--disable-component-update', '--disable-sync'],
  });
}

/** The wasm module of `pkg` (a folder with heelwave.js and heelwave_bg.wasm), ready. */
export async function loadModule(pkg) {
  const wasm = path.join(pkg, 'heelwave_bg.wasm');
  assert.ok(fs.existsSync(wasm), 'build the wasm first (scripts/build-wasm.sh)');
  const hw = await import(pathToFileURL(path.join(pkg, 'heelwave.js')).href);
  await hw.default({ module_or_path: fs.readFileSync(wasm) });
  return hw;
}
