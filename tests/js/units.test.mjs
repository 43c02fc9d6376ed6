// The form's conversions (www/units.js) go through the core and agree with the wave's formulas.
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import { loadCore, pageModule } from './core.mjs';

let hw, U, S;
before(async () => { hw = await loadCore(); U = await pageModule('units.js'); S = await pageModule('schema.js'); });

test('ω ↔ T ↔ λ through the core round-trip and match 2π/ω and 2π g/ω²', () => {
  const W = U.waveUnits(hw);
  for (const w of [0.3, 0.6283, 1.1, 4]) {
    for (const g of [9.81, 9.80665]) {
      assert.ok(Math.abs(W.valueOf('period', w, g) - 2 * Math.PI / w) < 1e-12);
      assert.ok(Math.abs(W.valueOf('length', w, g) - 2 * Math.PI * g / (w * w)) < 1e-9);
      for (const by of ['omega', 'period', 'length']) {
        const v = W.valueOf(by, w, g);
        assert.ok(Math.abs(W.omegaOf(by, v, g) - w) < 1e-12 * w, `${by} ${w}`);
      }
    }
  }
  assert.throws(() => W.omegaOf('period', 0, 9.81), /positive/);
});

test('a range converted to a period swaps its ends; knots are exact', () => {
  const W = U.waveUnits(hw);
  const f = S.buildSchema(hw.schema().fields).byPath.get('wave.omega_rad_s');
  const r = U.convertRange(f, (w) => W.valueOf('period', w, 9.81));
  assert.ok(Math.abs(r.min.value - 2 * Math.PI / 10) < 1e-12, 'the largest ω gives the shortest period');
  assert.equal(r.max, null, 'no period of ω = 0');
  assert.equal(U.convertedRangeText(r, 's'), 'at least 0.628 s');
  assert.ok(Math.abs(U.KNOT * 3600 - 1852) < 1e-12);
  const v = S.buildSchema(hw.schema().fields).byPath.get('speed_m_s');
  assert.equal(U.convertedRangeText(U.convertRange(v, (x) => x / U.KNOT), 'kn'), 'at least 0 and at most 58.3 kn');
});

test('the heading in words: named headings, both sides, folded angles, others as a number', () => {
  const { headingWords } = U;
  assert.equal(headingWords(180), 'head sea');
  assert.equal(headingWords(-180), 'head sea');
  assert.equal(headingWords(0), 'following sea');
  assert.equal(headingWords(360), 'following sea');
  assert.equal(headingWords(180, true), 'head');
  assert.equal(headingWords(0, true), 'following');
  assert.equal(headingWords(90), 'beam sea from starboard');
  assert.equal(headingWords(-90), 'beam sea from port');
  assert.equal(headingWords(270), 'beam sea from port');
  assert.equal(headingWords(135), 'bow quartering sea from starboard');
  assert.equal(headingWords(-45), 'stern quartering sea from port');
  assert.equal(headingWords(60), 'sea at heading 60°');
  assert.equal(headingWords(undefined), 'head sea');
});
