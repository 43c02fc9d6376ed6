// The statistics of a sea state in the page (issue 16): the "Probability (sea state)" tab
// runs the core's `probability` split over the workers' pool (engine.js Pool.probability:
// each worker every realisation and its share of the onsets, merged by the core), with
// progress across the pool and a Cancel that stops every worker; it prices the run first
// (`estimateCost`) and asks before a long one. It shows the probabilities at the thresholds
// with their intervals, the histogram of the dynamic angle, the exceedance curve with its
// confidence band and the convergence with the number of samples. The "Roll statistics" tab
// runs `rollStats` (no moment) in a worker of its own. The options live in the link's page
// settings (session.ui.probability, session.ui.rollStats). Only textContent reaches the page.
import { session } from './session.js';
import { Engine, Pool, Cancelled } from './engine.js';
import * as charts from './charts.js';
import { explain, message, plainNames } from './messages.js';
import { readForm, saveState, fmt } from './form.js';
import { numberBox, caseCaption } from './results.js';
import { checkOptions, PROBABILITY_RANGES, ROLL_STATS_RANGES, timeLeft } from './sea.js';
import { pace, notePace } from './runs.js';
import { setBusyButton } from './sea-needs.js';
import { probabilityCsv, rollStatsCsv, saveText } from './downloads.js';

const $ = (id) => document.getElementById(id);

/**
 * Expected time in the page (s) above which a probability run waits for the visitor's yes:
 * 30 s. A run the visitor starts is asked for, unlike a linked case (runs.js asks above
 * 5 s), so only a wait long enough to want to change the options first is asked about.
 */
export const ASK_ABOVE_S = 30;

const EMPTY = {
  hist: 'Press “Compute the probability” (in a sea state) to see the dynamic angle’s histogram',
  exceed: 'The probability of exceeding each angle, with its confidence band, shows here',
  conv: 'How the estimates converge with the number of samples shows here',
  rollstats: 'Press “Compute the roll statistics” (in a sea state) to see the roll maxima and their fits',
};
const OPTION_INPUTS = { onsets: 'prob-onsets', seeds: 'prob-seeds', record_s: 'prob-record', confidence: 'prob-confidence' };
const RS_INPUTS = { seeds: 'rs-seeds', record_s: 'rs-record' };

let pool = null;
let rsEngine = null;
/** The last probability shown: {scenario, options, result, workers, seconds, caption}. */
let shown = null;
let rsShown = null;

/** Probabilities as a person reads them: 0.034, 2.0e-4, 0 and 1 exactly. */
export function pText(p) {
  if (p === 0 || p === 1) return String(p);
  if (p >= 0.01) return p.toFixed(3);
  return p.toExponential(1);
}

/** The options typed into `inputs` ({option: input id}) as numbers (NaN when not one). */
function readOptions(inputs) {
  const o = {};
  for (const [k, id] of Object.entries(inputs)) {
    const t = $(id).value.trim().replace(',', '.');
    o[k] = t === '' ? NaN : Number(t);
  }
  return o;
}

function showOptionErrors(inputs, bad) {
  for (const [k, id] of Object.entries(inputs)) {
    const b = bad.find(([name]) => name === k);
    $(`${id}-msg`).textContent = b ? b[1] : '';
    if (b) $(id).setAttribute('aria-invalid', 'true'); else $(id).removeAttribute('aria-invalid');
  }
}

/** The options of the page settings (else the core's defaults) into the boxes. */
export function showOptions() {
  const d = session.options.probability;
  const p = { ...d, ...(session.ui?.probability || {}) };
  for (const [k, id] of Object.entries(OPTION_INPUTS)) $(id).value = String(p[k]);
  const r = { ...session.options.roll_stats, ...(session.ui?.rollStats || {}) };
  for (const [k, id] of Object.entries(RS_INPUTS)) $(id).value = String(r[k]);
}

/** Keep the options typed in the page settings (the link), when they are valid. */
function keepOptions() {
  const o = readOptions(OPTION_INPUTS);
  const bad = checkOptions(o, PROBABILITY_RANGES);
  showOptionErrors(OPTION_INPUTS, bad);
  const r = readOptions(RS_INPUTS);
  const badR = checkOptions(r, ROLL_STATS_RANGES);
  showOptionErrors(RS_INPUTS, badR);
  if (!bad.length) session.ui.probability = o;
  if (!badR.length) session.ui.rollStats = r;
  saveState(readForm());
}

/** The case of the form for a sea-state statistic, or null with the reason in `msg`. */
function seaCase(ctx, msg, what) {
  const f = ctx.currentCase();
  if (f.errors.length) {
    msg.textContent = `Check the highlighted fields of the form first: ${f.errors.map(([, m]) => m).join('; ')}.`;
    return null;
  }
  if (!f.scenario.sea_state) {
    msg.textContent = `${what} needs a sea state: choose “sea state (irregular)” under Sea, then compute.`;
    return null;
  }
  return f;
}

/** The caption of a downloaded chart of this tab, or null when it shows nothing. */
export function probabilityCaption(canvas) {
  if (canvas === 'chart-rollstats') return rsShown?.caption ?? null;
  if (!canvas.startsWith('chart-prob-') || !shown) return null;
  return shown.caption;
}

/** Show a core error by the box it names, or above the button. */
function showError(e, msg, inputs) {
  const x = explain(message(e));
  const m = /field `(onsets|seeds|record_s|confidence)`/.exec(x.precise);
  if (m && inputs[m[1]]) {
    $(`${inputs[m[1]]}-msg`).textContent = x.text;
    $(inputs[m[1]]).setAttribute('aria-invalid', 'true');
  }
  msg.textContent = x.text;
  msg.title = x.precise !== x.text ? `heelwave core: ${x.precise}` : '';
}

/** Wire both tabs. `ctx`: module (the compiled core), currentCase() of the form. */
export function setupProbability(ctx) {
  for (const [k, id] of [['hist', 'chart-prob-hist'], ['exceed', 'chart-prob-exceed'], ['conv', 'chart-prob-conv'], ['rollstats', 'chart-rollstats']]) charts.draw(id, null, EMPTY[k]);
  showOptions();
  for (const id of [...Object.values(OPTION_INPUTS), ...Object.values(RS_INPUTS)]) $(id).addEventListener('input', keepOptions);

  setupProbabilityTab(ctx);
  setupRollStats(ctx);
  const form = $('form');
  for (const ev of ['input', 'change']) form.addEventListener(ev, () => setTimeout(markStale, 0));
}


/** The elements of the probability tab, and its busy state. */
function probabilityUi() {
  const msg = $('prob-msg');
  const st = $('prob-status');
  const button = $('run-prob');
  const cancelButton = $('cancel-prob');
  const box = $('prob-progress-box');
  const bar = $('prob-progress');
  const label = $('prob-progress-label');

  const busy = (on) => {
    setBusyButton(button, on);
    setBusyButton($('prob-rerun'), on);
    cancelButton.disabled = !on;
    box.hidden = !on;
    st.className = on ? 'ana-status busy' : 'ana-status';
  };

  return { msg, st, button, cancelButton, box, bar, label, busy };
}

/** The probability tab: price the run (the core's estimate), ask when long, run on the pool. */
function setupProbabilityTab(ctx) {
  const ui = probabilityUi();
  const { button, cancelButton } = ui;
  const start = () => startProbability(ctx, ui);
  $('dl-prob-csv').addEventListener('click', () => {
    if (shown) saveText(probabilityCsv(shown.result, shown.scenario, shown.options), 'text/csv', 'heelwave-probability.csv');
  });
  $('dl-rollstats-csv').addEventListener('click', () => {
    const r = session.rollStats;
    if (r) saveText(rollStatsCsv(r.result, r.scenario, r.options), 'text/csv', 'heelwave-roll-statistics.csv');
  });
  button.addEventListener('click', start);
  $('prob-rerun').addEventListener('click', start);
  cancelButton.addEventListener('click', () => { pool?.terminate(); pool = null; });

}

/** Check the options, price the run in a worker and run it (or ask first when it is long). */
async function startProbability(ctx, ui) {
  const { msg, st, button, busy } = ui;
  if (button.disabled) return;
  msg.textContent = '';
  msg.title = '';
  $('prob-ask').hidden = true;
  const f = seaCase(ctx, msg, 'The probability of a dynamic angle');
  if (!f) return;
  const typed = readOptions(OPTION_INPUTS);
  const bad = checkOptions(typed, PROBABILITY_RANGES);
  showOptionErrors(OPTION_INPUTS, bad);
  if (bad.length) { msg.textContent = 'Check the options above the button.'; $(OPTION_INPUTS[bad[0][0]]).focus(); return; }
  const options = { ...typed, thresholds_deg: [], downflooding_deg: f.scenario.criteria?.downflooding_angle_deg ?? null };
  const workers = Pool.probabilityWorkers(options);
  busy(true);
  st.textContent = 'Pricing the run…';
  let est = null;
  try {
    pool ??= new Pool(ctx.module);
    // Priced as one worker's share (what each worker runs, and what the core's work limit
    // is checked on in each): the shares run side by side.
    const share = workers > 1 ? { ...options, part: { index: 0, count: workers } } : options;
    est = await pool.size(1)[0].call('estimate', { command: 'probability', scenario: f.scenario, options: share });
  } catch (e) {
    busy(false);
    st.textContent = '';
    if (!(e instanceof Cancelled)) showError(e, msg, OPTION_INPUTS);
    else msg.textContent = 'Stopped.';
    return;
  }
  // In this page's time on this machine (the pace of its last measured run), the shares
  // side by side: more workers than cores share them.
  const cores = Math.max(1, navigator.hardwareConcurrency || 2);
  const seconds = est.seconds * pace() * Math.max(1, workers / cores);
  if (!est.within_limit) {
    busy(false);
    st.textContent = '';
    msg.textContent = `This run is more than the page computes at once (about ${Math.round(est.seconds)} s of computing for each of ${workers} worker${workers > 1 ? 's' : ''}; the limit is ${Math.round(est.limit_s)} s): use fewer onsets or realisations, a shorter record, or fewer wave components.`;
    return;
  }
  const go = () => runProbability(ctx, ui, f, options, seconds, est, workers / cores);
  if (seconds > ASK_ABOVE_S) {
    busy(false);
    st.textContent = '';
    const shown = seconds < 100 ? Math.round(seconds) : Math.round(seconds / 10) * 10;
    $('prob-ask-text').textContent = `This run will take about ${shown} s on ${workers} worker${workers > 1 ? 's' : ''} `
      + `(${options.onsets.toLocaleString('en-GB')} onsets × ${options.seeds} realisation${options.seeds > 1 ? 's' : ''} of ${options.record_s} s `
      + `on ${est.panels.toLocaleString('en-GB')} panels; ${estimateBasis()}); start it?`;
    $('prob-ask').hidden = false;
    $('prob-ask-yes').onclick = () => { $('prob-ask').hidden = true; busy(true); go(); };
    $('prob-ask-no').onclick = () => { $('prob-ask').hidden = true; st.textContent = 'Not run.'; };
    $('prob-ask-yes').focus({ preventScroll: true });
    return;
  }
  go();
}

/**
 * The basis of a time the page gives before it has measured anything of a run: the core's
 * estimate (`estimateCost`, the native reference core) times this machine's pace, measured on
 * the last run here, or the module's usual 1.3 before any.
 */
export function estimateBasis() {
  return session.pace == null
    ? 'the core’s estimate × 1.3 (no run measured on this machine yet)'
    : 'the core’s estimate at the speed this machine ran its last case';
}

/** Run the probability on the pool, with its progress, and show it. */
async function runProbability(ctx, ui, f, options, seconds, est, share) {
  const { msg, st, bar, label, busy } = ui;
  const total = options.onsets * options.seeds;
  const seeds = options.seeds;
  const workers = Pool.probabilityWorkers(options);
  const about = Math.max(1, Math.round(seconds));
  st.textContent = `Running the realisations on ${workers} worker${workers > 1 ? 's' : ''} (about ${about} s: ${estimateBasis()})…`;
  const t0 = performance.now();
  // Progress from the first second: each worker simulates a realisation's record (its share
  // done reported by the core), then branches its onsets there (each onset reported), then
  // the next realisation. The time left is measured from those as soon as it can be (the
  // first record's time, the onsets' pace), else the core's estimate at this machine's pace.
  let done = 0;
  let records = 0;
  let firstRecordS = null;
  // When the workers' first word came (the whole module loaded and the first hundredth of
  // the first record simulated): the run's pace is measured from there.
  let started = null;
  const tick = () => {
    const t = (performance.now() - t0) / 1000;
    const run = started == null ? 0 : t - started;
    if (firstRecordS == null && records >= 1) firstRecordS = run;
    const left = started == null ? null : timeLeft({ t: run, records, seeds, done, total, firstRecordS, seconds });
    bar.max = 1;
    bar.value = left == null ? Math.min(0.95, t / seconds) : Math.min(0.99, t / (t + left));
    const inRecord = records < seeds && (records === 0 || records > Math.floor(records));
    const k = Math.min(seeds, Math.floor(records) + 1);
    const phase = inRecord && done < total
      ? ` · simulating the sea’s record ${k} of ${seeds}: ${Math.round(100 * (records - Math.floor(records)))} %`
      : '';
    const time = left == null
      ? `${fmt(t, 0)} s of about ${about} s (${estimateBasis()})`
      : `${fmt(t, 0)} s, about ${Math.max(1, Math.round(left))} s left (measured on this run)`;
    label.textContent = `${done} of ${total} onsets${phase} · ${time}`;
  };
  tick();
  const timer = setInterval(tick, 500);
  try {
    pool ??= new Pool(ctx.module);
    const { result } = await pool.probability(f.scenario, options, (d, _total, r) => {
      done = d;
      records = r ?? records;
      if (started == null) started = (performance.now() - t0) / 1000;
      tick();
      st.textContent = done
        ? `Branching from the realisations: ${done} of ${total} onsets done…`
        : `Simulating the sea’s realisations on ${workers} worker${workers > 1 ? 's' : ''} before the first onsets…`;
    });
    const s = (performance.now() - t0) / 1000;
    notePace(est, s / Math.max(1, share));
    const caption = `${caseCaption(f, null, null)} · probability: ${options.onsets} onsets × ${options.seeds} realisation${options.seeds > 1 ? 's' : ''} of ${options.record_s} s`;
    shown = { scenario: f.scenario, options, result, workers, seconds: s, caption, key: JSON.stringify([f.scenario, options]) };
    session.probability = shown;
    show(shown);
    $('dl-prob-csv').disabled = false;
    $('dl-json').disabled = false;
    st.dataset.done = `Done in ${fmt(s, 1)} s on ${workers} worker${workers > 1 ? 's' : ''}.`;
    st.textContent = st.dataset.done;
  } catch (e) {
    st.textContent = '';
    if (e instanceof Cancelled) { msg.textContent = 'Cancelled: every worker was stopped. The last result (if any) is kept.'; }
    else { pool?.terminate(); pool = null; showError(e, msg, OPTION_INPUTS); }
  } finally {
    clearInterval(timer);
    busy(false);
    markStale();
  }
}

/** The roll-statistics tab: the realisations without the moment in one worker. */
function setupRollStats(ctx) {
  const rsMsg = $('rollstats-msg');
  const rsSt = $('rollstats-status');
  const rsButton = $('run-rollstats');
  const rsCancel = $('cancel-rollstats');
  rsButton.addEventListener('click', async () => {
    if (rsButton.disabled) return;
    rsMsg.textContent = '';
    const f = seaCase(ctx, rsMsg, 'Roll statistics');
    if (!f) return;
    const options = readOptions(RS_INPUTS);
    const bad = checkOptions(options, ROLL_STATS_RANGES);
    showOptionErrors(RS_INPUTS, bad);
    if (bad.length) { rsMsg.textContent = 'Check the options above the button.'; return; }
    setBusyButton(rsButton, true);
    rsCancel.disabled = false;
    rsSt.className = 'ana-status busy';
    rsSt.textContent = 'Running the realisations without the moment…';
    const t0 = performance.now();
    try {
      rsEngine = rsEngine && !rsEngine.dead ? rsEngine : new Engine(ctx.module);
      const r = await rsEngine.call('rollStats', { scenario: f.scenario, options }, (done, total) => {
        rsSt.textContent = `Realisation ${done} of ${total} done…`;
      });
      const caption = `${caseCaption(f, null, null)} · roll statistics: ${options.seeds} realisation${options.seeds > 1 ? 's' : ''} of ${options.record_s} s`;
      rsShown = { scenario: JSON.stringify(f.scenario), result: r, caption, options };
      session.rollStats = { scenario: f.scenario, options, result: r };
      showRollStats(r);
      $('dl-rollstats-csv').disabled = false;
      $('dl-json').disabled = false;
      rsSt.className = 'ana-status';
      rsSt.textContent = `Done in ${fmt((performance.now() - t0) / 1000, 1)} s.`;
    } catch (e) {
      rsSt.className = 'ana-status';
      rsSt.textContent = '';
      if (e instanceof Cancelled) rsMsg.textContent = 'Cancelled.';
      else showError(e, rsMsg, RS_INPUTS);
    } finally {
      setBusyButton(rsButton, false);
      rsCancel.disabled = true;
    }
  });
  rsCancel.addEventListener('click', () => { rsEngine?.terminate(); rsEngine = null; });

}

/** Mark the shown results stale when the form (or the options) changed since. */
function markStale() {
  const f = readForm();
  const p = session.ui?.probability;
  const stale = !!shown && (JSON.stringify(f.scenario) !== JSON.stringify(shown.scenario)
    || (p && ['onsets', 'seeds', 'record_s', 'confidence'].some((k) => p[k] !== shown.options[k])));
  $('prob-stale').hidden = !stale;
  $('panel-prob').classList.toggle('is-stale', stale);
  const rsStale = !!rsShown && JSON.stringify(f.scenario) !== rsShown.scenario;
  if (rsStale && $('run-rollstats').dataset.busy !== '1') $('rollstats-status').textContent = 'The inputs changed since: compute again for the current case.';
}

function show({ result: r, workers, seconds }) {
  const dl = $('prob-numbers');
  dl.replaceChildren();
  const n = r.dynamic_angle_deg.length;
  const live = r.dynamic_angle_deg.filter((_, i) => !r.capsized[i]);
  const sorted = [...live].sort((a, b) => a - b);
  const median = sorted.length ? sorted[Math.floor((sorted.length - 1) / 2)] : null;
  numberBox(dl, 'Samples', `${n} (${r.onsets} onsets × ${r.seeds.length})`, '', { text: true, key: true });
  numberBox(dl, 'Median dynamic angle', median, '°', { key: true });
  numberBox(dl, 'Largest of the samples', sorted.length ? sorted[sorted.length - 1] : null, '°');
  numberBox(dl, 'Still-water energy balance', r.energy_balance_dynamic_angle_deg, '°');
  const caps = r.capsized.filter(Boolean).length;
  numberBox(dl, 'Capsizes', `${caps}`, '', { over: caps > 0 });
  numberBox(dl, 'Slot', r.slot_s, 's');
  numberBox(dl, 'Time', `${fmt(seconds, 1)} s on ${workers} worker${workers > 1 ? 's' : ''}`, '', { text: true });

  const rows = $('prob-rows');
  rows.replaceChildren();
  for (const e of r.exceedance) {
    const tr = document.createElement('tr');
    const name = /°$/.test(e.name) ? e.name : `${e.name} ${fmt(e.threshold_deg, 1)}°`;
    const cells = [name, `${e.exceed} of ${e.n}`, pText(e.probability), `${pText(e.lower)} – ${pText(e.upper)}`];
    for (const c of cells) { const td = document.createElement('td'); td.textContent = c; tr.append(td); }
    tr.dataset.threshold = e.name;
    rows.append(tr);
  }
  $('prob-interval-h').textContent = `${Math.round(100 * (r.exceedance[0]?.confidence ?? 0.95))} % interval`;
  $('prob-table').hidden = false;

  const notes = $('prob-notes');
  notes.replaceChildren();
  const lines = [...r.notes];
  if (r.slot_s < 3 * r.natural_roll_period_s) {
    lines.unshift(`Each onset has a slot of ${fmt(r.slot_s, 1)} s, less than three natural roll periods (${fmt(3 * r.natural_roll_period_s, 1)} s): neighbouring onsets meet much the same roll, so the samples are not independent and the intervals are narrower than they should be. Use a longer record, or more realisations instead of more onsets.`);
  }
  if (r.no_peak) lines.unshift(`${r.no_peak} branch${r.no_peak > 1 ? 'es' : ''} ended without a peak: the sample is the largest roll towards the moment.`);
  lines.push(`Realisations: the seed${r.seeds.length > 1 ? "s" : ""} ${r.seeds.join(', ')} of the sea (Hs ${fmt(r.sea_state.hs_m, 2)} m as discretised, ${r.sea_state.components} components); hydrodynamics: ${r.hydrodynamics}.`);
  for (const t of lines) { const li = document.createElement('li'); li.textContent = plainNames(t); notes.append(li); }

  charts.draw('chart-prob-hist', { p: r }, EMPTY.hist);
  charts.draw('chart-prob-exceed', { p: r }, EMPTY.exceed);
  charts.draw('chart-prob-conv', { p: r }, EMPTY.conv);
}

function showRollStats(r) {
  const dl = $('rollstats-numbers');
  dl.replaceChildren();
  numberBox(dl, 'Largest roll in an hour (Weibull)', r.weibull.largest_in_an_hour_deg, '°', { key: true });
  numberBox(dl, 'Largest roll in an hour (Rayleigh)', r.rayleigh.largest_in_an_hour_deg, '°', { key: true });
  numberBox(dl, 'Significant roll amplitude', r.significant_roll_amplitude_deg, '°');
  numberBox(dl, 'Largest roll observed', r.largest_observed_deg, '°');
  numberBox(dl, 'Roll maxima', `${r.maxima_deg.length} in ${fmt(r.analysed_s, 0)} s`, '', { text: true });
  numberBox(dl, 'Mean roll', r.mean_roll_deg, '°', { digits: 2 });
  numberBox(dl, 'Zero-upcrossing period of roll', r.tz_s, 's');
  numberBox(dl, 'Weibull shape', r.weibull.shape, '', { digits: 2 });
  const notes = $('rollstats-notes');
  notes.replaceChildren();
  for (const t of [...r.notes, `hydrodynamics: ${r.hydrodynamics}`]) { const li = document.createElement('li'); li.textContent = plainNames(t); notes.append(li); }
  charts.draw('chart-rollstats', { r }, EMPTY.rollstats);
}
