// Which input a core message is about (www/messages.js): every field the form shows.
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import { loadCore, pageModule } from './core.mjs';

let hw, M;
before(async () => { hw = await loadCore(); M = await pageModule('messages.js'); });

test('the core\'s own messages land on the input of their field', () => {
  const cases = [
    [{ loading: { displacement_t: 1e9 } }, 'displacement'],
    [{ loading: { kg_m: 500 } }, 'kg'],
    [{ wave: { omega_rad_s: 50 } }, 'wave-value'],
    [{ wave: { steepness: 0.5 } }, 'height-value'],
    [{ speed_m_s: 31 }, 'speed-ms'],
    [{ heeling: { crest_position: 2 } }, 'crest'],
    [{ duration_s: 1e6 }, 'duration'],
    [{ initial_heel_deg: 80 }, 'heel0'],
    [{ hull: 'no-such-hull' }, 'hull'],
  ];
  for (const [s, id] of cases) {
    let msg = null;
    try { hw.hydrostatics(s); } catch (e) { msg = e.message; }
    assert.ok(msg, `${JSON.stringify(s)} is refused`);
    assert.equal(M.inputOf(msg), id, msg);
  }
  let msg = null;
  try { hw.crestPositions({ step: 0 }); } catch (e) { msg = e.message; }
  assert.equal(M.inputOf(msg), 'sweep-step', msg);
  assert.equal(M.inputOf('something else'), null);
});

test('every schema field the form maps is a field of the core', () => {
  const paths = new Set(hw.schema().fields.map((f) => f.path));
  for (const k of Object.keys(M.FIELD_INPUT)) {
    if (k.startsWith('crest') || k === 'decay_csv') continue;
    const group = [...paths].some((p) => p.startsWith(`${k}.`));
    assert.ok(paths.has(k) || group, `${k} is not a field (or group) of the core's schema`);
  }
});

test('the core\'s errors in the page\'s words: the input, the limit and the fix', () => {
  const W = { omega_rad_s: 0.6283, steepness: 0.02, heading_deg: 180 };
  const said = (f) => { try { f(); } catch (e) { return M.explain(e.message); } return null; };
  const cases = [
    [() => hw.hydrostatics({ loading: { displacement_t: 100 } }), 'displacement', /^Too light: DTMB 5415 cannot float at 100 t.*Enter a larger displacement/],
    [() => hw.hydrostatics({ loading: { draft_m: 1e-300 } }), 'draft', /^Too light: DTMB 5415 at a draft of .* m displaces only [\d.,]+ t.*Enter a larger draft/],
    [() => hw.hydrostatics({ loading: { displacement_t: 1e6 } }), 'displacement', /^Too heavy: DTMB 5415 floats at most 21,385\.5 t even fully immersed\. Enter a smaller displacement/],
    [() => hw.hydrostatics({ loading: { kg_m: 20 } }), 'kg', /^KG 20 m is above the deck \(16\.145 m above the base\): enter a KG below it/],
    [() => hw.hydrostatics({ loading: { draft_m: 20 } }), 'draft', /^A draft of 20 m is above the deck \(16\.145 m\)/],
    [() => hw.hydrostatics({ wave: { ...W, steepness: 0.2 } }), 'height-value', /^This wave would break: H\/λ = 0\.200.*Enter a lower steepness/],
    [() => hw.hydrostatics({ wave: { ...W, height_m: 30, steepness: null } }), 'height-value', /Enter a lower height/],
    [() => hw.simulate({ wave: { ...W, omega_rad_s: 0.01 }, duration_s: 5 }), 'height-value', /^This steepness gives a wave 12,327\.6 m high.*Enter a lower steepness/],
    [() => hw.simulate({ wave: { ...W, omega_rad_s: 0.01, height_m: 2, steepness: null }, duration_s: 5 }), 'wave-value', /change the wave frequency or the ship speed/],
    [() => hw.heeling({ heeling: { target_dynamic_angle_deg: 89 } }), 'moment-value', /vanishes at 77\.5°\. Enter a smaller angle/],
    [() => hw.decayFit('a,b\n1,2\n'), 'decay-csv', /^The record has 1 samples: a fit needs at least 20 lines/],
    [() => hw.simulate({ hydrodynamics: 'x.1', duration_s: 5 }), 'hydro', /only be used from the command line/],
  ];
  for (const [f, id, re] of cases) {
    const x = said(f);
    assert.ok(x, `${f} is refused`);
    assert.equal(x.id, id, x.precise);
    assert.match(x.text, re, x.precise);
    assert.doesNotMatch(x.text, /scenario field|`/, 'no developer notation');
  }
  // A message with no sentence of its own is said with the field's words, on its input (the
  // core's own message kept as the precise one).
  assert.deepEqual(M.explain('scenario field `duration_s` = 1e6: must be at most 7200 s'),
    { id: 'duration', text: 'Run length after the onset 1,000,000: must be at most 7200 s', precise: 'scenario field `duration_s` = 1e6: must be at most 7200 s' });
});

test('a core message about a sea-state field lands by that field, in plain words (the breaking limit of a sea)', () => {
  // The wording of the core's check may change: any reason the core gives is routed by its field.
  const hs = M.explain('scenario field `sea_state.hs_m` = 30: gives Hs/λp = 0.192 at Tp 10 s, above the breaking limit 1/7');
  assert.equal(hs.id, 'sea-state-hs-m');
  assert.doesNotMatch(hs.text, /`|sea_state|hs_m/);
  assert.equal(M.explain('scenario field `sea_state.tp_s` = 10: is too short for Hs 30 m (steepness above 1/7)').id, 'sea-period');
  assert.equal(M.explain('scenario field `sea_state.components[2].amplitude_m` = 9: is steeper than 1/7').id, 'sea-state-components');
});

test('the core holds a sea to the breaking limit (its statics refuse it), and the page says it by the field with the core\'s figures', () => {
  // The hydrostatics resolve the whole scenario, the sea with it: the page's statics after
  // every change give this message before any Run.
  const refused = (scenario) => {
    try { hw.hydrostatics(scenario); } catch (e) { return e.message; }
    return null;
  };
  // Hs 30 m at Tp 10 s: λp = g Tp²/2π = 156.13 m (g 9.81, the scenario's default), Hs/λp = 0.192.
  const lambdaP = (9.81 * 10 * 10) / (2 * Math.PI);
  const msg = refused({ sea_state: { hs_m: 30, tp_s: 10 } });
  assert.match(msg, /^scenario field `sea_state\.hs_m` = 30: /);
  const e = M.explain(msg);
  assert.equal(e.id, 'sea-state-hs-m');
  assert.equal(e.precise, msg);
  const steep = Number(/ m = ([\d.]+) \(λp/.exec(e.text)[1]);
  assert.ok(Math.abs(steep - 30 / lambdaP) < 5e-4, `${steep} against ${30 / lambdaP}`);
  assert.equal(Number(/ \/ ([\d.]+) m = /.exec(e.text)[1]), Math.round(lambdaP), e.text);
  assert.match(e.text, /^This sea would break: its steepness Hs\/λp = 30 m \/ 156 m = 0\.192 \(λp the wave length at the peak period 10 s\) is over the breaking limit 1\/7 \(0\.143\)\. Enter a lower Hs or a longer period\.$/);
  assert.doesNotMatch(e.text, /`|sea_state|hs_m|tp_s/);
  // Just under the limit (Hs/λp = 0.14), and a sea of the paper's kind: no word.
  assert.equal(refused({ sea_state: { hs_m: 0.14 * lambdaP, tp_s: 10 } }), null);
  assert.equal(refused({ sea_state: { hs_m: 4, tp_s: 9 } }), null);
  assert.equal(refused({}), null);
  // A sea under the limit (Hs/λp = 0.14) whose coarse band (5 components, γ 1) holds a short
  // wave over it: the core names Hs and the band.
  const band = refused({ sea_state: { hs_m: 0.14 * lambdaP, tp_s: 10, gamma: 1, component_count: 5 } });
  const be = M.explain(band);
  assert.equal(be.id, 'sea-state-hs-m', band);
  assert.match(be.text, /^One wave of this sea would break: its component [\d.]+ m high at [\d.]+ rad\/s \(λ [\d.]+ m\) has H\/λ = 0\.14\d, over the breaking limit 1\/7 \(0\.1429\)\. Enter a lower Hs, or more components or a wider band/, be.text);
  assert.doesNotMatch(be.text, /`|sea_state|hs_m|omega_\w+/);
  // One explicit component 10 m high at 1.2 rad/s: λ = 2πg/ω² = 42.8 m, H/λ = 0.234.
  const c = refused({ sea_state: { spectrum: 'components', components: [{ amplitude_m: 1, omega_rad_s: 0.5, phase_deg: 0 }, { amplitude_m: 5, omega_rad_s: 1.2, phase_deg: 0 }] } });
  const ce = M.explain(c);
  assert.equal(ce.id, 'sea-state-components', c);
  assert.match(ce.text, /^Component 2 would break: amplitude 5 m at 1\.2 rad\/s \(λ 43 m\) makes H\/λ = 0\.23\d, steeper than the breaking limit/, ce.text);
  assert.doesNotMatch(ce.text, /`|sea_state|amplitude_m|components\[/);
});
