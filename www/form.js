// The form: reading it into a scenario (docs/interface.md) and the page's choices, writing a
// scenario back into it, which parts are shown, and the derived values under the inputs.
// Every number is checked against the range the core's schema gives for its field
// (session.schema), converted into the unit the user types in; defaults come from the core
// too. The scenario read keeps every field of `session.base` the form does not show
// (water, solver, heeling.phase_at_g_deg, and any field the core adds later), so a link
// carries them through.
import { session } from './session.js';
import { inRange, rangeText, getAt, setAt, deepMerge, formatEnGb } from './schema.js';
import { KNOT, waveUnits, convertRange, convertedRangeText } from './units.js';
import * as charts from './charts.js';
import * as state from './state.js';
import { readOfficer, writeOfficer, officerVisibility, DIMENSIONS } from './officer-ui.js';
import { isCause } from './officer.js';
import { readSea, writeSea, seaVisibility, seaInfo } from './sea-ui.js';
import { updateSeaNeeds } from './sea-needs.js';
import { plainNames } from './messages.js';

const $ = (id) => document.getElementById(id);
export const FILE_OPTION = '__file__';
export const HULL_LABELS = {
  dtmb5415: 'DTMB 5415 (the paper’s frigate, Lpp 142 m)',
  box_barge: 'box barge 100 × 20 × 10 m',
  wigley: 'Wigley hull (L 100 m, B 10 m)',
};
/** The loading inputs that show the hull's own value (grey italics) until typed in. */
export const LOADING_INPUTS = ['displacement', 'kg', 'lcg', 'kxx', 'kyy', 'alpha', 'beta'];
/** Most crest positions of a sweep in the page (each is a run of its own). */
export const MAX_SWEEP_POSITIONS = 201;

/**
 * The page's own starting choices, with the core's sweep range. A sweep in the page stops
 * each run after its first swing unless asked (the core's default is whole runs): the
 * dynamic angle needs no more, and the answer comes several times sooner.
 */
export function defaultUi(options) {
  const sw = options.sweep;
  return {
    loadBy: 'displacement', waveBy: 'omega', heightBy: 'steepness', momentBy: 'angle', moment_kn_m: null,
    speedBy: 'ms', waveValue: null, sweep: { from: sw.from, to: sw.to, step: sw.step, full: false },
    motions: false, hullFile: null,
    // The statistics of a sea state (probability.js): the core's option defaults.
    probability: pick(options.probability, ['onsets', 'seeds', 'record_s', 'confidence']),
    rollStats: pick(options.roll_stats, ['seeds', 'record_s']),
  };
}

function pick(o, keys) {
  return Object.fromEntries(keys.map((k) => [k, o?.[k]]));
}

export function radio(name) {
  return document.querySelector(`input[name="${name}"]:checked`)?.value;
}

export function setRadio(name, value) {
  for (const r of document.querySelectorAll(`input[name="${name}"]`)) r.checked = r.value === String(value);
}

/** A number for an input: up to 12 significant digits, no trailing zeros or float noise. */
export function fmtIn(v, digits = 12) {
  if (v === null || v === undefined || !Number.isFinite(v)) return '';
  return String(Number(v.toPrecision(digits)));
}

export function fmt(v, digits = 2) {
  if (v === null || v === undefined || !Number.isFinite(v)) return '—';
  return formatEnGb(v, digits, digits);
}

export function gravity() {
  return session.base?.water?.gravity_m_s2 ?? session.schema.defaults.water.gravity_m_s2;
}

export function waves() {
  return waveUnits(session.hw);
}

function field(path) {
  const f = session.schema.byPath.get(path);
  if (!f) throw new Error(`the core's schema has no field ${path}`);
  return f;
}

export function markAuto(id, auto) {
  const el = $(id);
  el.dataset.auto = auto ? '1' : '0';
  el.classList.toggle('auto', auto);
}

export function isAuto(id) {
  return $(id).dataset.auto === '1';
}

/** Parse a typed number (a decimal comma is read as a point); NaN when it is not one. */
export function parseNumber(raw) {
  const t = String(raw).trim();
  if (t === '') return null;
  if (!/^[+-]?(\d+([.,]\d*)?|[.,]\d+)(e[+-]?\d+)?$/i.test(t)) return NaN;
  return Number(t.replace(',', '.'));
}

/**
 * The number reader of the form: `num(id, path, opts)` reads input `id`, checked against the
 * core's field `path`; `to`/`unit` convert the field's range into the unit typed (a period
 * for ω, knots for m/s, …); what cannot be read or is out of range goes onto `errors`.
 */
function numberReader(errors) {
  const num = (id, path, { optional = false, to = null, unit = null, from = null } = {}) => {
    const raw = $(id).value;
    const v = parseNumber(raw);
    if (v === null) {
      if (!optional) errors.push([id, 'enter a number']);
      return null;
    }
    if (!Number.isFinite(v)) { errors.push([id, `“${String(raw).trim().slice(0, 40)}” is not a number`]); return null; }
    if (path) {
      const f = field(path);
      let core = v;
      try { core = from ? from(v) : v; } catch (e) { core = NaN; }
      if (!inRange(f, core)) {
        const text = to ? convertedRangeText(convertRange(f, to), unit) : rangeText(f);
        errors.push([id, `must be ${text}${optional ? ': change it, or clear the box to use the hull’s own value' : ''}`]);
        return Number.isFinite(core) ? v : null;
      }
    }
    return v;
  };
  const own = (id, path) => (isAuto(id) ? null : num(id, path, { optional: true }));
  return { num, own };
}

/**
 * The form as {scenario, ui, errors, positions, …}: the scenario of interface.md, the page's
 * choices, [input id, message] for what cannot be read or is outside the core's range, and
 * the sweep's crest positions (from the core's crestPositions).
 */
export function readForm() {
  const errors = [];
  const { num, own } = numberReader(errors);
  const s = structuredClone(session.base);
  const u = structuredClone(session.ui);
  const r = { errors, num, own, s, u, g: gravity(), W: waves(), set: (path, v) => setAt(s, path, v) };
  const { hullChoice, file } = readShip(r);
  readSeaOrWave(r);
  readSpeed(r);
  const { momentDisplacement, provisional } = readMoment(r);
  const positions = readRun(r, hullChoice, file);
  return { scenario: s, ui: u, errors, positions, momentDisplacement, provisional };
}

/** The hull, its mesh and the loading. */
function readShip({ num, own, u, set }) {
  const hullChoice = $('hull').value;
  const file = hullChoice === FILE_OPTION && session.loadedFile;
  set('hull', file ? session.loadedFile.name : hullChoice);
  if (hullChoice === FILE_OPTION && !file) set('hull', session.base.hull);
  u.hullFile = file ? session.loadedFile.name : null;
  set('mesh', $('mesh').value);
  // An imported mesh runs on the time-domain mesh chosen; other hulls keep what the case had.
  if (file && isMeshFile(file.name)) {
    const n = $('mesh-stations').value;
    set('mesh_stations', n === '' ? null : Number(n));
  }

  u.loadBy = radio('load-by');
  set('loading.displacement_t', u.loadBy === 'displacement' ? own('displacement', 'loading.displacement_t') : null);
  set('loading.draft_m', u.loadBy === 'draft' ? num('draft', 'loading.draft_m') : null);
  set('loading.kg_m', own('kg', 'loading.kg_m'));
  set('loading.lcg_m', own('lcg', 'loading.lcg_m'));
  set('loading.kxx_m', own('kxx', 'loading.kxx_m'));
  set('loading.kyy_m', own('kyy', 'loading.kyy_m'));
  set('damping.alpha_per_s', own('alpha', 'damping.alpha_per_s'));
  set('damping.beta_per_rad', own('beta', 'damping.beta_per_rad'));

  return { hullChoice, file };
}

/** Still water, a regular wave or a sea state. */
function readSeaOrWave({ s, u, num, errors, g, W }) {
  const sea = radio('sea');
  if (sea !== 'irregular') s.sea_state = null;
  if (sea === 'still') {
    s.wave = null;
  } else if (sea === 'irregular') {
    s.wave = null;
    readSea(s, num, errors, readHeading(num));
  } else {
    const wave = { ...session.schema.waveDefaults, ...(session.base.wave || {}) };
    u.waveBy = $('wave-by').value;
    const by = u.waveBy;
    const units = { omega: 'rad/s', period: 's', length: 'm' };
    const v = num('wave-value', 'wave.omega_rad_s', {
      from: (x) => W.omegaOf(by, x, g), to: (w) => W.valueOf(by, w, g), unit: units[by],
    });
    u.waveValue = v;
    if (v !== null && v > 0) {
      try { wave.omega_rad_s = W.omegaOf(by, v, g); } catch (e) { /* the error is shown */ }
    }
    u.heightBy = $('height-by').value;
    const h = u.heightBy === 'height' ? num('height-value', 'wave.height_m') : num('height-value', 'wave.steepness');
    wave.height_m = u.heightBy === 'height' ? h : null;
    wave.steepness = u.heightBy === 'steepness' ? h : null;
    wave.heading_deg = readHeading(num);
    s.wave = wave;
  }

}

/** The ship speed, typed in m/s or knots (one message for the two boxes). */
function readSpeed({ u, num, errors, set }) {
  const speedField = 'speed_m_s';
  const ms = u.speedBy === 'kn' ? null : num('speed-ms', speedField);
  const kn = u.speedBy === 'kn'
    ? num('speed-kn', speedField, { from: (x) => x * KNOT, to: (x) => x / KNOT, unit: 'kn' }) : null;
  if (u.speedBy === 'kn' && errors.some(([id]) => id === 'speed-kn')) {
    // One message for the two speed boxes, under them.
    const i = errors.findIndex(([id]) => id === 'speed-kn');
    errors[i] = ['speed-ms', `V in knots ${errors[i][1]}`];
  }
  set('speed_m_s', u.speedBy === 'kn' ? (kn !== null ? kn * KNOT : 0) : (ms ?? 0));

}

/** The heeling moment: a dynamic angle, a lever, a moment (kN·m) or a cause. */
function readMoment({ s, u, num, g, set }) {
  u.momentBy = $('moment-by').value;
  const defaults = session.schema.defaults;
  // A moment in kN·m needs the displacement: the one typed, else that of the statics when
  // they are of this very ship and loading (after a change of hull they are of the old one:
  // then the moment waits for the new statics, `provisional`).
  const shipOf = (c) => JSON.stringify([c.hull, c.mesh, c.loading, c.water]);
  const st = session.statics;
  const sameShip = st && session.staticsCase && shipOf(session.staticsCase) === shipOf(s);
  const disp = getAt(s, 'loading.displacement_t') ?? (sameShip ? st.hydro.displacement_t : null);
  let mv = null;
  if (isCause(u.momentBy)) mv = null;
  else if (u.momentBy === 'angle') mv = num('moment-value', 'heeling.target_dynamic_angle_deg');
  else if (u.momentBy === 'lever') mv = num('moment-value', 'heeling.lever_m');
  else if (disp) {
    const k = disp * g;
    mv = num('moment-value', 'heeling.lever_m', { from: (x) => x / k, to: (l) => l * k, unit: 'kN·m' });
  } else mv = num('moment-value', null);
  set('heeling.shape', radio('shape'));
  set('heeling.crest_position', num('crest', 'heeling.crest_position') ?? defaults.heeling.crest_position);
  set('heeling.pulse_roll_periods', num('pulse', 'heeling.pulse_roll_periods') ?? defaults.heeling.pulse_roll_periods);
  set('heeling.lever_m', null);
  set('heeling.target_dynamic_angle_deg', null);
  u.moment_kn_m = null;
  let momentDisplacement = null;
  let provisional = false;
  if (isCause(u.momentBy)) {
    // The cause (readOfficer) gives the lever curve and wins over these: kept as the link gave them.
    set('heeling.lever_m', session.base.heeling?.lever_m ?? null);
    set('heeling.target_dynamic_angle_deg', session.base.heeling?.target_dynamic_angle_deg ?? null);
  } else if (u.momentBy === 'angle') set('heeling.target_dynamic_angle_deg', mv);
  else if (u.momentBy === 'lever') set('heeling.lever_m', mv);
  else {
    u.moment_kn_m = mv;
    if (mv !== null && disp) set('heeling.lever_m', mv / (disp * g));
    else if (mv !== null) {
      // The displacement comes from the hydrostatics: ask for them with the core's default.
      set('heeling.target_dynamic_angle_deg', defaults.heeling.target_dynamic_angle_deg);
      provisional = true;
    }
    momentDisplacement = disp;
  }
  return { momentDisplacement, provisional };
}

/** The run's length, start, hydrodynamics, the officer's fields and the sweep; the crest positions. */
function readRun({ s, u, num, errors, set }, hullChoice, file) {
  set('duration_s', num('duration', 'duration_s') ?? session.base.duration_s);
  set('initial_heel_deg', num('heel0', 'initial_heel_deg') ?? session.schema.defaults.initial_heel_deg);
  set('hydrodynamics', $('hydro').value);
  set('radiation', $('radiation').value);
  readOfficer(s, num, { hullChoice, by: u.momentBy, file });

  const sw = session.options.sweep;
  u.sweep = {
    from: num('sweep-from', 'heeling.crest_position') ?? sw.from,
    to: num('sweep-to', 'heeling.crest_position') ?? sw.to,
    step: num('sweep-step', null) ?? sw.step,
    full: $('sweep-full').checked,
  };
  const positions = crestPositionsOf(u.sweep, errors);
  u.motions = $('show-motions').checked;
  return positions;
}

/**
 * The sweep's crest positions from the core (crestPositions), or null with the reason pushed
 * onto `errors`. The count is bounded first, so a tiny step cannot make the core allocate
 * millions of positions on this thread.
 */
export function crestPositionsOf(sw, errors) {
  if (errors.some(([id]) => id.startsWith('sweep-'))) return null;
  const n = (sw.to - sw.from) / sw.step;
  if (sw.step > 0 && sw.to >= sw.from && Math.floor(n + 1e-9) + 1 > MAX_SWEEP_POSITIONS) {
    errors.push(['sweep-step', `gives ${Math.floor(n + 1e-9) + 1} crest positions: at most ${MAX_SWEEP_POSITIONS} (a step of at least ${fmtIn((sw.to - sw.from) / (MAX_SWEEP_POSITIONS - 1), 3)})`]);
    return null;
  }
  try {
    return Array.from(session.hw.crestPositions({ from: sw.from, to: sw.to, step: sw.step }));
  } catch (e) {
    const msg = e && e.message ? e.message : String(e);
    const id = /crest\.step/.test(msg) ? 'sweep-step' : /crest\.to/.test(msg) ? 'sweep-to' : 'sweep-from';
    const why = /must be in \(0, 1\]/.test(msg) ? 'must be above 0 and at most 1' : msg.replace(/^.*?: /, '');
    errors.push([id, why]);
    return null;
  }
}

/** The scenario as it goes into links (a hull file is named, its contents are not carried). */
export function linkScenario(f) {
  return structuredClone(f.scenario);
}

export function setVal(id, v, digits) { $(id).value = fmtIn(v, digits); }

function setWaveValueFrom(omega, by) {
  setVal('wave-value', waves().valueOf(by, omega, gravity()));
}

/** Offer the loaded hull file in the hull list and choose it. */
/** True for a hull file that is a bare mesh (STL, GDF), which `mesh_stations` can cut. */
export function isMeshFile(name) {
  return /\.(stl|gdf)$/i.test(name || '');
}

/**
 * Sections an imported mesh is cut into by default: 41, the stations of the coarse density
 * (on the 49 776-facet DTMB 5415 STL, 1 914 panels within 0.5 % of the full mesh's volume,
 * GMt and GZ at 30°; docs/interface.md).
 */
export const DEFAULT_MESH_STATIONS = 41;

/** Show `n` (null: the file's own mesh) in the time-domain mesh select, adding it if new. */
export function setMeshStations(n) {
  const sel = $('mesh-stations');
  const v = n == null ? '' : String(n);
  if (![...sel.options].some((o) => o.value === v)) {
    const o = document.createElement('option');
    o.value = v;
    o.textContent = `cut into ${v} sections`;
    sel.append(o);
  }
  sel.value = v;
}

export function setLoadedFile(file) {
  session.loadedFile = file;
  const hull = $('hull');
  let opt = [...hull.options].find((o) => o.value === FILE_OPTION);
  if (!opt) { opt = document.createElement('option'); opt.value = FILE_OPTION; hull.append(opt); }
  opt.textContent = `file: ${file.name}`;
  hull.value = FILE_OPTION;
}

/** Write a scenario and the page's choices into the form; returns notes for the user. */
export function writeForm(s, u, { onHullFile } = {}) {
  const D = session.defaultUi;
  const ui = { ...structuredClone(D), ...structuredClone(u || {}) };
  ui.sweep = { ...D.sweep, ...(u?.sweep || {}) };
  session.ui = ui;
  session.base = structuredClone(s);
  const notes = writeHull(s, ui, onHullFile);
  writeLoading(s, ui);
  writeSeaOrWave(s, ui);
  setVal('speed-ms', s.speed_m_s);
  $('speed-kn').value = fmtIn(Number(((s.speed_m_s || 0) / KNOT).toFixed(3)));
  ui.speedBy = 'ms';
  writeMoment(s, ui);
  writeRun(s, ui);
  updateVisibility();
  return notes;
}

/** The hull: a built-in, or the file this browser kept, or back to the default with a note. */
function writeHull(s, ui, onHullFile) {
  const defaults = session.schema.defaults;
  const hull = $('hull');
  const notes = [];
  if (s.hull === DIMENSIONS || session.hw.builtinHulls().includes(s.hull)) {
    hull.value = s.hull;
  } else {
    const name = ui.hullFile || s.hull;
    const bytes = ui.hullFile ? state.loadHullFile(ui.hullFile) : null;
    if (bytes) {
      const file = { name: ui.hullFile, bytes };
      onHullFile?.(file);
      setLoadedFile(file);
    } else {
      const d = session.pageDefault.hull;
      notes.push(`This case used the hull file “${String(name).slice(0, 80)}”, which a link cannot carry: choose or drop it again. Showing ${HULL_LABELS[d] || d} meanwhile.`);
      hull.value = d;
      session.base.hull = d;
      ui.hullFile = null;
    }
  }
  $('mesh').value = s.mesh || defaults.mesh;
  setMeshStations(s.mesh_stations ?? null);

  return notes;
}

/** The loading: what is given, or blank for the hull's own. */
function writeLoading(s, ui) {
  const L = s.loading || {};
  ui.loadBy = L.displacement_t == null && L.draft_m != null ? 'draft' : 'displacement';
  setRadio('load-by', ui.loadBy);
  const own = (id, v) => { if (v === null || v === undefined) { markAuto(id, true); $(id).value = ''; } else { markAuto(id, false); setVal(id, v); } };
  own('displacement', L.displacement_t);
  setVal('draft', L.draft_m);
  own('kg', L.kg_m); own('lcg', L.lcg_m); own('kxx', L.kxx_m); own('kyy', L.kyy_m);
  own('alpha', s.damping?.alpha_per_s); own('beta', s.damping?.beta_per_rad);

}

/** The heading's radio values other than "other" (deg). */
const HEADINGS = [180, 135, 90, 45, 0];

/**
 * The heading (deg) the form gives: a radio's value, or the number typed beside "another
 * heading" (read through `num`, so a bad value gets the core's message on the heading field).
 */
function readHeading(num) {
  const r = radio('heading');
  if (r !== 'other') return Number(r);
  return num('heading-other', 'wave.heading_deg');
}

/**
 * Show `deg` (the scenario's heading, as given): the radio of that very angle, else "another
 * heading" with the angle typed, so a link's 90° or −60° never opens as another heading.
 */
function writeHeading(deg) {
  const d = Number(deg);
  if (HEADINGS.includes(d)) {
    setRadio('heading', d);
  } else {
    setRadio('heading', 'other');
    setVal('heading-other', d);
  }
}

/** Still water, a regular wave (as ω, period or length typed) or a sea state, and the heading. */
function writeSeaOrWave(s, ui) {
  const w = s.wave;
  setRadio('sea', s.sea_state ? 'irregular' : w ? 'wave' : 'still');
  writeSea(s.sea_state);
  const wave = w || session.schema.waveDefaults;
  $('wave-by').value = ui.waveBy;
  if (w && ui.waveValue && ui.waveBy !== 'omega') {
    // Keep the user's period or length as typed if it gives this ω.
    let omega = NaN;
    try { omega = waves().omegaOf(ui.waveBy, ui.waveValue, gravity()); } catch (e) { /* recomputed below */ }
    if (Math.abs(omega - wave.omega_rad_s) < 1e-9 * wave.omega_rad_s) setVal('wave-value', ui.waveValue);
    else setWaveValueFrom(wave.omega_rad_s, ui.waveBy);
  } else {
    setWaveValueFrom(wave.omega_rad_s, ui.waveBy);
  }
  ui.heightBy = wave.height_m != null ? 'height' : 'steepness';
  $('height-by').value = ui.heightBy;
  setVal('height-value', wave.height_m != null ? wave.height_m : (wave.steepness ?? session.schema.waveDefaults.steepness));
  const heading = s.sea_state && !w ? (s.sea_state.heading_deg ?? 180) : wave.heading_deg;
  writeHeading(heading);

}

/** The heeling moment and its shape: the way it was given (study mode, lever, moment or cause). */
function writeMoment(s, ui) {
  const defaults = session.schema.defaults;
  const h = s.heeling || {};
  if (h.lever_m != null) {
    if (ui.momentBy === 'moment' && ui.moment_kn_m != null) {
      $('moment-by').value = 'moment';
      setVal('moment-value', ui.moment_kn_m);
    } else {
      ui.momentBy = 'lever';
      $('moment-by').value = 'lever';
      setVal('moment-value', h.lever_m);
    }
  } else {
    ui.momentBy = 'angle';
    $('moment-by').value = 'angle';
    setVal('moment-value', h.target_dynamic_angle_deg ?? defaults.heeling.target_dynamic_angle_deg);
  }
  const cause = writeOfficer(s);
  if (cause?.by === 'moment') {
    ui.momentBy = 'moment'; ui.moment_kn_m = cause.moment ?? null;
    $('moment-by').value = 'moment';
    setVal('moment-value', cause.moment);
  } else if (cause) {
    ui.momentBy = cause.by;
    $('moment-by').value = cause.by;
  }
  setRadio('shape', h.shape || defaults.heeling.shape);
  setVal('pulse', h.pulse_roll_periods ?? defaults.heeling.pulse_roll_periods);
  setVal('crest', h.crest_position ?? defaults.heeling.crest_position);
}

/** The run's length and start, the hydrodynamics and the sweep. */
function writeRun(s, ui) {
  const defaults = session.schema.defaults;
  setVal('duration', s.duration_s ?? defaults.duration_s);
  setVal('heel0', s.initial_heel_deg ?? defaults.initial_heel_deg);
  const hydro = $('hydro');
  if (![...hydro.options].some((o) => o.value === s.hydrodynamics)) {
    const o = document.createElement('option');
    o.value = s.hydrodynamics;
    o.textContent = `${s.hydrodynamics} (from the link)`;
    hydro.append(o);
  }
  hydro.value = s.hydrodynamics;
  $('radiation').value = s.radiation ?? defaults.radiation;
  setVal('sweep-from', ui.sweep.from); setVal('sweep-to', ui.sweep.to); setVal('sweep-step', ui.sweep.step);
  $('sweep-full').checked = !!ui.sweep.full;
  $('show-motions').checked = !!ui.motions;
}

export function updateVisibility() {
  const draft = radio('load-by') === 'draft';
  $('f-displacement').hidden = draft;
  $('f-draft').hidden = !draft;
  $('wave-fields').hidden = radio('sea') !== 'wave';
  $('sea-fields').hidden = radio('sea') !== 'irregular';
  $('heading-group').hidden = radio('sea') === 'still';
  seaVisibility();
  // The runs the sea chosen allows (the core's table), each disabled one saying why.
  updateSeaNeeds(radio('sea'));
  // In a sea from a spectrum the moment comes on at the end of the start-up: no crest rule.
  $('f-crest').hidden = radio('sea') === 'irregular' && $('sea-state-spectrum').value !== 'components';
  officerVisibility();
  $('f-pulse').hidden = radio('shape') !== 'pulse';
  $('f-mesh-stations').hidden = !($('hull').value === FILE_OPTION && isMeshFile(session.loadedFile?.name));
  const units = { omega: 'rad/s', period: 's', length: 'm' };
  $('wave-unit').textContent = units[$('wave-by').value];
  $('height-unit').textContent = $('height-by').value === 'height' ? 'm' : 'H/λ';
  const mu = { angle: 'deg', lever: 'm', moment: 'kN·m' };
  $('moment-unit').textContent = mu[$('moment-by').value] ?? '';
  const wasHidden = $('fig-motions').hidden;
  $('fig-motions').hidden = !$('show-motions').checked;
  if (wasHidden && !$('fig-motions').hidden) charts.redraw('chart-motions');
}

/** The derived values under the inputs: ω, T, λ, H, H/λ, knots, Froude number, lever… */
export function updateInfo(f) {
  const s = f.scenario;
  const g = gravity();
  const W = waves();
  const statics = session.statics;
  if (s.wave) {
    const w = s.wave.omega_rad_s;
    const lambda = W.lengthOf(w, g);
    $('wave-info').textContent = `ω = ${fmt(w, 4)} rad/s · T = ${fmt(W.periodOf(w), 2)} s · λ = ${fmt(lambda, 1)} m`
      + (statics?.outline?.lpp_m ? ` = ${fmt(lambda / statics.outline.lpp_m, 2)} Lpp` : '');
    const H = s.wave.height_m ?? (s.wave.steepness ?? 0) * lambda;
    const steep = H / lambda;
    $('height-info').textContent = `H = ${fmt(H, 2)} m · H/λ = ${fmt(steep, 4)}${steep > 0 ? ` = 1/${fmt(1 / steep, 1)}` : ''}`;
  }
  seaInfo(s, fmt);
  const lpp = statics?.outline?.lpp_m;
  $('speed-info').textContent = lpp
    ? `Froude number V/√(g Lpp) = ${fmt(s.speed_m_s / Math.sqrt(g * lpp), 3)}` : '';
  const he = statics?.heeling;
  const phase = s.heeling?.phase_at_g_deg;
  const onset = phase != null ? ` · onset when the wave phase at G is ${fmt(phase, 1)}° (from the link; the crest position is not used)` : '';
  if (he) {
    $('moment-info').textContent = `lever ${fmt(he.lever_m, 3)} m · moment ${fmt(he.moment_kn_m, 0)} kN·m · `
      + `static ${fmt(he.static_angle_deg, 1)}° · dynamic ${fmt(he.dynamic_angle_deg, 1)}° (still-water energy balance)${onset}`
      + (he.moment_cause ? ` · ${plainNames(he.moment_cause)}` : '');
  } else {
    $('moment-info').textContent = onset.replace(/^ · /, '');
  }
}

/** ω of the values shown, read with the unit they were typed in (before the select changed). */
export function readFormOmega() {
  const v = parseNumber($('wave-value').value);
  if (!(v > 0)) return null;
  try { return waves().omegaOf(session.ui.waveBy, v, gravity()); } catch (e) { return null; }
}

/** Convert the wave-value box to the quantity `to` picked in its select. */
export function convertWaveValue(to) {
  const prev = readFormOmega();
  if (prev) setWaveValueFrom(prev, to);
}

export function convertHeight(to) {
  const v = parseNumber($('height-value').value);
  const omega = readFormOmega();
  if (!Number.isFinite(v) || !omega || to === session.ui.heightBy) return;
  const lambda = waves().lengthOf(omega, gravity());
  setVal('height-value', to === 'height' ? Number((v * lambda).toFixed(3)) : Number((v / lambda).toFixed(5)));
}

export function convertMoment(to) {
  const he = session.statics?.heeling;
  const disp = session.statics?.hydro?.displacement_t;
  if (!he || to === session.ui.momentBy) return;
  if (to === 'lever') setVal('moment-value', Number(he.lever_m.toFixed(4)));
  else if (to === 'moment') setVal('moment-value', Math.round(he.lever_m * disp * gravity()));
  else if (he.dynamic_angle_deg != null) setVal('moment-value', Number(he.dynamic_angle_deg.toFixed(2)));
}

/** Empty the loading inputs: the hull's own values are shown again. */
export function resetLoading() {
  for (const id of LOADING_INPUTS) markAuto(id, true);
  setRadio('load-by', 'displacement');
}

/** Show the hull's own loading in the fields the user has not typed in (grey italics). */
export function fillOwnLoading(r) {
  const p = r.outline.particulars || {};
  const values = {
    displacement: r.hydro.displacement_t, kg: r.hydro.kg_m, lcg: r.hydro.lcg_m,
    kxx: p.kxx_m, kyy: p.kyy_m, alpha: p.alpha_per_s, beta: p.beta_per_rad,
  };
  for (const id of LOADING_INPUTS) {
    if (!isAuto(id)) continue;
    const v = values[id];
    $(id).value = v == null ? '' : fmtIn(v, 6);
    $(id).placeholder = v == null ? 'assumed: see the notes' : '';
  }
  $('hull-info').textContent = `${r.outline.name}: Lpp ${fmt(r.outline.lpp_m, 2)} m, depth ${fmt(r.outline.depth_m, 2)} m, `
    + `${r.outline.panels} panels${r.outline.particulars ? '' : ' (a bare mesh: loading assumed where not given)'}`;
}

/** Keep the case in the URL and in this browser. */
export function saveState(f) {
  const hash = state.encode(linkScenario(f), f.ui, session.runs);
  if (location.hash !== hash) history.replaceState(null, '', hash);
  state.save(hash);
}

/** The case of the URL, else of localStorage, else the page's default; with notes. */
export function restore() {
  let from = null;
  let source = 'the link';
  const tree = session.schema.tree;
  if (/[#&]s=/.test(location.hash)) from = state.decode(location.hash, tree);
  else {
    const saved = state.load();
    source = 'the case saved in this browser';
    if (saved) from = state.decode(saved, tree);
  }
  const D = session.defaultUi;
  const runs = from?.runs ?? null;
  if (!from || !from.scenario) return { scenario: structuredClone(session.pageDefault), ui: D, runs, notes: from ? from.notes : [] };
  const s = from.scenario;
  if (s.wave) s.wave = deepMerge(session.schema.waveDefaults, s.wave);
  if (s.sea_state) s.sea_state = deepMerge(session.schema.seaDefaults, s.sea_state);
  const notes = from.notes.length ? [`Some of ${source} could not be used: ${from.notes.join('; ')}.`] : [];
  return { scenario: deepMerge(session.pageDefault, s), ui: deepMerge(D, from.ui || {}), runs, notes };
}
