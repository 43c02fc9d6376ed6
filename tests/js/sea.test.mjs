// The sea state of the page (www/sea.js, messages.js): the explicit components as text
// against the core's item fields, the options' checks, the caption of a sea, and the core's
// sea-state messages said in the page's words by the field they are about.
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { loadCore, pageModule, www } from './core.mjs';

let hw, S, M, G, items;
before(async () => {
  hw = await loadCore();
  S = await pageModule('sea.js');
  M = await pageModule('messages.js');
  G = await pageModule('glossary.js');
  items = hw.schema().fields.find((f) => f.path === 'sea_state.components').items;
});

test('explicit components read from text with the core\'s ranges, and written back', () => {
  const ok = S.parseComponents('# a, ω, phase\n1.5, 0.6283, 30\n0.5 0.9\n\n', items);
  assert.deepEqual(ok.errors, []);
  assert.deepEqual(ok.components, [
    { amplitude_m: 1.5, omega_rad_s: 0.6283, phase_deg: 30 },
    { amplitude_m: 0.5, omega_rad_s: 0.9, phase_deg: 0 },
  ]);
  assert.deepEqual(S.parseComponents(S.componentsText(ok.components), items).components, ok.components);
  const bad = S.parseComponents('1\n1, 0, 0\n1, 1, 400\nx, 1', items);
  assert.equal(bad.components.length, 0);
  assert.match(bad.errors[0], /^line 1: give the amplitude/);
  assert.match(bad.errors[1], /^line 2: the frequency must be above 0 and at most 10 rad\/s/);
  assert.match(bad.errors[2], /^line 3: the phase must be at least -360 and at most 360 deg/);
  assert.match(bad.errors[3], /^line 4: “x” is not a number/);
  // The core takes what the page reads.
  const r = hw.hydrostatics({ sea_state: { spectrum: 'components', components: ok.components } });
  assert.ok(r.displacement_t > 0);
});

test('the options are checked as the core checks them', () => {
  assert.deepEqual(S.checkOptions({ onsets: 50, seeds: 2, record_s: 600, confidence: 0.95 }), []);
  const bad = S.checkOptions({ onsets: 0, seeds: 1.5, record_s: 5, confidence: 1 });
  assert.deepEqual(bad.map(([k]) => k), ['onsets', 'seeds', 'record_s', 'confidence']);
  assert.match(bad[1][1], /whole number at least 1 and at most 1,000/);
  // The ranges agree with the core's: the edges pass there and just outside do not.
  const sc = { sea_state: { hs_m: 2, tp_s: 9, component_count: 4, seed: 1 }, hydrodynamics: 'none' };
  for (const [k, [lo, hi]] of Object.entries(S.PROBABILITY_RANGES)) {
    for (const [v, good] of [[lo, true], [hi, true], [lo - (k === 'confidence' ? 0.01 : 1), false], [hi + (k === 'confidence' ? 0.0005 : 1), false]]) {
      let e = null;
      try { hw.estimateCost('probability', sc, { [k]: v }); } catch (x) { e = x.message; }
      assert.equal(e === null, good, `${k} = ${v}: ${e}`);
      assert.equal(S.checkOptions({ [k]: v }).length === 0, good, `page ${k} = ${v}`);
    }
  }
  const d = hw.optionDefaults();
  assert.equal(d.probability.onsets, 50);
  assert.equal(d.roll_stats.record_s, 900);
});

test('the caption of a sea', () => {
  const f = (v, d) => v.toFixed(d);
  assert.equal(S.seaCaption({ spectrum: 'jonswap', hs_m: 4, tp_s: 10, gamma: 3.3, component_count: 200, seed: 1, heading_deg: 180 }, f),
    'head sea JONSWAP Hs 4.00 m Tp 10.0 s γ 3.3, 200 components, seed 1');
  assert.equal(S.seaCaption({ spectrum: 'ittc', hs_m: 2, tp_s: null, tz_s: 7, component_count: 50, seed: 3, heading_deg: 0 }, f),
    'following sea ITTC Hs 2.00 m Tz 7.0 s, 50 components, seed 3');
  assert.equal(S.seaCaption({ spectrum: 'components', components: [{}], heading_deg: 180 }, f), 'head sea of 1 explicit component');
});

test('the core\'s sea-state messages land on their field in plain words', () => {
  const refused = (s) => { try { hw.hydrostatics(s); } catch (e) { return e.message; } return null; };
  const cases = [
    [{ sea_state: { hs_m: 0 } }, 'sea-state-hs-m'],
    [{ sea_state: { tp_s: 0.5 } }, 'sea-period'],
    [{ sea_state: { gamma: 30 } }, 'sea-state-gamma'],
    [{ sea_state: { component_count: 0 } }, 'sea-state-component-count'],
    [{ sea_state: { heading_deg: 90 } }, 'heading'],
    [{ sea_state: { spectrum: 'components', components: [{ amplitude_m: 1, omega_rad_s: 20 }] } }, 'sea-state-components'],
  ];
  for (const [s, id] of cases) {
    const msg = refused(s);
    assert.ok(msg, JSON.stringify(s));
    assert.equal(M.explain(msg).id, id, msg);
  }
  const plain = [
    [{ sea_state: { tp_s: null, tz_s: 29.9, gamma: 1 } }, 'sea-period', /peak period of [\d.]+ s, outside the 1–40 s/],
    [{ sea_state: { omega_min_rad_s: 1, omega_max_rad_s: 1.005 } }, 'sea-state-omega-max-rad-s', /at least 1 % above the lowest/],
    [{ sea_state: { spectrum: 'components' } }, 'sea-state-components', /at least one wave component/],
  ];
  for (const [s, id, re] of plain) {
    const msg = refused(s);
    assert.ok(msg, JSON.stringify(s));
    const x = M.explain(msg);
    assert.equal(x.id, id, msg);
    assert.match(x.text, re);
    assert.doesNotMatch(x.text, /`/, 'no field names of the core');
  }
  // A sweep in a sea state, and the statistics without one.
  let msg = null;
  try { hw.sweepPositions({ sea_state: { component_count: 4 }, hydrodynamics: 'none' }, [0.5], false); } catch (e) { msg = e.message; }
  assert.match(M.explain(msg).text, /The crest sweep needs a regular wave or still water.*“Probability” under Analyses/);
  msg = null;
  try { hw.estimateCost('probability', {}, {}); hw.probability({ hydrodynamics: 'none', duration_s: 10 }, { onsets: 1, seeds: 1, record_s: 10 }); } catch (e) { msg = e.message; }
  assert.match(M.explain(msg).text, /needs a sea state: choose “sea state \(irregular\)”/);
});

test('every label of the sea fields and the statistics has a glossary entry', () => {
  for (const label of Object.values(S.SEA_LABELS)) assert.ok(G.lookup(label), label);
  const src = fs.readFileSync(path.join(www, 'probability.js'), 'utf8');
  const labels = [...src.matchAll(/numberBox\(dl, [`'"]([^`'"$]+)/g)].map((m) => m[1]);
  assert.ok(labels.length >= 12, `${labels.length} labels`);
  assert.deepEqual(labels.filter((l) => !G.lookup(l)), []);
  const html = fs.readFileSync(path.join(www, 'index.html'), 'utf8');
  for (const m of html.matchAll(/<label for="(?:prob|rs)-[^"]+">([^<]+)/g)) assert.ok(G.lookup(m[1].trim()), m[1]);
  const named = [...html.matchAll(/data-term="([^"]+)"/g)].map((m) => m[1]);
  assert.ok(named.length >= 3);
  for (const t of named) assert.equal(G.lookup(t)?.term, t, t);
});

test('the sea line\'s figures are the core\'s (seaFigures): λp = g Tp²/2π, Tp from Tz, Hs = 4√m0 of components', () => {
  const sea = (o) => ({ sea_state: { spectrum: 'jonswap', hs_m: 4, tp_s: 10, tz_s: null, component_count: 32, seed: 1, heading_deg: 180, ...o } });
  const f = hw.seaFigures(sea({}));
  assert.equal(f.hs_m, 4);
  assert.equal(f.tp_s, 10);
  assert.ok(Math.abs(f.omega_p_rad_s - (2 * Math.PI) / 10) < 1e-12);
  assert.ok(Math.abs(f.lambda_p_m - (9.81 * 100) / (2 * Math.PI)) < 1e-9, `λp ${f.lambda_p_m}`);
  // The scenario's gravity, not a constant of the page.
  const g = hw.seaFigures({ ...sea({}), water: { density_kg_m3: 1025, gravity_m_s2: 9.7 } });
  assert.ok(Math.abs(g.lambda_p_m - (9.7 * 100) / (2 * Math.PI)) < 1e-9);
  // ITTC (Bretschneider): Tp = 1.408 Tz (the moment ratio of the shape, to 3 digits).
  const t = hw.seaFigures(sea({ spectrum: 'ittc', tp_s: null, tz_s: 7 }));
  assert.ok(Math.abs(t.tp_s / 7 - 1.408) < 1e-3, `Tp/Tz ${t.tp_s / 7}`);
  const c = hw.seaFigures({ sea_state: { spectrum: 'components', components: [{ amplitude_m: 1, omega_rad_s: 0.6, phase_deg: 0 }, { amplitude_m: 2, omega_rad_s: 0.8, phase_deg: 90 }], heading_deg: 180 } });
  assert.ok(Math.abs(c.hs_m - 4 * Math.sqrt(2.5)) < 1e-12, `Hs ${c.hs_m}`);
  assert.equal(c.tp_s, null);
  assert.throws(() => hw.seaFigures({}), /no sea_state/);
});

test('the time left of a probability run is measured on the run: the first record, then the onsets', () => {
  // Before a tenth of the first record: nothing measured, the page gives the core's estimate.
  assert.equal(S.timeLeft({ t: 0.5, records: 0.05, seeds: 2, done: 0, total: 100, firstRecordS: null, seconds: 20 }), null);
  // A quarter of the first of 2 records in 2 s: a record takes 8 s; the onsets at the
  // estimate less the records (20 − 16 s over 100 onsets): 1.75 × 8 + 100 × 0.04 = 18 s.
  const a = S.timeLeft({ t: 2, records: 0.25, seeds: 2, done: 0, total: 100, firstRecordS: null, seconds: 20 });
  assert.ok(Math.abs(a - 18) < 1e-9, a);
  // The first record took 8 s, then 10 onsets in 5 s: 0.5 s an onset; left one record and 90
  // onsets: 8 + 45 = 53 s, whatever the estimate said.
  const b = S.timeLeft({ t: 13, records: 1, seeds: 2, done: 10, total: 100, firstRecordS: 8, seconds: 20 });
  assert.ok(Math.abs(b - 53) < 1e-9, b);
  // Done: nothing left.
  assert.equal(S.timeLeft({ t: 66, records: 2, seeds: 2, done: 100, total: 100, firstRecordS: 8, seconds: 20 }), 0);
});
