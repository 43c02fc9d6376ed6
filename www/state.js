// The case lives in the URL (#s=<scenario JSON>&ui=<page choices JSON>&runs=<kept sweep
// runs>, each encodeURIComponent'ed) and in localStorage, so a reload or a copied link
// restores it, with the sweep runs shown.
// Everything read back is untrusted: parsed as JSON only, checked field by field against
// the scenario schema the core exports (schema.js: unknown fields and numbers out of the
// core's range dropped with a message), and never put into the page as markup (the page only
// ever uses textContent). Pure apart from localStorage: unit-tested and fuzzed in Node
// (tests/js/state.test.mjs).
import { clean } from './schema.js';

const STORE = 'heelwave.case.v1';
const RUNS = 'heelwave.runs.v1';
const HULLFILE = 'heelwave.hullfile.v2';
/** Longest `#…` string read back (a link or the saved case). */
export const MAX_HASH = 100_000;

const num = { t: 'num' };
const numOpt = { t: 'num', nullable: true };
const oneOf = (...values) => ({ t: 'enum', values });

/** The page's own choices kept with the case (the scenario's fields come from the core). */
export const UI_SCHEMA = {
  t: 'obj', fields: {
    loadBy: oneOf('displacement', 'draft'), waveBy: oneOf('omega', 'period', 'length'),
    heightBy: oneOf('steepness', 'height'), momentBy: oneOf('angle', 'lever', 'moment', 'wind', 'weight_shift', 'crane_lift', 'crowding'),
    moment_kn_m: numOpt, speedBy: oneOf('ms', 'kn'), waveValue: numOpt,
    sweep: { t: 'obj', fields: { from: num, to: num, step: num, full: { t: 'bool' } } },
    motions: { t: 'bool' }, hullFile: { t: 'str', max: 200, nullable: true },
    probability: { t: 'obj', fields: { onsets: num, seeds: num, record_s: num, confidence: num } },
    rollStats: { t: 'obj', fields: { seeds: num, record_s: num } },
  },
};

function parseJson(text, what, notes) {
  if (typeof text !== 'string' || text.length > MAX_HASH) { notes.push(`${what}: too long, ignored`); return undefined; }
  try {
    return JSON.parse(text);
  } catch (e) {
    notes.push(`${what}: not valid JSON, ignored`);
    return undefined;
  }
}

/**
 * Read {scenario, ui, notes} from a `#s=…&ui=…` string, the scenario checked against `tree`
 * (`buildSchema(hw.schema().fields).tree`), the page's choices against UI_SCHEMA; `notes` say
 * what was ignored. Never throws.
 */
export function decode(hash, tree) {
  const notes = [];
  const out = { scenario: null, ui: null, runs: null, notes };
  let params;
  try {
    const text = String(hash ?? '');
    if (text.length > 3 * MAX_HASH) { notes.push('the link is too long, ignored'); return out; }
    params = new URLSearchParams(text.replace(/^#/, ''));
  } catch (e) {
    notes.push('the link could not be read, ignored');
    return out;
  }
  const s = params.get('s');
  if (s !== null) {
    const v = parseJson(s, 'the link\'s scenario', notes);
    if (v !== undefined) out.scenario = clean(v, tree, '', notes) ?? null;
  }
  const u = params.get('ui');
  if (u !== null) {
    const v = parseJson(u, 'the link\'s page settings', notes);
    if (v !== undefined) out.ui = clean(v, UI_SCHEMA, 'ui', notes) ?? null;
  }
  const r = params.get('runs');
  if (r !== null) {
    const v = parseJson(r, 'the link\'s sweep runs', notes);
    if (Array.isArray(v)) {
      out.runs = v.slice(0, MAX_RUNS).map(checkRun).filter(Boolean);
      if (out.runs.length < Math.min(v.length, MAX_RUNS)) notes.push('some of the link\'s sweep runs could not be read, ignored');
    } else if (v !== undefined) notes.push('the link\'s sweep runs: not a list, ignored');
  }
  return out;
}

/**
 * The `#s=…&ui=…&runs=…` string of a case (a hull file's contents are not put in links); the
 * sweep runs go in when there are some.
 */
export function encode(scenario, ui, runs = []) {
  const base = `#s=${encodeURIComponent(JSON.stringify(scenario))}&ui=${encodeURIComponent(JSON.stringify(ui))}`;
  return runs && runs.length ? `${base}&runs=${encodeURIComponent(JSON.stringify(runs.map(checkRun).filter(Boolean)))}` : base;
}

function storage() {
  try { return globalThis.localStorage ?? null; } catch (e) { return null; }
}

export function save(hash) {
  try { storage()?.setItem(STORE, hash); } catch (e) { /* full or disabled: the URL still has it */ }
}

export function load() {
  try { return storage()?.getItem(STORE) || null; } catch (e) { return null; }
}

/** Most bytes of a hull file kept in this browser (localStorage holds about 5 MB of text). */
export const MAX_KEPT_HULL = 2_000_000;

function toBase64(bytes) {
  let s = '';
  for (let i = 0; i < bytes.length; i += 0x8000) s += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(s);
}

function fromBase64(text) {
  const s = atob(text);
  const out = new Uint8Array(s.length);
  for (let i = 0; i < s.length; i++) out[i] = s.charCodeAt(i);
  return out;
}

/** Keep a hull file's bytes (a Uint8Array) for reloads in this browser (small files only). */
export function saveHullFile(name, bytes) {
  try {
    if (bytes.length > MAX_KEPT_HULL) { storage()?.removeItem(HULLFILE); return false; }
    storage()?.setItem(HULLFILE, JSON.stringify({ name, b64: toBase64(bytes) }));
    return true;
  } catch (e) { return false; }
}

/** The kept bytes of the hull file `name`, or null. */
export function loadHullFile(name) {
  try {
    const v = JSON.parse(storage()?.getItem(HULLFILE) || 'null');
    if (v && typeof v.name === 'string' && typeof v.b64 === 'string' && v.name === name) return fromBase64(v.b64);
  } catch (e) { /* ignore */ }
  return null;
}

const RUN_KEYS = ['name', 'crest_position', 'dynamic_angle_deg', 'max_roll_deg', 'capsized', 't_moment_s',
  'energy_balance_dynamic_angle_deg', 'lever_m'];
/** Most sweep runs kept (in the browser and in a link). */
export const MAX_RUNS = 12;

/** A sweep run read back, checked (arrays of numbers/null/booleans of equal length), or null. */
export function checkRun(r) {
  if (typeof r !== 'object' || r === null || Array.isArray(r) || typeof r.name !== 'string' || r.name.length > 200) return null;
  const n = Array.isArray(r.crest_position) ? r.crest_position.length : -1;
  if (n < 1 || n > 1001) return null;
  const okNum = (a, nullable) => Array.isArray(a) && a.length === n
    && a.every((x) => (nullable && x === null) || (typeof x === 'number' && Number.isFinite(x)));
  const optNums = (a) => a === undefined || okNum(a, true);
  const optNum = (x) => x === null || x === undefined || (typeof x === 'number' && Number.isFinite(x));
  if (!(okNum(r.crest_position, false) && okNum(r.dynamic_angle_deg, true)
    && Array.isArray(r.capsized) && r.capsized.length === n && r.capsized.every((x) => typeof x === 'boolean')
    && optNums(r.max_roll_deg) && optNums(r.t_moment_s)
    && optNum(r.energy_balance_dynamic_angle_deg) && optNum(r.lever_m))) return null;
  const out = {};
  for (const k of RUN_KEYS) if (k in r) out[k] = r[k];
  return out;
}

/** The kept sweep runs, checked. */
export function loadRuns() {
  try {
    const v = JSON.parse(storage()?.getItem(RUNS) || '[]');
    if (!Array.isArray(v)) return [];
    return v.slice(0, MAX_RUNS).map(checkRun).filter(Boolean);
  } catch (e) { return []; }
}

export function saveRuns(runs) {
  try { storage()?.setItem(RUNS, JSON.stringify(runs)); } catch (e) { /* ignore */ }
}
