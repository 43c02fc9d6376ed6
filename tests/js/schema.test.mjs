// The page's view of the core's schema (www/schema.js) against the core itself.
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import { loadCore, pageModule } from './core.mjs';

let hw, S;
before(async () => { hw = await loadCore(); S = await pageModule('schema.js'); });

test('every field of the core\'s schema is in the page\'s tree, with its kind', () => {
  const fields = hw.schema().fields;
  const { tree, byPath } = S.buildSchema(fields);
  assert.ok(fields.length >= 28, `${fields.length} fields`);
  for (const f of fields) {
    let node = tree;
    for (const p of f.path.split('.')) node = node.fields[p];
    assert.ok(node, f.path);
    assert.equal(node.t, { number: 'num', text: 'str', choice: 'enum', object: 'obj', list: 'list', boolean: 'bool' }[f.kind], f.path);
    assert.equal(!!node.nullable, f.optional, f.path);
    assert.equal(byPath.get(f.path), f);
  }
  assert.ok(tree.fields.heeling.fields.phase_at_g_deg, 'heeling.phase_at_g_deg is in the tree');
});

test('the defaults built from the schema are the core\'s default scenario', () => {
  const { defaults, waveDefaults } = S.buildSchema(hw.schema().fields);
  const core = hw.defaultScenario();
  // The core leaves absent optional fields out of its JSON; the schema gives them as null.
  assert.deepEqual(S.deepMerge(defaults, core), defaults);
  assert.equal(defaults.wave, null);
  assert.equal(defaults.heeling.crest_position, 0.494);
  assert.equal(waveDefaults.steepness, 0.02);
  assert.deepEqual(Object.keys(waveDefaults).sort(), ['heading_deg', 'height_m', 'omega_rad_s', 'steepness']);
});

test('ranges read as the core states them, and are checked at their ends', () => {
  const { byPath } = S.buildSchema(hw.schema().fields);
  const disp = byPath.get('loading.displacement_t');
  assert.equal(S.rangeText(disp), 'above 0 and at most 10,000,000 t');
  assert.equal(S.inRange(disp, 0), false);
  assert.equal(S.inRange(disp, 1e-9), true);
  assert.equal(S.inRange(disp, 1e7), true);
  assert.equal(S.inRange(disp, 1e7 * (1 + 1e-15)), false);
  assert.equal(S.inRange(disp, NaN), false);
  const angle = byPath.get('heeling.target_dynamic_angle_deg');
  assert.equal(S.rangeText(angle), 'above 0 and below 90 deg');
  assert.equal(S.rangeText(byPath.get('solver.rtol')), 'at least 1e-12 and at most 0.01');
});

test('clean drops unknown fields, wrong types and numbers out of range, naming them', () => {
  const { tree } = S.buildSchema(hw.schema().fields);
  const notes = [];
  const v = S.clean({
    hull: 'wigley', loading: { kg_m: 1e9, kxx_m: 5, evil: '<img>' }, wave: null, speed_m_s: '3',
    heeling: { phase_at_g_deg: 45, shape: 'square' }, extra: 1,
  }, tree, '', notes);
  assert.deepEqual(v, { hull: 'wigley', loading: { kxx_m: 5 }, wave: null, heeling: { phase_at_g_deg: 45 } });
  assert.equal(notes.length, 5);
  assert.match(notes.join('\n'), /loading\.kg_m = 1e9: must be at least -100 and at most 200 m, ignored/);
  assert.match(notes.join('\n'), /unknown field `loading\.evil`/);
  assert.match(notes.join('\n'), /unknown field `extra`/);
  assert.match(notes.join('\n'), /heeling\.shape: must be one of step, pulse/);
  assert.match(notes.join('\n'), /speed_m_s: not a number/);
});

test('getAt and setAt walk dotted paths', () => {
  const o = {};
  S.setAt(o, 'a.b.c', 1);
  assert.deepEqual(o, { a: { b: { c: 1 } } });
  assert.equal(S.getAt(o, 'a.b.c'), 1);
  assert.equal(S.getAt(o, 'a.x.c'), undefined);
  assert.equal(S.getAt({ a: null }, 'a.b'), undefined);
});
