// Time what one change of the page's form costs the core for a big registered hull file
// (registerHullFile, as the page's workers hold it): the hull alone (hullOutline: resolve +
// outline) and the page's whole statics job (hydrostatics, hullOutline, heeling, gz).
// Run after scripts/build-wasm.sh:  node scripts/bench-hull-registry.mjs FILE.stl [repeats] [--split]
// (HEELWAVE_PKG=dir to time another build; HEELWAVE_BENCH_CLOCK=cpu for the process's CPU
// time instead of the wall clock). --split cuts each facet of a binary STL in four at its
// edge midpoints (a closed mesh stays closed): the 49 776-facet reference STL of DTMB 5415
// becomes a 199 104-facet one.
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const pkg = process.env.HEELWAVE_PKG || path.join(root, 'www/pkg');
const hw = await import(pathToFileURL(path.join(pkg, 'heelwave.js')).href);
await hw.default({ module_or_path: fs.readFileSync(path.join(pkg, 'heelwave_bg.wasm')) });
const file = process.argv[2];
if (!file) { console.error('usage: node scripts/bench-hull-registry.mjs FILE.stl [repeats]'); process.exit(2); }
const repeats = Number(process.argv.slice(3).find((a) => !a.startsWith('--')) || 3);

/** A binary STL with each facet cut in four at its edge midpoints. */
function split(b) {
  const n = b.readUInt32LE(80);
  const o = Buffer.alloc(84 + 200 * n);
  b.copy(o, 0, 0, 84);
  o.writeUInt32LE(4 * n, 80);
  let k = 84;
  const put = (nrm, ...ps) => {
    nrm.forEach((x, i) => o.writeFloatLE(x, k + 4 * i));
    ps.forEach((p, j) => p.forEach((x, i) => o.writeFloatLE(x, k + 12 + 12 * j + 4 * i)));
    k += 50;
  };
  for (let t = 0; t < n; t++) {
    const at = 84 + 50 * t;
    const nrm = [0, 1, 2].map((i) => b.readFloatLE(at + 4 * i));
    const [a, c, d] = [0, 1, 2].map((j) => [0, 1, 2].map((i) => b.readFloatLE(at + 12 + 12 * j + 4 * i)));
    const mid = (p, q) => p.map((x, i) => Math.fround((x + q[i]) / 2));
    const [ac, cd, da] = [mid(a, c), mid(c, d), mid(d, a)];
    put(nrm, a, ac, da); put(nrm, ac, c, cd); put(nrm, da, cd, d); put(nrm, ac, cd, da);
  }
  return o;
}
const cpu = process.env.HEELWAVE_BENCH_CLOCK === 'cpu';
const now = cpu ? () => { const u = process.cpuUsage(); return (u.user + u.system) / 1000; } : () => performance.now();
const name = path.basename(file);
const raw = fs.readFileSync(file);
hw.registerHullFile(name, new Uint8Array(process.argv.includes('--split') ? split(raw) : raw));
// The form's case on that hull: the page's wave, the hull's own (assumed) loading, a lever.
const scenario = (kg) => ({
  hull: name, hydrodynamics: 'none', loading: { kg_m: kg },
  wave: { omega_rad_s: 0.6283, steepness: 0.02, heading_deg: 180 }, heeling: { lever_m: 0.3 },
});
const median = (xs) => { const s = [...xs].sort((a, b) => a - b); return s[Math.floor(s.length / 2)]; };
function time(what, f) {
  const first = now(); f(6.0); const t1 = now() - first;
  const ts = [];
  // Each repeat is a new form change (another KG): nothing but the hull can be reused.
  for (let i = 0; i < repeats; i++) { const t0 = now(); f(6.1 + 0.1 * i); ts.push(now() - t0); }
  console.log(`${what}: first ${t1.toFixed(0)} ms, then median ${median(ts).toFixed(0)} ms (${repeats} form changes)`);
}
const panels = hw.hullOutline(scenario(6.0)).panels;
console.log(`${name}: ${panels} panels; ${cpu ? 'CPU time' : 'wall clock'}`);
time('hull only (hullOutline)', (kg) => hw.hullOutline(scenario(kg)));
time('statics of a form change (hydrostatics, hullOutline, heeling, gz)', (kg) => {
  const s = scenario(kg);
  hw.hydrostatics(s); hw.hullOutline(s); hw.heeling(s); hw.gz(s, null);
});
