// The wasm module of the page (www/pkg, built by scripts/build-wasm.sh) loaded in Node for the
// page's unit tests, and the test cases built from the core's schema (shared with the
// end-to-end tests of tests/e2e/).
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
export const www = path.resolve(here, '../../www');

/** The core's namespace, instantiated. */
export async function loadCore() {
  const wasm = path.join(www, 'pkg/heelwave_bg.wasm');
  if (!fs.existsSync(wasm)) throw new Error('build the wasm first (scripts/build-wasm.sh)');
  const hw = await import(pathToFileURL(path.join(www, 'pkg/heelwave.js')).href);
  await hw.default({ module_or_path: fs.readFileSync(wasm) });
  return hw;
}

/** A page module by file name (www/NAME). */
export function pageModule(name) {
  return import(pathToFileURL(path.join(www, name)).href);
}

/** A seeded pseudo-random generator (mulberry32): the same seed, the same sequence. */
export function rng(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

function inRange(f, v) {
  if (f.min && (f.min.exclusive ? !(v > f.min.value) : !(v >= f.min.value))) return false;
  if (f.max && (f.max.exclusive ? !(v < f.max.value) : !(v <= f.max.value))) return false;
  return true;
}

/** A value of number field `f` inside its range and unlike its default, with 4 digits at most. */
export function sampleNumber(f) {
  const lo = f.min?.value ?? -100;
  const hi = f.max?.value ?? 100;
  const d = f.default;
  const cands = [typeof d === 'number' && d !== 0 ? d * 1.25 : null, lo + (hi - lo) * 0.37, (lo + hi) / 2, lo + (hi - lo) * 0.01];
  for (const c of cands) {
    if (c === null) continue;
    const v = Number(c.toPrecision(4));
    if (inRange(f, v) && v !== d) return v;
  }
  throw new Error(`no sample value for ${f.path}`);
}

/** A value of choice or text field `f` unlike its default (one of its choices when it has some). */
export function sampleChoice(f) {
  const other = (f.choices || []).filter((c) => c !== f.default);
  if (other.length) return other[other.length - 1];
  return `${f.default ?? 'x'}-changed`;
}

/**
 * Scenarios with every schema field set to a value unlike its default: two of them, since
 * three pairs of fields exclude each other (displacement or draft, height or steepness,
 * lever or target angle; the first of each pair wins in the core, so a form shows one).
 * Every field is non-null in at least one of the two.
 */
export function everyFieldCases(fields) {
  const pairs = [['loading.displacement_t', 'loading.draft_m'], ['wave.height_m', 'wave.steepness'],
    ['heeling.lever_m', 'heeling.target_dynamic_angle_deg']];
  const make = (variant) => {
    const s = {};
    for (const f of fields) {
      if (f.kind === 'object') continue;
      const pair = pairs.find((p) => p.includes(f.path));
      let v = f.kind === 'number' ? sampleNumber(f)
        : f.kind === 'list' ? [{ amplitude_m: 1.25, omega_rad_s: 0.7, phase_deg: 10 }]
          : f.kind === 'boolean' ? !f.default
            : sampleChoice(f);
      if (pair && pair.indexOf(f.path) !== variant) v = null;
      const parts = f.path.split('.');
      let o = s;
      for (const p of parts.slice(0, -1)) o = (o[p] ??= {});
      o[parts[parts.length - 1]] = v;
    }
    return s;
  };
  return [make(0), make(1)];
}
