// Links and the kept case (www/state.js): a round trip over every field of the core's schema,
// and a seeded fuzz of the parsing of links and of what localStorage gives back.
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import { loadCore, pageModule, rng, everyFieldCases } from './core.mjs';

let hw, S, state, tree, fields;
before(async () => {
  hw = await loadCore();
  S = await pageModule('schema.js');
  state = await pageModule('state.js');
  fields = hw.schema().fields;
  tree = S.buildSchema(fields).tree;
});

test('a link carries every field of the core\'s schema (phase_at_g_deg too) and nothing is dropped', () => {
  const ui = { loadBy: 'draft', waveBy: 'period', heightBy: 'height', momentBy: 'moment', moment_kn_m: 30000,
    speedBy: 'kn', waveValue: 10, sweep: { from: 0.1, to: 0.9, step: 0.2, full: true }, motions: true, hullFile: null };
  const cases = everyFieldCases(fields);
  for (const s of cases) {
    const back = state.decode(state.encode(s, ui), tree);
    assert.deepEqual(back.notes, []);
    assert.deepEqual(back.scenario, s);
    assert.deepEqual(back.ui, ui);
  }
  // Every field is set (not null) in one of the cases, to a value unlike its default.
  for (const f of fields) {
    if (f.kind === 'object') continue;
    const vals = cases.map((s) => S.getAt(s, f.path));
    assert.ok(vals.some((v) => v !== null && v !== undefined && v !== f.default), `${f.path}: ${vals}`);
  }
  assert.equal(cases[0].heeling.phase_at_g_deg, -93.6);
  // The core knows every field of the cases (an unknown one would be refused by name).
  for (const s of cases) {
    try { hw.hydrostatics(s); } catch (e) { assert.doesNotMatch(e.message, /unknown field/); }
  }
});

test('a field the core adds is carried by links without a change to the page', () => {
  const more = [...fields, { path: 'heeling.new_thing_s', kind: 'number', unit: 's', min: { value: 0, exclusive: false }, max: { value: 10, exclusive: false }, optional: true, choices: [], default: null }];
  const t = S.buildSchema(more).tree;
  const back = state.decode(state.encode({ heeling: { new_thing_s: 4 } }, {}), t);
  assert.deepEqual(back.scenario, { heeling: { new_thing_s: 4 } });
});

test('the hull file is kept as bytes and read back only under its name', () => {
  const store = new Map();
  globalThis.localStorage = { getItem: (k) => store.get(k) ?? null, setItem: (k, v) => store.set(k, String(v)), removeItem: (k) => store.delete(k) };
  try {
    const bytes = new Uint8Array(100000).map((_, i) => (i * 7) & 255);
    assert.equal(state.saveHullFile('a.stl', bytes), true);
    assert.deepEqual(state.loadHullFile('a.stl'), bytes);
    assert.equal(state.loadHullFile('b.stl'), null);
    assert.equal(state.saveHullFile('big.stl', new Uint8Array(state.MAX_KEPT_HULL + 1)), false);
    assert.equal(state.loadHullFile('a.stl'), null, 'a file too large to keep removes the old one');
    store.set('heelwave.runs.v1', JSON.stringify([{ name: 'r', crest_position: [0, 1], dynamic_angle_deg: [1, null], capsized: [false, true] },
      { name: 'bad', crest_position: [0], dynamic_angle_deg: [1, 2], capsized: [false] }, 5, null]));
    assert.deepEqual(state.loadRuns().map((r) => r.name), ['r']);
  } finally { delete globalThis.localStorage; }
});

// ------------------------------------------------------------------ fuzzing

/** Every value `clean` returns is of the schema's shape: known keys, right types, in range. */
function conforms(v, node, path = '') {
  if (v === null) { assert.ok(node.nullable, `${path}: null where not allowed`); return; }
  switch (node.t) {
    case 'num':
      assert.equal(typeof v, 'number', path);
      assert.ok(Number.isFinite(v), path);
      if (node.field) assert.ok(S.inRange(node.field, v), `${path} = ${v} out of range`);
      return;
    case 'bool': assert.equal(typeof v, 'boolean', path); return;
    case 'str': assert.equal(typeof v, 'string', path); assert.ok(v.length <= node.max, path); return;
    case 'enum': assert.ok(node.values.includes(v), `${path} = ${v}`); return;
    case 'list':
      assert.ok(Array.isArray(v), path);
      v.forEach((e, i) => {
        conforms(e, { t: 'obj', nullable: false, fields: node.items }, `${path}[${i}]`);
        for (const k of node.required) assert.equal(typeof e[k], 'number', `${path}[${i}].${k}`);
      });
      return;
    case 'obj':
      assert.equal(typeof v, 'object', path);
      assert.ok(!Array.isArray(v), path);
      for (const k of Object.keys(v)) {
        assert.ok(Object.prototype.hasOwnProperty.call(node.fields, k), `${path}.${k} unknown`);
        conforms(v[k], node.fields[k], `${path}.${k}`);
      }
      return;
    default: assert.fail(`${path}: node ${node.t}`);
  }
}

const NASTY = ['', '"', '<img src=x onerror=alert(1)>', '__proto__', 'constructor', 'prototype', '\u0000', '\ud800',
  '%', '%%', '%E0%A4%A', '&', '=', '#', 'NaN', 'Infinity', '1e309', '-0', '{}', '[]', 'null', 'true', '\n', ' '.repeat(300)];
const NUMS = [0, -0, 1, -1, 0.5, 1e-300, 1e300, 1.7976931348623157e308, -1e308, 2 ** 53, 0.494, 30, 360, -360, 361, 7200, 7201];

function randomValue(r, depth = 0) {
  const k = Math.floor(r() * (depth > 3 ? 5 : 8));
  switch (k) {
    case 0: return NUMS[Math.floor(r() * NUMS.length)] * (r() < 0.5 ? 1 : 1 + r());
    case 1: return NASTY[Math.floor(r() * NASTY.length)];
    case 2: return r() < 0.5;
    case 3: return null;
    case 4: return Math.floor(r() * 1e6) / (r() < 0.5 ? 1 : 1000);
    case 5: return Array.from({ length: Math.floor(r() * 4) }, () => randomValue(r, depth + 1));
    default: {
      const o = {};
      for (let i = Math.floor(r() * 5); i > 0; i--) o[randomKey(r)] = randomValue(r, depth + 1);
      return o;
    }
  }
}

let KEYS = null;
function randomKey(r) {
  KEYS ??= [...new Set(fields.flatMap((f) => f.path.split('.'))), ...NASTY.slice(0, 8), 'loadBy', 'sweep', 'step', 'ui'];
  return KEYS[Math.floor(r() * KEYS.length)];
}

/** A valid scenario with a few fields changed at random (type, value, extra keys). */
function mutated(r, base) {
  const s = structuredClone(base);
  for (let i = 1 + Math.floor(r() * 4); i > 0; i--) {
    const f = fields[Math.floor(r() * fields.length)];
    const v = r() < 0.3 ? randomValue(r) : NUMS[Math.floor(r() * NUMS.length)];
    S.setAt(s, f.path, v);
    if (r() < 0.2) S.setAt(s, `${f.path.split('.')[0]}.${randomKey(r)}`, randomValue(r));
  }
  return s;
}

/** A hash string: well-formed, or cut, re-encoded, doubled, percent-mangled. */
function randomHash(r, cases) {
  const base = cases[Math.floor(r() * cases.length)];
  const s = r() < 0.6 ? mutated(r, base) : randomValue(r);
  const ui = r() < 0.5 ? randomValue(r) : { sweep: { from: randomValue(r), to: 1, step: 0.1, full: randomValue(r) }, hullFile: randomValue(r) };
  let h = state.encode(s, ui);
  const m = Math.floor(r() * 8);
  if (m === 0) h = h.slice(0, Math.floor(r() * h.length));
  else if (m === 1) h = h.replace(/%/g, () => (r() < 0.1 ? '%Z' : '%'));
  else if (m === 2) h = `${h}&s=${encodeURIComponent(JSON.stringify(randomValue(r)))}`;
  else if (m === 3) h = `#s=${encodeURIComponent('{"hull":'.repeat(Math.floor(r() * 2000)))}`;
  else if (m === 4) h = h.replace('#', '');
  else if (m === 5) h = `#s=${String.fromCharCode(...Array.from({ length: 50 }, () => Math.floor(r() * 0x2fff)))}`;
  return h;
}

test('fuzz: 3000 seeded random links decode without throwing, to values of the schema\'s shape', () => {
  const cases = everyFieldCases(fields);
  const r = rng(0x5eed);
  for (let i = 0; i < 3000; i++) {
    const h = randomHash(r, cases);
    let out;
    assert.doesNotThrow(() => { out = state.decode(h, tree); }, `case ${i}: ${h.slice(0, 200)}`);
    assert.ok(Array.isArray(out.notes));
    for (const n of out.notes) assert.equal(typeof n, 'string');
    if (out.scenario !== null) {
      conforms(out.scenario, tree, 'scenario');
      // Idempotent: what came out goes through again unchanged and without a note.
      const again = state.decode(state.encode(out.scenario, out.ui ?? {}), tree);
      assert.deepEqual(again.scenario, out.scenario, `case ${i}`);
      assert.deepEqual(again.notes, [], `case ${i}`);
    }
    if (out.ui !== null) conforms(out.ui, state.UI_SCHEMA, 'ui');
    assert.ok(!Object.prototype.hasOwnProperty.call(Object.prototype, 'polluted'));
  }
});

test('fuzz: what the core is handed from a cleaned link is refused with a message, never a crash', () => {
  const cases = everyFieldCases(fields);
  const r = rng(42);
  let ran = 0;
  for (let i = 0; i < 300; i++) {
    const out = state.decode(randomHash(r, cases), tree);
    if (!out.scenario) continue;
    // Static checks only (validation and the resolve step on a built-in hull): fast.
    const s = { ...out.scenario, hull: 'box_barge', duration_s: 1 };
    try { hw.hydrostatics(s); } catch (e) { assert.ok(e instanceof Error && e.message.length > 0, String(e)); }
    ran++;
  }
  assert.ok(ran > 50, `${ran} scenarios reached the core`);
});

test('fuzz: the kept runs read back from localStorage are checked', () => {
  const store = new Map();
  globalThis.localStorage = { getItem: (k) => store.get(k) ?? null, setItem: (k, v) => store.set(k, String(v)), removeItem: (k) => store.delete(k) };
  try {
    const r = rng(7);
    for (let i = 0; i < 500; i++) {
      const n = 1 + Math.floor(r() * 4);
      const run = { name: r() < 0.9 ? 'run' : randomValue(r), crest_position: Array.from({ length: n }, () => (r() < 0.9 ? r() : randomValue(r))),
        dynamic_angle_deg: Array.from({ length: r() < 0.9 ? n : n + 1 }, () => (r() < 0.8 ? 30 * r() : randomValue(r))),
        capsized: Array.from({ length: n }, () => (r() < 0.9 ? r() < 0.5 : randomValue(r))), extra: randomValue(r) };
      store.set('heelwave.runs.v1', r() < 0.9 ? JSON.stringify([run, randomValue(r)]) : String(randomValue(r)));
      const runs = state.loadRuns();
      assert.ok(Array.isArray(runs));
      for (const k of runs) {
        assert.equal(typeof k.name, 'string');
        assert.ok(!('extra' in k));
        assert.equal(k.crest_position.length, k.dynamic_angle_deg.length);
        assert.ok(k.crest_position.every(Number.isFinite));
        assert.ok(k.capsized.every((x) => typeof x === 'boolean'));
      }
    }
  } finally { delete globalThis.localStorage; }
});

test('a link carries the sweep runs shown, checked when read back', () => {
  const runs = [{ name: 'following 7.8 m/s', crest_position: [0, 0.5, 1], dynamic_angle_deg: [31.2, null, 30.1],
    max_roll_deg: [32, 40, 31], capsized: [false, true, false], t_moment_s: [10, 11, 12], energy_balance_dynamic_angle_deg: 30, lever_m: 0.5 }];
  const back = state.decode(state.encode({ hull: 'wigley' }, {}, runs), tree);
  assert.deepEqual(back.runs, runs);
  assert.deepEqual(back.notes, []);
  assert.equal(state.decode(state.encode({ hull: 'wigley' }, {}, []), tree).runs, null, 'no runs: no runs part');
  const bad = state.decode(`${state.encode({}, {})}&runs=${encodeURIComponent(JSON.stringify([{ name: 'x', crest_position: [0], dynamic_angle_deg: ['<b>'], capsized: [false] }, runs[0]]))}`, tree);
  assert.deepEqual(bad.runs, runs);
  assert.match(bad.notes.join(), /sweep runs could not be read/);
  assert.deepEqual(state.decode('#runs=5', tree).notes, ['the link\'s sweep runs: not a list, ignored']);
});
