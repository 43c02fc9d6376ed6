// The pure parts of the officer's page (www/officer.js): field ids, the cause's fields, the
// overall verdict of the criteria rows (alternatives included), the roll banner that is never
// a green pass when a rule fails, and the weather criterion's areas the chart draws (the
// core's `criteriaChart`, checked against the closed-form areas of a linear GZ and against
// the areas the core's criterion computed).
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import { loadCore, pageModule } from './core.mjs';

let O, hw;
before(async () => { O = await pageModule('officer.js'); hw = await loadCore(); });

const row = (o) => ({ rule: 'IS Code', clause: '2.2.1', quantity: 'q', value: 1, required: 0.5, unit: 'm', margin: 0.5, pass: true, ...o });

test('field ids follow the scenario path', () => {
  assert.equal(O.fieldId('criteria.windage_area_m2'), 'criteria-windage-area-m2');
  assert.equal(O.fieldId('heeling.cause.weight_t'), 'heeling-cause-weight-t');
  assert.equal(O.fieldId('hull_lpp_m'), 'hull-lpp-m');
});

test('each cause shows only its own fields', () => {
  assert.deepEqual(O.causeFields('weight_shift'), ['heeling.cause.weight_t', 'heeling.cause.transverse_m']);
  assert.equal(O.causeFields('crane_lift').length, 5);
  assert.deepEqual(O.causeFields('wind'), []);
  assert.deepEqual(O.causeFields('angle'), []);
  assert.ok(O.isCause('crowding') && !O.isCause('lever') && !O.isCause('angle'));
  for (const kind of ['weight_shift', 'crane_lift']) for (const p of O.causeFields(kind)) assert.ok(O.GROUPS['cause-fields'].includes(p), p);
});

test('the verdict fails when a row fails, and alternatives pass when one passes', () => {
  const ok = O.verdictOf({ all_pass: true, rows: [row(), row({ clause: '2.2.2' })] });
  assert.equal(ok.pass, true);
  assert.match(ok.text, /2 of 2 rows pass\.$/);
  const bad = O.verdictOf({ all_pass: false, rows: [row(), row({ clause: '2.2.3', quantity: 'GZ at 30°', pass: false, margin: -0.1 })] });
  assert.equal(bad.pass, false);
  assert.equal(bad.failed.length, 1);
  assert.match(bad.text, /FAILS 1 of 2.*2\.2\.3 GZ at 30°/);
  const alt = O.verdictOf({ all_pass: true, rows: [row({ alternative: 'pure loss', pass: false }), row({ alternative: 'pure loss', pass: true })] });
  assert.equal(alt.pass, true, 'one way of the alternative passes');
  // The headline counts the rows as the table shows them: one "pass", one "the other way passes".
  assert.match(alt.text, /1 of 2 rows pass; 1 row is a way of a criterion that its other way meets\.$/);
  assert.doesNotMatch(alt.text, /Every criterion checked passes/);
  const altBad = O.verdictOf({ all_pass: false, rows: [row({ alternative: 'pr', pass: false }), row({ alternative: 'pr', pass: false })] });
  assert.equal(altBad.pass, false);
  assert.equal(O.verdictOf(null).pass, false, 'no result is no pass');
});

test('the roll banner is never green when a criterion fails or an angle limit is reached', () => {
  const sim = { capsized: false, max_roll_deg: 34.2, capsize_angle_deg: 70, angle_limits: { reached: ['deck_edge'], summary: 'The largest roll 34.2° is past the deck-edge immersion 23.7°.' } };
  const pass = { all_pass: true, rows: [row()] };
  const fail = { all_pass: false, rows: [row({ pass: false })] };
  let b = O.rollBanner(sim, pass);
  assert.equal(b.cls, 'banner warn', 'past the deck edge');
  assert.match(b.text, /deck-edge immersion 23\.7°/);
  b = O.rollBanner({ ...sim, angle_limits: { reached: [], summary: 'Below every limit.' } }, fail);
  assert.equal(b.cls, 'banner warn');
  assert.match(b.text, /fails the stability criteria/);
  b = O.rollBanner({ ...sim, angle_limits: { reached: [], summary: 'Below every limit.' } }, pass);
  assert.equal(b.cls, 'banner good');
  assert.doesNotMatch(b.text, /safe/i);
  b = O.rollBanner({ ...sim, angle_limits: { reached: [], summary: 'x' } }, null);
  assert.equal(b.cls, 'banner neutral', 'not green before the criteria are known');
  b = O.rollBanner({ ...sim, capsized: true, capsize_time_s: 12 }, pass);
  assert.equal(b.cls, 'banner bad');
});

/** Area of a polygon [[x, y]…] by the shoelace formula. */
const area = (pts) => Math.abs(pts.reduce((s, [x, y], i) => { const [x2, y2] = pts[(i + 1) % pts.length]; return s + x * y2 - x2 * y; }, 0)) / 2;

test('areas a and b of the weather criterion on a linear GZ match their closed form', () => {
  const heel = Array.from({ length: 91 }, (_, i) => i);
  const c = {
    curve: { heel_deg: heel, gz_m: heel.map((p) => 0.01 * p) },
    weather: { lw1_m: 0.1, lw2_m: 0.15, phi0_deg: 10, phi1_deg: 20, roll_back_heel_deg: -10, gust_intercept_deg: 15, phi2_deg: 40 },
  };
  const g = hw.criteriaChart(c, -10, 60, null);
  // ∫_{-10}^{15} (0.15 − 0.01 φ) dφ and ∫_{15}^{40} (0.01 φ − 0.15) dφ, in m·deg.
  assert.ok(Math.abs(area(g.area_a) - 3.125) < 1e-6, `area a ${area(g.area_a)}`);
  assert.ok(Math.abs(area(g.area_b) - 3.125) < 1e-6, `area b ${area(g.area_b)}`);
  assert.deepEqual(g.curve[0], [-10, -0.1], 'odd about upright');
  assert.equal(g.curve.at(-1)[0], 60);
  const none = hw.criteriaChart({ curve: c.curve, weather: null }, 0, 60, null);
  assert.deepEqual([none.area_a, none.area_b, none.lever], [[], [], []], 'no windage: no areas');
  const lever = hw.criteriaChart(c, 0, 10, { heel_deg: [0, 5], lever_m: [0.2, 0.1] }).lever;
  assert.deepEqual(lever.map(([, l]) => Number(l.toFixed(12))), [0.2, 0.18, 0.16, 0.14, 0.12, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1], 'the table rule: linear, held at the ends');
});

test('the chart\'s areas a and b are the ones the core\'s weather criterion computed', () => {
  const c = hw.criteria({ criteria: { windage_area_m2: 1200, windage_height_m: 8 } }, null);
  assert.ok(c.weather?.area_a_m_rad > 0, 'a weather criterion with both areas');
  const g = hw.criteriaChart(c, -30, 80, null);
  const rad = Math.PI / 180;
  // The polygons join 0.5° points of the same spline the core integrates: within 0.5 %.
  assert.ok(Math.abs(area(g.area_a) * rad / c.weather.area_a_m_rad - 1) < 5e-3, `a ${area(g.area_a) * rad} vs ${c.weather.area_a_m_rad}`);
  assert.ok(Math.abs(area(g.area_b) * rad / c.weather.area_b_m_rad - 1) < 5e-3, `b ${area(g.area_b) * rad} vs ${c.weather.area_b_m_rad}`);
});
