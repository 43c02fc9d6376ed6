// The officer's parts of the page on the DOM (officer.js holds the pure parts): the fields
// made from the core's schema, their reading into and writing from the scenario, the
// criteria card and the weather criterion's GZ chart (canvas 2D, drawn here because the
// marks are the criteria's, not the core's plot).
import { session } from './session.js';
import { setAt } from './schema.js';
import { schemaField, schemaSpec } from './field-ui.js';
import {
  fieldId, LABELS, HINTS, FORM_LABELS, GROUPS, CAUSE_OPTIONS, causeFields, isCause, verdictOf,
} from './officer.js';

import { plainNames } from './messages.js';

const $ = (id) => document.getElementById(id);
export const DIMENSIONS = 'dimensions';

const spec = schemaSpec;

/** One field of the form, in the officer's words. */
function makeField(path) {
  return schemaField(path, { label: LABELS[path], hint: HINTS[path], choice: (c) => FORM_LABELS[c], absent: 'not given' });
}

/** Make every field of officer.js's groups, and the cause choices of "Moment given by". */
export function buildOfficerFields() {
  for (const [box, paths] of Object.entries(GROUPS)) {
    const el = $(box);
    for (const p of paths) el.append(makeField(p));
  }
  const by = $('moment-by');
  by.replaceChildren();
  for (const [v, text] of CAUSE_OPTIONS) { const o = document.createElement('option'); o.value = v; o.textContent = text; by.append(o); }
  const dims = document.createElement('option');
  dims.value = DIMENSIONS; dims.textContent = 'from its dimensions (Lpp, B, T, D, CB, CM)';
  $('hull').append(dims);
}

/**
 * Read the officer's fields into scenario `s` with the form's number reader `num(id, path,
 * {optional})`; `hullChoice` is the hull select's value and `by` the "Moment given by" choice.
 */
export function readOfficer(s, num, { hullChoice, by, file }) {
  const opt = (path) => num(fieldId(path), path, { optional: true });
  const req = (path) => num(fieldId(path), path);
  if (hullChoice === DIMENSIONS) {
    // The fields the form does not show (density, a displacement instead of CB) stay as given.
    const hs = { ...(s.hull_spec || {}), form: $(fieldId('hull_spec.form')).value };
    for (const p of GROUPS['dims-fields'].slice(1)) {
      const needed = ['hull_spec.lpp_m', 'hull_spec.beam_m', 'hull_spec.draft_m', 'hull_spec.depth_m'].includes(p);
      const v = needed ? req(p) : opt(p);
      const key = p.split('.')[1];
      if (v !== null) hs[key] = v; else delete hs[key];
    }
    s.hull_spec = hs;
  }
  // Not shown for the hull chosen: kept as the link gave them (the core says where they do
  // not apply); a change of hull in the form drops them (forgetHullFields).
  if (file) {
    for (const p of GROUPS['mesh-fields']) {
      const v = opt(p);
      if (v === null) delete s[p]; else s[p] = v;
    }
  }
  const fsm = opt('loading.free_surface_moment_t_m');
  setAt(s, 'loading.free_surface_moment_t_m', fsm ?? spec('loading.free_surface_moment_t_m').default ?? 0);
  s.criteria = { ...(s.criteria || {}) };
  for (const p of GROUPS['rules-fields'].slice(1)) {
    const key = p.split('.')[1];
    const f = spec(p);
    if (f.kind === 'boolean') { s.criteria[key] = $(fieldId(p)).checked; continue; }
    const v = opt(p);
    if (v === null) { if (f.default != null) s.criteria[key] = f.default; else delete s.criteria[key]; } else s.criteria[key] = v;
  }
  if (isCause(by)) {
    // The link's cause of this kind keeps what the form does not show; another kind starts afresh.
    const was = session.base?.heeling?.cause;
    const cause = was && (was.kind ?? 'moment') === by ? { ...structuredClone(was), kind: by } : { kind: by };
    for (const p of causeFields(by)) { const v = req(p); if (v !== null) cause[p.split('.')[2]] = v; }
    s.heeling.cause = cause;
  } else if (s.heeling) delete s.heeling.cause;
}

function putNum(path, v) {
  const el = $(fieldId(path));
  el.value = v == null ? '' : String(Number(Number(v).toPrecision(12)));
}

/** A change of hull in the form: the dimensions and a mesh's perpendiculars belong to the old one. */
export function forgetHullFields(base, hull) {
  if (hull !== DIMENSIONS) delete base.hull_spec;
  for (const p of GROUPS['mesh-fields']) { delete base[p]; $(fieldId(p)).value = ''; }
}

/** Write the officer's fields from scenario `s`; returns the "Moment given by" choice a cause makes (or null). */
export function writeOfficer(s) {
  const hs = s.hull_spec || {};
  $(fieldId('hull_spec.form')).value = hs.form || spec('hull_spec.form').choices[0];
  for (const p of GROUPS['dims-fields'].slice(1)) putNum(p, hs[p.split('.')[1]]);
  for (const p of GROUPS['mesh-fields']) putNum(p, s[p]);
  const fsm = s.loading?.free_surface_moment_t_m;
  putNum('loading.free_surface_moment_t_m', fsm ? fsm : null);
  const c = s.criteria || {};
  for (const p of GROUPS['rules-fields'].slice(1)) {
    const key = p.split('.')[1];
    const f = spec(p);
    if (f.kind === 'boolean') { $(fieldId(p)).checked = !!c[key]; continue; }
    putNum(p, c[key] != null && c[key] !== f.default ? c[key] : null);
  }
  const cause = s.heeling?.cause;
  for (const p of GROUPS['cause-fields']) putNum(p, cause?.[p.split('.')[2]]);
  if (!cause) return null;
  if (cause.kind === 'moment' || !cause.kind) return { by: 'moment', moment: cause.moment_kn_m };
  return { by: cause.kind };
}

/** Show only the fields of the hull source, the cause and the passenger ship. */
export function officerVisibility() {
  const hull = $('hull').value;
  $('dims-fields').hidden = hull !== DIMENSIONS;
  $('mesh-fields').hidden = hull !== '__file__';
  const by = $('moment-by').value;
  const used = new Set(causeFields(by));
  for (const p of GROUPS['cause-fields']) $(`f-${fieldId(p)}`).hidden = !used.has(p);
  $('cause-fields').hidden = used.size === 0;
  $('f-moment-value').hidden = isCause(by);
  const passenger = $(fieldId('criteria.passenger_ship')).checked || by === 'crowding';
  for (const p of ['criteria.crowding_persons', 'criteria.crowding_shift_m']) $(`f-${fieldId(p)}`).hidden = !passenger;
  // The gust is the wind's only.
  const gust = document.querySelector('input[name="shape"][value="gust"]');
  // Shown while checked too (a link may carry it): the core then says it needs the wind.
  gust.closest('label').hidden = by !== 'wind' && !gust.checked;
  $('study-note').hidden = by !== 'angle';
  const cause = $('cause-note');
  const words = {
    wind: 'The wind’s lever comes from the windage area and height of “Ship and loading” (IS Code 2.3: steady wind lw1; with the gust shape, the gust lw2 = 1.5 lw1 on the ship rolled to windward).',
    crowding: 'The passengers, their mass and shift are those of “Ship and loading” (IS Code 3.1), moved as a weight.',
    crane_lift: 'The load hangs from the boom head: G rises by w·(boom head − load KG)/Δ, and the lever is w·(outreach − y)·cos φ/Δ.',
    weight_shift: 'Lever w·d·cos φ/Δ: the heel follows from the GZ curve, not only from GM.',
  }[by];
  cause.hidden = !words;
  cause.textContent = words || '';
}

/** The ship's own dimensions as a start for "from its dimensions" (the statics' hull). */
export function seedDimensions(statics) {
  const o = statics?.outline;
  const h = statics?.hydro;
  if (!o) return;
  const vals = { 'hull_spec.lpp_m': o.lpp_m, 'hull_spec.beam_m': o.beam_m ?? h?.beam_m, 'hull_spec.draft_m': h?.draft_m, 'hull_spec.depth_m': o.depth_m };
  for (const [p, v] of Object.entries(vals)) {
    const el = $(fieldId(p));
    if (el.value === '' && Number.isFinite(v)) el.value = String(Number(v.toPrecision(5)));
  }
}

// ---------------------------------------------------------------- criteria card

const fmtN = (v, d) => (v === null || v === undefined || !Number.isFinite(v) ? '—'
  : v.toLocaleString('en-GB', { minimumFractionDigits: d, maximumFractionDigits: d }));
const digitsOf = (unit) => (unit === 'deg' ? 1 : unit === 'm·rad' ? 4 : 3);

/**
 * Show the criteria result `c` (null: being computed; `error`: the core could not check them;
 * `notRun`: why they were not asked for, ending the "Checking…" state).
 */
export function showCriteria(c, { error = null, stale = false, notRun = null } = {}) {
  const card = $('criteria-card');
  card.hidden = false;
  const verdict = $('criteria-verdict');
  const body = $('criteria-rows');
  if (error || notRun) {
    verdict.className = 'verdict-line warn';
    verdict.textContent = error ? `The criteria could not be checked: ${error}` : `The criteria were not checked, because ${notRun}`;
    delete card.dataset.allPass;
    body.replaceChildren();
    $('criteria-facts').replaceChildren();
    drawCriteriaGz(null);
    return;
  }
  if (!c) { verdict.className = 'verdict-line busy'; verdict.textContent = 'Checking the stability criteria…'; return; }
  const v = verdictOf(c);
  verdict.className = `verdict-line ${v.pass ? 'pass' : 'fail'}`;
  verdict.textContent = `${v.pass ? 'PASSES' : 'DOES NOT PASS'} — ${v.text}${stale ? ' (of the inputs before the last change)' : ''}`;
  card.dataset.allPass = String(v.pass);
  // Counts the verdicts shown for a form (not the stale ones): a test waits on it.
  if (!stale) card.dataset.seq = String(Number(card.dataset.seq || 0) + 1);
  body.replaceChildren();
  const failing = new Set(v.failed);
  let rule = null;
  for (const r of c.rows) {
    // The instrument once, as a heading row over its clauses.
    if (r.rule !== rule) {
      rule = r.rule;
      const g = document.createElement('tr');
      g.className = 'group';
      const th = document.createElement('th');
      th.colSpan = 7; th.scope = 'colgroup'; th.textContent = rule;
      g.append(th);
      body.append(g);
    }
    const tr = document.createElement('tr');
    // A way of an alternative that fails while another way passes does not fail the verdict.
    tr.className = r.pass ? 'pass' : failing.has(r) ? 'fail' : 'alt';
    const d = digitsOf(r.unit);
    const cells = [r.rule, r.clause, r.quantity, fmtN(r.value, d),
      `${r.comparison === 'at_most' ? '≤' : '≥'} ${fmtN(r.required, d)}`, r.unit === '-' ? '' : r.unit,
      fmtN(r.margin, d), r.pass ? 'pass' : failing.has(r) ? 'FAIL' : 'no (the other way passes)'];
    cells.forEach((t, i) => {
      const td = document.createElement(i === 2 ? 'th' : 'td');
      if (i === 0) td.className = 'c-rule';
      if (i === 4) { td.className = 'c-req'; td.dataset.unit = r.unit === '-' ? '' : ` ${r.unit}`; }
      if (i === 5) td.className = 'c-unit';
      if (i === 6) td.className = 'c-margin';
      if (i === 2) td.scope = 'row';
      td.textContent = t;
      if (i === 2 && (r.note || r.alternative)) td.title = [r.note, r.alternative ? `one of the ways of: ${r.alternative}` : null].filter(Boolean).join(' · ');
      tr.append(td);
    });
    body.append(tr);
  }
  const facts = $('criteria-facts');
  facts.replaceChildren();
  const fact = (label, value, unit, d = 3) => {
    if (value == null) return;
    const div = document.createElement('div');
    const dt = document.createElement('dt'); dt.textContent = label;
    const dd = document.createElement('dd'); dd.textContent = `${fmtN(value, d)} ${unit}`;
    div.append(dt, dd); facts.append(div);
  };
  fact('KG (as loaded)', c.kg_m, 'm');
  fact('Free-surface correction FSM/Δ', c.free_surface_correction_m, 'm');
  fact('GM (fluid)', c.gm_fluid_m, 'm');
  fact('Deck-edge immersion', c.deck_edge_immersion_deg, '°', 1);
  fact('Downflooding angle', c.downflooding_angle_deg, '°', 1);
  fact('Vanishing angle', c.vanishing_angle_deg, '°', 1);
  const notes = $('criteria-notes');
  notes.replaceChildren();
  for (const n of [...(c.notes || []), ...(c.weather?.notes || [])]) { const li = document.createElement('li'); li.textContent = plainNames(n); notes.append(li); }
  drawCriteriaGz(c);
}

// ---------------------------------------------------------------- the criteria's GZ chart

let lastChart = null;

/**
 * The chart's frame of a criteria result `c`: the heel range (from the roll back φ0 − φ1 when
 * below upright, to a little past the vanishing angle, at least 50°: area b may run to it),
 * and the core's data of it (`criteriaChart`: the GZ curve on the core's spline, the areas
 * a and b, the cause's lever by the core's table rule), and the lever range.
 */
function chartData(c) {
  const w = c.weather;
  const rollBack = w ? (w.roll_back_heel_deg ?? (w.phi0_deg != null && w.phi1_deg != null ? w.phi0_deg - w.phi1_deg : null)) : null;
  const xmin = Math.min(0, rollBack != null ? Math.floor(rollBack / 10) * 10 : 0);
  const vanish = c.vanishing_angle_deg ?? 80;
  const xmax = Math.min(90, Math.max(50, Math.ceil((vanish + 5) / 10) * 10));
  const lever = c.causeLever && c.causeLever.lever_m.every(Number.isFinite) ? c.causeLever : null;
  const d = session.hw.criteriaChart(c, xmin, xmax, lever);
  const gz = d.curve.map(([, g]) => g);
  let ymax = Math.max(...gz, w ? w.lw2_m : 0) * 1.15;
  // Below zero only as far as the curve's maximum above it: the areas are what matters.
  let ymin = Math.max(Math.min(0, ...gz) * 1.15, -ymax);
  if (!(ymax > ymin)) { ymax = 1; ymin = -1; }
  return { ...d, xmin, xmax, ymin, ymax, rollBack };
}

/** The grid, the axes and their labels. */
function drawAxes(ctx, { xmin, xmax, ymin, ymax }, X, Y, box) {
  const { L, R, T, B, W, H } = box;
  ctx.strokeStyle = '#dde3e8'; ctx.lineWidth = 1; ctx.font = '11px sans-serif'; ctx.fillStyle = '#33414d';
  ctx.textAlign = 'center'; ctx.textBaseline = 'top';
  for (let p = xmin; p <= xmax; p += 10) { ctx.beginPath(); ctx.moveTo(X(p), T); ctx.lineTo(X(p), H - B); ctx.stroke(); ctx.fillText(`${p}°`, X(p), H - B + 4); }
  const ystep = niceStep((ymax - ymin) / 5);
  ctx.textAlign = 'right'; ctx.textBaseline = 'middle';
  for (let g = Math.ceil(ymin / ystep) * ystep; g <= ymax; g += ystep) { ctx.beginPath(); ctx.moveTo(L, Y(g)); ctx.lineTo(W - R, Y(g)); ctx.stroke(); ctx.fillText(g.toFixed(2), L - 4, Y(g)); }
  ctx.strokeStyle = '#56646f'; ctx.beginPath(); ctx.moveTo(L, Y(0)); ctx.lineTo(W - R, Y(0)); ctx.stroke();
  ctx.save(); ctx.translate(12, (T + H - B) / 2); ctx.rotate(-Math.PI / 2); ctx.textAlign = 'center'; ctx.fillText('GZ (m), free-surface corrected', 0, 0); ctx.restore();
}

/** A polyline of [heel, value] points, clipped to the plot. */
function polyline(ctx, pts, X, Y, box, style) {
  ctx.save(); ctx.beginPath(); ctx.rect(box.L, box.T, box.W - box.L - box.R, box.H - box.T - box.B); ctx.clip();
  ctx.strokeStyle = style.color; ctx.lineWidth = style.width; ctx.setLineDash(style.dash ?? []); ctx.beginPath();
  pts.forEach(([p, g], i) => (i ? ctx.lineTo(X(p), Y(g)) : ctx.moveTo(X(p), Y(g))));
  ctx.stroke(); ctx.setLineDash([]); ctx.restore();
}

/** Areas a and b, the GZ curve and the cause's lever; pushes the marks drawn. */
function drawCurves(ctx, d, X, Y, box, marks) {
  const fillPoly = (pts, color) => {
    if (!pts.length) return;
    ctx.beginPath(); pts.forEach(([p, g], i) => (i ? ctx.lineTo(X(p), Y(g)) : ctx.moveTo(X(p), Y(g)))); ctx.closePath();
    ctx.fillStyle = color; ctx.fill();
  };
  fillPoly(d.area_a, 'rgba(200, 60, 40, 0.35)');
  fillPoly(d.area_b, 'rgba(40, 120, 200, 0.35)');
  label(ctx, 'a', centroid(d.area_a), X, Y); label(ctx, 'b', centroid(d.area_b), X, Y);
  if (d.area_a.length) marks.push('area-a');
  if (d.area_b.length) marks.push('area-b');
  polyline(ctx, d.curve, X, Y, box, { color: '#0b3954', width: 2 });
  if (!d.lever.length) return;
  const ls = d.lever.map(([, l]) => l);
  const varies = Math.max(...ls) - Math.min(...ls) > 1e-4;
  polyline(ctx, d.lever, X, Y, box, { color: '#1b7f3b', width: 1.8, dash: [7, 4] });
  const [p0, l0] = d.lever[0];
  ctx.fillStyle = '#1b7f3b'; ctx.font = '11px sans-serif'; ctx.textAlign = 'left'; ctx.textBaseline = 'bottom';
  ctx.fillText(varies ? 'heeling lever l(φ)' : 'heeling lever', X(p0) + 4, Y(l0) - 2);
  marks.push('cause-lever');
}

/** lw1, lw2 and the vertical marks (30°, 40°, φf, φ0, φ0 − φ1, φ2); pushes the marks drawn. */
function drawMarks(ctx, c, d, X, Y, box, marks) {
  const w = c.weather;
  if (w) {
    hline(ctx, w.lw1_m, '#b35c00', 'lw1', X, Y, d.xmin, d.xmax); hline(ctx, w.lw2_m, '#b3002d', 'lw2', X, Y, d.xmin, d.xmax);
    marks.push('lw1', 'lw2');
  }
  const vmark = (p, text, color, key) => {
    if (p == null || !Number.isFinite(p) || p < d.xmin || p > d.xmax) return;
    ctx.strokeStyle = color; ctx.setLineDash([4, 3]); ctx.lineWidth = 1.2;
    ctx.beginPath(); ctx.moveTo(X(p), box.T); ctx.lineTo(X(p), box.H - box.B); ctx.stroke(); ctx.setLineDash([]);
    ctx.fillStyle = color; ctx.textAlign = 'left'; ctx.textBaseline = 'top'; ctx.font = '11px sans-serif';
    ctx.fillText(text, X(p) + 2, box.T + 2 + 12 * (marks.length % 3));
    marks.push(key);
  };
  vmark(30, '30°', '#56646f', '30'); vmark(40, '40°', '#56646f', '40');
  vmark(c.downflooding_angle_deg, 'φf', '#7a1fa2', 'phif');
  if (w) {
    vmark(w.phi0_deg, 'φ0', '#b35c00', 'phi0');
    vmark(d.rollBack, 'φ0−φ1', '#b3002d', 'phi1');
    vmark(w.phi2_deg, 'φ2', '#1f5fa2', 'phi2');
  }
}

/** The GZ curve the verdicts were read on, with area a and b, lw1, lw2, φ0, φ1, φ2, 30°, 40°. */
export function drawCriteriaGz(c) {
  lastChart = c;
  const canvas = $('chart-criteria-gz');
  const r = canvas.getBoundingClientRect();
  if (r.width < 10) return;
  const dpr = Math.min(window.devicePixelRatio || 1, 3);
  canvas.width = Math.round(r.width * dpr);
  canvas.height = Math.round(r.height * dpr);
  const ctx = canvas.getContext('2d');
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  const box = { L: 56, R: 12, T: 14, B: 34, W: r.width, H: r.height };
  ctx.fillStyle = '#fff'; ctx.fillRect(0, 0, box.W, box.H);
  const marks = [];
  canvas.dataset.marks = '';
  if (!c?.curve) {
    ctx.fillStyle = '#56646f'; ctx.font = '14px sans-serif'; ctx.textAlign = 'center';
    ctx.fillText('The criteria’s GZ curve appears here.', box.W / 2, box.H / 2);
    return;
  }
  const d = chartData(c);
  const X = (p) => box.L + ((p - d.xmin) / (d.xmax - d.xmin)) * (box.W - box.L - box.R);
  const Y = (g) => box.T + ((d.ymax - g) / (d.ymax - d.ymin)) * (box.H - box.T - box.B);
  drawAxes(ctx, d, X, Y, box);
  drawCurves(ctx, d, X, Y, box, marks);
  drawMarks(ctx, c, d, X, Y, box, marks);
  canvas.dataset.marks = marks.join(' ');
  const w = c.weather;
  canvas.setAttribute('aria-label', `GZ curve of the criteria${w ? `: area a ${fmtN(w.area_a_m_rad, 4)} and area b ${fmtN(w.area_b_m_rad, 4)} m·rad, φ0 ${fmtN(w.phi0_deg, 1)}°, φ1 ${fmtN(w.phi1_deg, 1)}°, φ2 ${fmtN(w.phi2_deg, 1)}°` : ' (no windage given: no weather criterion)'}; 30° and 40° marked`);
}

function niceStep(raw) {
  const e = 10 ** Math.floor(Math.log10(raw));
  const m = raw / e;
  return (m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10) * e;
}

function centroid(pts) {
  if (!pts.length) return null;
  return [pts.reduce((s, p) => s + p[0], 0) / pts.length, pts.reduce((s, p) => s + p[1], 0) / pts.length];
}

function label(ctx, text, at, X, Y) {
  if (!at) return;
  ctx.fillStyle = '#111'; ctx.font = 'bold 14px sans-serif'; ctx.textAlign = 'center'; ctx.textBaseline = 'middle';
  ctx.fillText(text, X(at[0]), Y(at[1]));
}

function hline(ctx, g, color, text, X, Y, xmin, xmax) {
  ctx.strokeStyle = color; ctx.lineWidth = 1.5; ctx.beginPath(); ctx.moveTo(X(xmin), Y(g)); ctx.lineTo(X(xmax), Y(g)); ctx.stroke();
  ctx.fillStyle = color; ctx.textAlign = 'right'; ctx.textBaseline = 'bottom'; ctx.font = '11px sans-serif';
  ctx.fillText(text, X(xmax) - 2, Y(g) - 1);
}

export function redrawCriteriaGz() { if (lastChart) drawCriteriaGz(lastChart); }
