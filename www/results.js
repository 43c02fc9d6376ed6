// The results: the numbers of the last simulation and sweep, the hydrostatics table, the
// kept sweep runs and the charts of the results, with stale results marked as such. Reads
// `session`; writes the page only through textContent. `runName` is pure
// (tests/js/results.test.mjs).
import { session } from './session.js';
import { fmt, fmtIn, saveState, readForm } from './form.js';
import { headingWords } from './units.js';
import * as charts from './charts.js';
import * as state from './state.js';
import { lookup } from './glossary.js';
import { rollBanner } from './officer.js';
import { seaCaption } from './sea.js';

import { plainNames } from './messages.js';

const $ = (id) => document.getElementById(id);
export const EMPTY = {
  roll: 'Run a simulation to see the roll time history',
  motions: 'Run a simulation to see heave and pitch',
  sweep: 'Run a sweep to see the dynamic angle against the crest position',
  gz: 'Computing the GZ curve…',
  profile: 'Run a simulation to see the wave along the hull at the onset',
  sea: 'Run a simulation in a sea state to see the sea at G and the roll',
};

/**
 * Give a result the glossary's sentence as its tooltip and a “?” link to its entry (the
 * help layer opens on it), when the glossary has the term.
 */
export function explainTerm(box, labelEl, label) {
  const g = lookup(label);
  if (!g) return;
  box.title = g.text;
  const a = document.createElement('a');
  a.className = 'term';
  a.href = `#${g.id}`;
  // The "?" is drawn by CSS: the label's text stays the label (copying, tests, readers).
  a.setAttribute('aria-label', `${g.term}: what it means`);
  labelEl.append(a);
}

export function row(tbody, label, value, unit, digits = 3) {
  const tr = document.createElement('tr');
  const a = document.createElement('td'); a.textContent = label;
  explainTerm(tr, a, label);
  const b = document.createElement('td'); b.className = 'num';
  b.textContent = typeof value === 'string' ? value : fmt(value, digits);
  const c = document.createElement('td'); c.textContent = unit;
  tr.append(a, b, c);
  tbody.append(tr);
}

export function showHydro(r, f) {
  const h = r.hydro;
  $('hull-name').textContent = `${h.hull}, ${h.panels} panels`;
  const t = document.querySelector('#hydro-table tbody');
  t.replaceChildren();
  row(t, 'Displacement Δ', h.displacement_t, 't', 1);
  row(t, 'Draft at midships', h.draft_m, 'm');
  row(t, 'Draft AP / FP', `${fmt(h.draft_aft_m, 3)} / ${fmt(h.draft_fwd_m, 3)}`, 'm');
  row(t, 'Trim (bow up +)', h.trim_deg, '°');
  row(t, 'KG', h.kg_m, 'm');
  row(t, 'LCG from AP', h.lcg_m, 'm');
  row(t, 'LCB from AP', h.lcb_m, 'm');
  row(t, 'KB', h.kb_m, 'm');
  row(t, 'BMt', h.bmt_m, 'm');
  row(t, 'KMt', h.kmt_m, 'm');
  row(t, 'GMt', h.gmt_m, 'm');
  row(t, 'GML', h.gml_m, 'm', 1);
  row(t, 'Waterplane area', h.waterplane_area_m2, 'm²', 1);
  row(t, 'LCF from AP', h.lcf_m, 'm');
  row(t, 'Wetted area', h.wetted_area_m2, 'm²', 1);
  row(t, 'CB / CP / CM', `${fmt(h.cb, 3)} / ${fmt(h.cp, 3)} / ${fmt(h.cm, 3)}`, '');
  const u = document.querySelector('#heeling-table tbody');
  u.replaceChildren();
  const he = r.heeling;
  if (he) {
    const how = f.scenario.heeling?.cause ? 'of its cause' : f.ui.momentBy === 'angle' ? `sized for a ${fmtIn(f.scenario.heeling.target_dynamic_angle_deg)}° dynamic angle` : 'given';
    row(u, `Heeling lever (${how})`, he.lever_m, 'm');
    row(u, 'Heeling moment Δ·g·l', he.moment_kn_m, 'kN·m', 0);
    row(u, 'Static angle (GZ = l)', he.static_angle_deg, '°', 2);
    row(u, 'Dynamic angle (energy balance)', he.dynamic_angle_deg, '°', 2);
  }
  if (r.gz) {
    row(u, 'Deck-edge immersion', r.gz.deck_edge_immersion_deg, '°', 1);
    row(u, 'Vanishing angle', r.gz.vanishing_angle_deg, '°', 1);
  }
}

export function numberBox(dl, label, value, unit, { key = false, over = false, digits = 1, text = false } = {}) {
  const div = document.createElement('div');
  if (key) div.classList.add('key');
  if (text) div.classList.add('text');
  if (over) div.classList.add('over');
  const dt = document.createElement('dt'); dt.textContent = label;
  explainTerm(div, dt, label);
  const dd = document.createElement('dd');
  dd.textContent = typeof value === 'string' ? value : fmt(value, digits);
  if (unit) { const s = document.createElement('span'); s.className = 'u'; s.textContent = unit; dd.append(s); }
  div.append(dt, dd);
  dl.append(div);
}

/**
 * The roll result's banner: where the largest roll stands against the angles that matter,
 * green only when the criteria of the same loading pass and no limit was reached.
 */
export function showRollBanner(r) {
  const banner = $('capsize-banner');
  banner.hidden = false;
  // The rules' verdict of the same loading only (criteria of another form are not this run's).
  const sameCase = session.criteria && session.simCase
    && JSON.stringify(session.criteriaCase) === JSON.stringify(session.simCase.scenario);
  const b = rollBanner(r, sameCase ? session.criteria : null, (v) => fmt(v, 1));
  banner.className = b.cls;
  banner.textContent = b.text;
  const cause = $('moment-cause');
  cause.hidden = !r.moment_cause;
  cause.textContent = r.moment_cause ? `Heeling moment: ${plainNames(r.moment_cause)}` : '';
}

export function showSim(r) {
  $('results-empty').hidden = true;
  $('results-empty').classList.remove('void');
  showRollBanner(r);
  const dl = $('sim-numbers');
  dl.replaceChildren();
  const ref = r.energy_balance_dynamic_angle_deg;
  numberBox(dl, 'Dynamic angle (first peak)', r.dynamic_angle_deg, '°', { key: true, over: ref != null && r.dynamic_angle_deg > ref + 0.05 });
  numberBox(dl, 'Static angle (still water)', r.static_angle_deg, '°');
  numberBox(dl, 'Largest roll', r.max_roll_deg, '°');
  numberBox(dl, 'Mean roll (2nd half)', r.mean_roll_deg, '°');
  numberBox(dl, 'Still-water energy balance', ref, '°');
  const damping = $('sim-damping');
  damping.hidden = false;
  damping.textContent = dampingText(r.damping, fmt);
  const more = $('sim-more');
  more.replaceChildren();
  numberBox(more, 'Moment on at', r.t_moment_s, 's');
  numberBox(more, 'Peak at', r.t_peak_s, 's');
  numberBox(more, 'Crest position', r.crest_position, 'x/Lpp', { digits: 3 });
  numberBox(more, 'Heeling lever', r.lever_m, 'm', { digits: 3 });
  numberBox(more, 'Heeling moment', r.moment_kn_m, 'kN·m', { digits: 0 });
  numberBox(more, 'GMt', r.gm_m, 'm', { digits: 3 });
  numberBox(more, 'Natural roll period', r.natural_roll_period_s, 's', { digits: 2 });
  numberBox(more, 'Encounter frequency', r.encounter_frequency_rad_s, 'rad/s', { digits: 4 });
  numberBox(more, 'Wave length λ', r.wave_length_m, 'm');
  numberBox(more, 'Wave height H', r.wave_height_m, 'm', { digits: 2 });
  numberBox(more, 'Capsize angle', r.capsize_angle_deg, '°');
  numberBox(more, 'Start-up until', r.settle_time_s, 's');
  numberBox(more, 'Integrator steps', `${r.stats.accepted_steps} (+${r.stats.rejected_steps} rejected)`, '', { text: true });
  const notes = $('sim-notes');
  notes.replaceChildren();
  for (const n of [`hydrodynamics: ${r.hydrodynamics}`, ...r.notes]) {
    const li = document.createElement('li'); li.textContent = plainNames(n); notes.append(li);
  }
  $('dl-csv').disabled = false;
  $('dl-json').disabled = false;
}

/** Words for the core's damping sources (`damping.source` of the outputs). */
const DAMPING_SOURCES = {
  given: 'as given on the form',
  'hull file': 'from the hull file',
  ikeda: 'estimated from the hull form (Ikeda’s component method)',
  mixed: 'partly given, partly estimated',
  none: 'none: it could not be estimated',
};

/**
 * Whole percentages of `values` (≥ 0) that add up to 100 (the largest remainders round up),
 * so that a list of shares never reads 101 %.
 */
export function percentShares(values) {
  const total = values.reduce((a, v) => a + v, 0);
  if (!(total > 0)) return values.map(() => 0);
  const exact = values.map((v) => (100 * v) / total);
  const out = exact.map(Math.floor);
  let left = 100 - out.reduce((a, v) => a + v, 0);
  const order = exact.map((v, i) => [v - Math.floor(v), i]).sort((x, y) => y[0] - x[0]);
  for (const [, i] of order) { if (left <= 0) break; out[i] += 1; left -= 1; }
  return out;
}

/**
 * The roll damping a run used, in one sentence shown beside the roll: α and β with where
 * they come from, and for Ikeda's estimate its components' shares of the equivalent damping
 * at the reference roll amplitude, largest first (the core's `damping` object; absent when it
 * is the hull file's, as for the built-in hulls). `fmt(value, digits)` writes a number.
 */
export function dampingText(d, fmt) {
  if (!d) return 'Roll damping of this run: the hull file’s α and β (its particulars).';
  let text = `Roll damping of this run: α ${fmt(d.alpha_per_s, 4)} per second and β ${fmt(d.beta_per_rad, 4)} per radian, ${DAMPING_SOURCES[d.source] ?? d.source}`;
  const c = d.ikeda?.components;
  if (c) {
    const parts = [['friction', c.friction], ['wave making', c.wave], ['eddies', c.eddy], ['lift', c.lift],
      ['bilge keels', c.bilge_keel_normal + c.bilge_keel_hull_pressure]];
    const pct = percentShares(parts.map(([, v]) => Math.max(0, v)));
    const shown = parts.map(([n], i) => [n, pct[i]]).filter(([, p]) => p > 0).sort((x, y) => y[1] - x[1]);
    if (shown.length) {
      text += `; at ${fmt(d.ikeda.reference_amplitude_deg, 0)}° of roll its damping is ${shown.map(([n, p]) => `${n} ${p} %`).join(', ')}`;
    }
  }
  return `${text}.`;
}

/**
 * The last run failed (or was refused by the core): the simulation shown before was another
 * case's, so every number, banner, chart and download of it goes, and the card says why.
 * `reason` is the page's sentence for the failure.
 */
export function voidSim(reason) {
  const had = !!session.sim;
  session.sim = null;
  session.simCase = null;
  session.simStatics = null;
  for (const id of ['capsize-banner', 'moment-cause']) { $(id).hidden = true; $(id).textContent = ''; }
  $('sim-numbers').replaceChildren();
  $('sim-damping').hidden = true;
  $('sim-damping').textContent = '';
  $('sim-more').replaceChildren();
  $('sim-notes').replaceChildren();
  const empty = $('results-empty');
  empty.hidden = false;
  empty.classList.add('void');
  empty.textContent = `No result for the inputs on the form: ${reason}`
    + (had ? ' The earlier run’s numbers, charts and downloads were cleared, as they were of another case.' : '');
  $('dl-csv').disabled = true;
  $('dl-json').disabled = !hasResults();
  drawSimCharts();
  markStale(readForm());
}

/** Whether the page shows a result that "All results (JSON)" holds. */
export function hasResults() {
  return !!(session.sim || session.runs.length || session.probability || session.rollStats);
}

/** The wave profile of the last simulation, with the hull and floating of its own case. */
export function drawProfile() {
  const st = session.simStatics ?? session.statics;
  if (!session.sim || !st) return;
  charts.draw('chart-profile', { sim: session.sim, hydro: st.hydro, outline: st.outline }, EMPTY.profile);
}

export function drawSimCharts() {
  const sim = session.sim;
  charts.draw('chart-roll', sim ? { sim } : null, EMPTY.roll);
  charts.draw('chart-motions', sim ? { sim } : null, EMPTY.motions);
  // In a sea state: the sea's elevation at G and the roll over the whole run.
  const fig = $('fig-sea');
  const wasHidden = fig.hidden;
  fig.hidden = !sim?.sea_state;
  charts.draw('chart-sea', sim?.sea_state ? { sim } : null, EMPTY.sea);
  if (wasHidden && !fig.hidden) charts.redraw('chart-sea');
  if (sim) drawProfile(); else charts.draw('chart-profile', null, EMPTY.profile);
}

/** The last sweep failed: the summary of the one before (another case) goes. */
export function voidSweep() {
  session.lastSweep = null;
  $('sweep-summary').hidden = true;
  $('sweep-numbers').replaceChildren();
}

export function showSweepSummary(r, name, seconds, workers) {
  $('sweep-summary').hidden = false;
  $('sweep-h').textContent = `Last sweep: ${name}`;
  const dl = $('sweep-numbers');
  dl.replaceChildren();
  const pts = r.crest_position.map((c, i) => [c, r.dynamic_angle_deg[i]]).filter(([, a]) => a !== null);
  const ref = r.energy_balance_dynamic_angle_deg;
  if (pts.length) {
    const [cMax, aMax] = pts.reduce((m, p) => (p[1] > m[1] ? p : m));
    const [cMin, aMin] = pts.reduce((m, p) => (p[1] < m[1] ? p : m));
    numberBox(dl, `Largest dynamic angle (crest at ${fmt(cMax, 2)})`, aMax, '°', { key: true, over: ref != null && aMax > ref + 0.05 });
    numberBox(dl, `Smallest (crest at ${fmt(cMin, 2)})`, aMin, '°');
  }
  const above = ref == null ? 0 : pts.filter(([, a]) => a > ref + 0.05).length;
  numberBox(dl, `Positions above ${fmt(ref, 1)}°`, `${above} of ${r.crest_position.length}`, '');
  const caps = r.capsized.filter(Boolean).length;
  numberBox(dl, 'Capsizes', `${caps}`, '', { over: caps > 0 });
  numberBox(dl, 'Time', `${fmt(seconds, 1)} s on ${workers} worker${workers > 1 ? 's' : ''}`, '', { text: true });
}

export function drawRuns() {
  const runs = session.runs;
  charts.draw('chart-sweep', { runs }, EMPTY.sweep);
  const ul = $('runs');
  ul.replaceChildren();
  runs.forEach((r, i) => {
    const li = document.createElement('li');
    const sw = document.createElement('span');
    sw.className = `swatch c${i % 6}`;
    sw.setAttribute('aria-hidden', 'true');
    const name = document.createElement('span');
    name.textContent = r.name;
    const rm = document.createElement('button');
    rm.type = 'button';
    rm.textContent = '×';
    rm.setAttribute('aria-label', `Remove the run ${r.name}`);
    rm.addEventListener('click', () => { runs.splice(i, 1); state.saveRuns(runs); drawRuns(); saveState(readForm()); });
    li.append(sw, name, rm);
    ul.append(li);
  });
  $('clear-runs').disabled = runs.length === 0;
  $('dl-sweep-csv').disabled = runs.length === 0;
  $('dl-json').disabled = !hasResults();
}

/**
 * A short name of a sweep's case for the legend: what differs from the page's default
 * (`pageDefault`, the core's defaults in its default wave), unique among `taken` names.
 */
export function runName(f, pageDefault, taken) {
  const s = f.scenario;
  const parts = [];
  if (!s.wave) parts.push('still water', `${fmtIn(Number(s.speed_m_s.toFixed(2)))} m/s`);
  else {
    parts.push(headingWords(s.wave.heading_deg, true));
    parts.push(`${fmtIn(Number(s.speed_m_s.toFixed(2)))} m/s`);
    if (s.wave.height_m != null) parts.push(`H=${fmtIn(Number(s.wave.height_m.toFixed(2)))} m`);
    else if (s.wave.steepness > 0) parts.push(`H=λ/${fmtIn(Number((1 / s.wave.steepness).toFixed(1)))}`);
    else parts.push('H=0');
    if (Math.abs(s.wave.omega_rad_s - pageDefault.wave.omega_rad_s) > 5e-5) parts.push(`ω=${fmt(s.wave.omega_rad_s, 3)}`);
  }
  if (f.ui.hullFile) parts.push(f.ui.hullFile);
  else if (s.hull !== pageDefault.hull) parts.push(s.hull);
  const h = s.heeling;
  if (h.lever_m != null) parts.push(`l=${fmt(h.lever_m, 3)} m`);
  else if (h.target_dynamic_angle_deg !== pageDefault.heeling.target_dynamic_angle_deg) parts.push(`for ${fmtIn(h.target_dynamic_angle_deg)}°`);
  if (h.shape === 'pulse') parts.push(`pulse ${fmtIn(h.pulse_roll_periods)} T`);
  if (s.hydrodynamics !== 'none') parts.push(s.hydrodynamics);
  let name = parts.join(' ');
  const names = new Set(taken);
  for (let k = 2; names.has(name); k++) name = `${parts.join(' ')} (${k})`;
  return name;
}


/** The charts drawn from the last simulation (marked with it when it is out of date). */
const SIM_FIGURES = ['fig-roll', 'fig-motions', 'fig-profile', 'fig-sea'];

/**
 * Mark the results, and every chart drawn from them, as out of date when the form no longer
 * holds their case (each with a button to run it again); clear the marks when it does.
 */
export function markStale(f) {
  const now = JSON.stringify(f.scenario);
  const simStale = !!(session.sim && session.simCase) && now !== JSON.stringify(session.simCase.scenario);
  $('stale').hidden = !simStale;
  $('results').classList.toggle('is-stale', simStale);
  for (const id of SIM_FIGURES) {
    const fig = $(id);
    fig.classList.toggle('is-stale', simStale);
    fig.querySelector('.stale-note').hidden = !simStale;
  }
  // The hydrostatics of an earlier form (new ones computing, or the form refused) are dimmed
  // until the statics of this one land, so that no card reads as another hull's numbers.
  const staticsStale = !!(session.statics && session.staticsCase) && now !== JSON.stringify(session.staticsCase);
  $('hydro-card').classList.toggle('is-stale', staticsStale);
  const last = session.lastSweep;
  const sweepStale = !!last && (now !== JSON.stringify(last.scenario) || JSON.stringify(f.ui.sweep) !== JSON.stringify(last.sweep));
  $('sweep-stale').hidden = !sweepStale;
  $('sweep-summary').classList.toggle('is-stale', sweepStale);
}

/**
 * One line saying which case a chart shows (hull, loading, wave, speed, moment,
 * hydrodynamics), for the caption of a downloaded chart. `hydro` (hydrostatics of the case)
 * and `sim` (its simulation) fill in what the form leaves to the hull; either may be null.
 */
export function caseCaption(f, hydro = null, sim = null) {
  const s = f.scenario;
  const L = s.loading || {};
  const parts = [`heelwave · ${f.ui?.hullFile || hydro?.hull || s.hull}`];
  const disp = L.displacement_t ?? hydro?.displacement_t;
  const kg = L.kg_m ?? hydro?.kg_m;
  const load = [disp != null ? `Δ ${fmt(disp, 0)} t` : (L.draft_m != null ? `T ${fmt(L.draft_m, 2)} m` : null), kg != null ? `KG ${fmt(kg, 3)} m` : null].filter(Boolean);
  if (load.length) parts.push(load.join(', '));
  if (s.sea_state) parts.push(seaCaption(s.sea_state, fmt));
  else if (!s.wave) parts.push('still water');
  else {
    const w = s.wave;
    const sea = headingWords(w.heading_deg);
    const h = w.height_m != null ? `H ${fmt(w.height_m, 2)} m` : `H/λ ${w.steepness > 0 ? `1/${fmt(1 / w.steepness, 1)}` : '0'}`;
    parts.push(`${sea} ω ${fmt(w.omega_rad_s, 4)} rad/s, ${h}`);
  }
  parts.push(`V ${fmt(s.speed_m_s, 2)} m/s`);
  const h = s.heeling || {};
  const lever = sim?.lever_m ?? h.lever_m;
  const moment = sim?.moment_kn_m;
  let m = lever != null ? `lever ${fmt(lever, 3)} m` : `lever for ${fmtIn(h.target_dynamic_angle_deg)}° dynamic`;
  if (moment != null) m += ` (${fmt(moment, 0)} kN·m)`;
  m += h.shape === 'pulse' ? `, pulse ${fmtIn(h.pulse_roll_periods)} T` : ', step';
  if (!s.sea_state) m += h.phase_at_g_deg != null ? `, phase at G ${fmtIn(h.phase_at_g_deg)}°` : `, crest ${fmtIn(h.crest_position)} Lpp`;
  parts.push(m);
  parts.push(`hydrodynamics ${s.hydrodynamics}`);
  return parts.join(' · ');
}
