// Names of sweep runs (www/results.js): what differs from the page's default, unique.
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import { loadCore, pageModule } from './core.mjs';

let hw, R, S;
before(async () => { hw = await loadCore(); R = await pageModule('results.js'); S = await pageModule('schema.js'); });

test('a run is named by its heading, speed, height and what differs from the default', () => {
  const schema = S.buildSchema(hw.schema().fields);
  const def = { ...schema.defaults, wave: schema.waveDefaults };
  const f = (patch, ui = {}) => ({ scenario: S.deepMerge(def, patch), ui: { hullFile: null, ...ui } });
  assert.equal(R.runName(f({ speed_m_s: 7.8, wave: { heading_deg: 0, steepness: 0.025 }, hydrodynamics: 'none' }), def, []),
    'following 7.8 m/s H=λ/40');
  assert.equal(R.runName(f({}), def, []), 'head 0 m/s H=λ/50 strip');
  assert.equal(R.runName(f({}), def, ['head 0 m/s H=λ/50 strip']), 'head 0 m/s H=λ/50 strip (2)');
  assert.equal(R.runName(f({ heeling: { target_dynamic_angle_deg: 25 }, hull: 'wigley' }), def, []), 'head 0 m/s H=λ/50 wigley for 25° strip');
  assert.equal(R.runName(f({ wave: null }), def, []), 'still water 0 m/s strip');
  assert.equal(R.runName(f({ hull: 'x.stl' }, { hullFile: 'x.stl' }), def, []), 'head 0 m/s H=λ/50 x.stl strip');
});

test('the roll damping of a run in one sentence: α, β, where from, and Ikeda\'s shares adding up to 100 %', () => {
  const fmt = (v, d) => v.toFixed(d);
  assert.equal(R.dampingText(undefined, fmt), 'Roll damping of this run: the hull file’s α and β (its particulars).');
  // Shares 1 : 74.4 : 25.6 of friction, wave making, eddies round to 1 + 74 + 26 = 101 one
  // by one; the largest remainders make 100.
  assert.deepEqual(R.percentShares([1, 74.4, 25.6]), [1, 74, 25]);
  assert.deepEqual(R.percentShares([1, 1, 1]), [34, 33, 33]);
  assert.deepEqual(R.percentShares([0, 0]), [0, 0]);
  const d = {
    alpha_per_s: 0.01681, beta_per_rad: 0.1403, source: 'ikeda',
    ikeda: { reference_amplitude_deg: 10, components: { friction: 1, wave: 74.4, eddy: 25.6, lift: 0, bilge_keel_normal: 0, bilge_keel_hull_pressure: 0 } },
  };
  assert.equal(R.dampingText(d, fmt), 'Roll damping of this run: α 0.0168 per second and β 0.1403 per radian, '
    + 'estimated from the hull form (Ikeda’s component method); at 10° of roll its damping is wave making 74 %, eddies 25 %, friction 1 %.');
  assert.match(R.dampingText({ alpha_per_s: 0.02, beta_per_rad: 0, source: 'given' }, fmt), /α 0\.0200 per second and β 0\.0000 per radian, as given on the form\.$/);
});
