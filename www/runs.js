// Running the core: the statics after every change of the form (hydrostatics, hull, GZ,
// lever; debounced), a simulation, a sweep over the workers' pool, cancelling. Every
// computation runs in a worker (engine.js) so the page never freezes; this module owns the
// workers. Results are handed to results.js, messages to messages.js.
import { session } from './session.js';
import { Engine, Pool, Cancelled } from './engine.js';
import * as state from './state.js';
import { seaBlocked, setBusyButton } from './sea-needs.js';
import { readForm, linkScenario, saveState, updateInfo, updateVisibility, fillOwnLoading, fmt, isMeshFile } from './form.js';
import {
  coreErrors, setStatus, setMsg, showMsgs, showCoreError, focusFirst, message, explain,
} from './messages.js';
import {
  EMPTY, showHydro, showSim, voidSim, voidSweep, showRollBanner, drawSimCharts, drawProfile, drawRuns, showSweepSummary, runName, markStale,
} from './results.js';
import * as charts from './charts.js';
import { showCriteria } from './officer-ui.js';
import { offerWeatherTimeDomain } from './weather-td.js';
import { GROUPS, fieldId } from './officer.js';
import { SEA_NUMBERS, SEA_MORE } from './sea.js';

const $ = (id) => document.getElementById(id);

let statEngine = null;
let runEngine = null;
let pool = null;
let staticsSeq = 0;
let staticsTimer = 0;

/**
 * Settled when the page's first run is over (shown, failed, refused or waiting for the
 * visitor's yes): the criteria card and the service worker's install wait for it, so that
 * on a small machine the first result does not share the cores with them.
 */
let firstRunOver;
const firstRun = new Promise((resolve) => { firstRunOver = resolve; });
// Said to the rest of the page too: the service worker's install (sw-client.js) waits for it.
firstRun.then(() => {
  document.documentElement.dataset.firstRun = 'over';
  window.dispatchEvent(new Event('heelwave-first-run'));
});

/** The worker of the statics and the probe (made at start-up, kept). */
export function staticsEngine() {
  statEngine ??= new Engine(session.module, 'statics');
  return statEngine;
}

function simEngine() {
  runEngine ??= new Engine(session.module, 'run');
  return runEngine;
}

/**
 * Start the workers of the statics and the first run now, so that they load and instantiate
 * the core meanwhile; `module` may be the compile's promise (app.js starts them before the
 * module is compiled).
 */
export function warmUp(module = session.module) {
  statEngine ??= new Engine(module, 'statics');
  runEngine ??= new Engine(module, 'run');
}

/** Run `f` after the page has painted what it shows now (or 100 ms, if no frame comes). */
function afterPaint(f) {
  let done = false;
  const once = () => { if (!done) { done = true; f(); } };
  requestAnimationFrame(() => setTimeout(once, 0));
  setTimeout(once, 100);
}

/** Inputs whose core messages a change of `id` may make out of date. */
function related(id) {
  const groups = [
    ['wave-value', 'height-value', 'wave-by', 'height-by', 'sea', 'heading', 'heading-other'],
    ['moment-value', 'moment-by', 'displacement', 'draft', 'load-by'],
    ['displacement', 'draft', 'kg', 'lcg', 'kxx', 'kyy', 'alpha', 'beta', 'load-by', 'loading', 'hull', 'mesh', 'mesh-stations'],
    ['speed-ms', 'speed-kn'], ['sweep-from', 'sweep-to', 'sweep-step'],
    // The officer's fields depend on each other (windage area and height, passengers, the cause).
    [...GROUPS['rules-fields'].map(fieldId), ...GROUPS['cause-fields'].map(fieldId), 'moment-by'],
    [...GROUPS['dims-fields'].map(fieldId), ...GROUPS['mesh-fields'].map(fieldId), 'hull'],
    // The sea's breaking limit (the core's check of a sea state) is of Hs, the period, the band and the components together.
    ['sea', 'sea-period', 'sea-period-by', 'sea-state-components', ...['sea_state.spectrum', ...SEA_NUMBERS, ...SEA_MORE].map(fieldId)],
  ];
  const out = new Set([id]);
  for (const g of groups) if (g.includes(id)) for (const x of g) out.add(x);
  return out;
}

/**
 * React to a change of input `changed` (null: anything): messages, URL, info, statics (after
 * 180 ms of quiet; at once with `now`, the page's start).
 */
export function onChange(changed = null, { now = false } = {}) {
  updateVisibility();
  const f = readForm();
  session.ui = f.ui;
  // Core messages stay until the core has seen the inputs again, except for what changed.
  if (changed) for (const id of related(changed)) coreErrors.delete(id);
  else coreErrors.clear();
  showMsgs(f.errors);
  saveState(f);
  updateInfo(f);
  markStale(f);
  clearTimeout(staticsTimer);
  // Statics still computing are of an older form: their answer must not land (messages).
  staticsSeq++;
  // Counted now, not when the timer fires: a run started in the 180 ms before the statics
  // begin is newer than this change, and its status must not be replaced by "Ready".
  const runsAtChange = { runs: session.runsStarted, status: $('status').textContent };
  // A field the page refuses: the statics of the last good form stay, marked; with none yet,
  // the cards say why they are empty rather than "Computing…".
  if (f.errors.some(([id]) => !id.startsWith('sweep-'))) {
    if (session.criteria) showCriteria(session.criteria, { stale: true });
    if (!session.statics) notComputed('the highlighted fields need a change first.');
  }
  // At the page's start the job goes to the worker at once, ahead of the rest of the set-up.
  else if (now) runStatics(f, runsAtChange);
  else staticsTimer = setTimeout(() => runStatics(f, runsAtChange), 180);
}

/**
 * Hydrostatics, GZ and lever for the form; says "Ready" only if no run started after
 * `before.runs` and the status line still says what it said then (`before.status`: a newer
 * word, such as a refused run's, stays).
 */
async function runStatics(f, before = { runs: session.runsStarted, status: $('status').textContent }) {
  const seq = staticsSeq;
  try {
    const r = await staticsEngine().call('statics', { scenario: f.scenario, gz: session.options.gz });
    if (seq !== staticsSeq) return;
    const prevDisp = session.statics?.hydro?.displacement_t;
    // A hull file is called by its file name (its own name may be another).
    if (f.ui.hullFile) { r.outline.name = f.ui.hullFile; r.hydro.hull = f.ui.hullFile; }
    session.statics = r;
    session.staticsCase = f.scenario;
    session.staticsVoid = null;
    // The statics have checked every field but the hydrodynamics (a run or the probe does).
    for (const id of [...coreErrors.keys()]) if (id !== 'hydro') coreErrors.delete(id);
    showMsgs(f.errors);
    fillOwnLoading(r);
    showHydro(r, f);
    markStale(readForm());
    if (r.heelingError && !showCoreError(r.heelingError, 'field')) setMsg('moment-value', explain(r.heelingError).text, r.heelingError);
    if (!performance.getEntriesByName('hw:statics-drawn').length) performance.mark('hw:statics-drawn');
    // The GZ chart in a task of its own (a result arriving meanwhile is shown first), unless
    // newer statics replaced these.
    setTimeout(() => {
      if (session.statics !== r) return;
      charts.draw('chart-gz', r.gz ? { gz: r.gz, heeling: r.heeling } : null, r.gzError ? `No GZ curve: ${r.gzError}` : EMPTY.gz);
      if (!performance.getEntriesByName('hw:gz-drawn').length) performance.mark('hw:gz-drawn');
    }, 0);
    runCriteria(f, seq);
    if (session.sim && !session.simStatics) {
      // A run of this same case that finished first (the two go side by side) gets its
      // floating; its wave profile is drawn with it.
      if (JSON.stringify(session.simCase?.scenario) === JSON.stringify(f.scenario)) session.simStatics = r;
      drawProfile();
    }
    updateInfo(f);
    compareMeshes(f, r);
    if (!session.busy && !session.asking && session.runsStarted === before.runs
      && $('status').textContent === before.status) setStatus(`Ready — ${r.outline.name}, ${r.hydro.panels} panels. Change the inputs and run.`);
    // A moment in kN·m becomes a lever with the displacement: redo when it changed.
    if (f.provisional || (f.ui.momentBy === 'moment' && r.hydro.displacement_t !== prevDisp
      && f.momentDisplacement !== r.hydro.displacement_t)) { onChange(); return; }
    // The first run of the case shown, so that the charts say something straight away.
    if (session.autoRun) { session.autoRun = false; autoRun(); }
  } catch (e) {
    if (e instanceof Cancelled || seq !== staticsSeq) return;
    // The first run waited for these statics (a moment in kN·m): it will not come now.
    if (session.autoRun) firstRunOver();
    session.autoRun = false;
    const msg = message(e);
    const id = showCoreError(msg, 'field');
    notComputed(id ? 'the highlighted field needs a change first.' : `the hydrostatics failed: ${explain(msg).text}`);
    if (!session.busy) setStatus(id ? 'Check the highlighted field.' : `Error: ${explain(msg).text}`, 'error');
  }
}

/**
 * The statics of the form are not computed (a field the page or the core refuses): the
 * hydrostatics, the GZ chart and the criteria of an earlier form go, and each says why, so
 * that nothing stays "Computing…" or "Checking…".
 */
function notComputed(why) {
  session.staticsVoid = why;
  session.statics = null;
  session.staticsCase = null;
  session.criteria = null;
  showCriteria(null, { notRun: why });
  offerWeatherTimeDomain(null);
  $('hull-name').textContent = '';
  $('hull-info').textContent = '';
  const t = document.querySelector('#hydro-table tbody');
  t.replaceChildren();
  const tr = document.createElement('tr');
  const td = document.createElement('td');
  td.className = 'void';
  td.textContent = `Not computed, because ${why}`;
  tr.append(td);
  t.append(tr);
  document.querySelector('#heeling-table tbody').replaceChildren();
  charts.draw('chart-gz', null, `No GZ curve: not computed, because ${why}`);
}

/**
 * The stability rules' verdicts on the form's loading (the core's `criteria`), after the
 * statics of the same form; a newer change of the form makes the answer stale, not shown.
 */
async function runCriteria(f, seq) {
  const before = session.criteria;
  showCriteria(null);
  if (before) showCriteria(before, { stale: true });
  // After the page's first result (at once once that is over).
  await firstRun;
  if (seq !== staticsSeq) return;
  try {
    const c = await staticsEngine().call('criteria', { scenario: f.scenario });
    if (seq !== staticsSeq) return;
    // The heeling lever of the form's cause over heel, for the criteria's GZ chart: the
    // core's curve (`heeling()`'s lever_curve: l cos φ for a weight moved across, the rise of
    // G of a lift included); the wind's levers are the chart's own lw1 and lw2.
    const kind = f.scenario.heeling?.cause?.kind;
    const curve = session.statics?.heeling?.lever_curve;
    c.causeLever = !curve?.heel_deg?.length || kind === 'wind' ? null : curve;
    session.criteria = c;
    session.criteriaCase = f.scenario;
    showCriteria(c);
    offerWeatherTimeDomain(c);
    if (session.sim) showRollBanner(session.sim);
  } catch (e) {
    if (e instanceof Cancelled || seq !== staticsSeq) return;
    session.criteria = null;
    const msg = message(e);
    showCriteria(null, { error: explain(msg).text });
    offerWeatherTimeDomain(null);
    showCoreError(msg, 'field');
  }
}

/** The last mesh comparison: its case key and result (the full mesh is costly: once a ship). */
let meshCompared = { key: null, result: null, seq: 0 };

const pct = (a, b) => `${a >= b ? '+' : '−'}${fmt(Math.abs(100 * (a - b) / b), 2)} %`;

/**
 * For an imported mesh, say what it runs on: its own facets, or the time-domain mesh cut
 * from it with the difference that makes against the full mesh at this loading (volume,
 * draft, GMt, GZ at 30°; `meshComparison` in the statics worker, once per ship).
 */
function compareMeshes(f, r) {
  const info = $('mesh-stations-info');
  const s = f.scenario;
  if (!f.ui.hullFile || !isMeshFile(f.ui.hullFile)) { info.textContent = ''; return; }
  if (s.mesh_stations == null) {
    info.textContent = `The file’s ${r.hydro.panels.toLocaleString('en-GB')} panels, every one in every time step: `
      + 'cut it into sections for a faster simulation.';
    return;
  }
  const key = JSON.stringify([s.hull, s.mesh, s.mesh_stations, s.loading, s.water]);
  const show = (c) => {
    const { full, coarse } = c;
    info.textContent = `${coarse.panels.toLocaleString('en-GB')} panels cut from the file’s ${full.panels.toLocaleString('en-GB')} `
      + `(${s.mesh_stations} sections, ${s.mesh} density). Against the full mesh at this loading: `
      + `enclosed volume ${pct(coarse.enclosed_volume_m3, full.enclosed_volume_m3)}, `
      + `draft ${coarse.draft_m >= full.draft_m ? '+' : '−'}${fmt(Math.abs(coarse.draft_m - full.draft_m) * 1000, 0)} mm, `
      + `GMt ${pct(coarse.gmt_m, full.gmt_m)} (${fmt(coarse.gmt_m, 3)} against ${fmt(full.gmt_m, 3)} m), `
      + `GZ at 30° ${pct(coarse.gz_30_m, full.gz_30_m)} (${fmt(coarse.gz_30_m, 3)} against ${fmt(full.gz_30_m, 3)} m).`;
    info.dataset.full = String(full.panels);
    info.dataset.coarse = String(coarse.panels);
  };
  if (meshCompared.key === key && meshCompared.result) { show(meshCompared.result); return; }
  const seq = ++meshCompared.seq;
  meshCompared = { key, result: null, seq };
  info.textContent = `${r.hydro.panels.toLocaleString('en-GB')} panels cut from the file: comparing with the full mesh…`;
  staticsEngine().call('meshComparison', { scenario: s }).then((c) => {
    if (meshCompared.seq !== seq) return;
    meshCompared.result = c;
    show(c);
  }).catch((e) => {
    if (e instanceof Cancelled || meshCompared.seq !== seq) return;
    info.textContent = `${r.hydro.panels.toLocaleString('en-GB')} panels cut from the file (no comparison with the full mesh: ${explain(message(e)).text}).`;
  });
}

function setBusy(kind, label) {
  session.busy = kind;
  $('run-simulate').disabled = !!kind;
  setBusyButton($('run-sweep'), !!kind);
  setBusyButton($('rerun-sweep'), !!kind);
  $('cancel').disabled = !kind;
  $('progress-box').hidden = !kind;
  if (kind) {
    session.runsStarted++;
    $('progress-label').textContent = label;
    const p = $('progress');
    if (kind === 'sweep') { p.max = 1; p.value = 0; } else p.removeAttribute('value');
    setStatus(label, 'busy');
  }
}

/** The form, refused while a moment in kN·m waits for the displacement. */
export function currentCase() {
  const f = readForm();
  if (f.provisional) f.errors.push(['moment-value', 'the displacement is not known yet: wait for the hydrostatics']);
  return f;
}

/** Only the errors that stop a simulation (the sweep fields do not). */
const simErrors = (f) => f.errors.filter(([id]) => !id.startsWith('sweep-'));

/**
 * Expected computing time in this page (s) above which the page asks before it runs a case
 * it was not asked to run (a link's, the last visit's): 5 s. The default case takes about
 * 0.4 s and the paper's still-water and wave cases under 2 s, so they run at once; a visitor
 * who opened a link waits a few seconds for an answer without wondering, and on a phone
 * (about 4 times slower) 5 s become 20 s of a busy worker and a warm battery: beyond that the
 * visitor decides. A case over the core's work limit is not asked about: it refuses up front.
 */
export const ASK_ABOVE_S = 5;
/**
 * How much slower the WebAssembly module computes than the native reference core that
 * `estimateCost` prices (BENCHMARKS.md: about 1.3 times).
 */
export const WASM_SLOWER = 1.3;

/**
 * The page's pace on this machine: the computing time a run took here over the core's
 * estimate of it (`estimateCost`, priced on the native reference core), kept from the last
 * run measured. Before any, WASM_SLOWER. A loaded machine or a slow phone raises it, so that
 * the next estimate the page gives is of this machine.
 */
export function pace() {
  return session.pace ?? WASM_SLOWER;
}

/** Learn the pace from a run of `seconds` (s, measured) whose estimate was `est`. */
export function notePace(est, seconds) {
  if (!est?.seconds || !(seconds > 0.3)) return; // too short to tell (start-up costs dominate)
  session.pace = Math.min(20, Math.max(0.5, seconds / est.seconds));
}

/** The question to ask before running a case of this estimate, or null to run it at once. */
export function askText(est) {
  if (!est || !est.within_limit) return null;
  const seconds = est.seconds * WASM_SLOWER;
  if (!(seconds > ASK_ABOVE_S)) return null;
  const shown = seconds < 100 ? Math.round(seconds) : Math.round(seconds / 10) * 10;
  return `This case will take about ${shown} s of computing; run it?`;
}

/**
 * Run the case the page opened with (a link's, the last visit's, the default) unless it is
 * long: the core estimates its cost first (`estimateCost`, in the run worker, which holds
 * the hull file) and a long case waits for the visitor's yes.
 */
export async function autoRun() {
  if (session.busy) { firstRunOver(); return; }
  const f = currentCase();
  // In the run worker, the estimate and (unless the case is long) the run as one job: the
  // statics worker stays free for the statics.
  const est = await runSimulate({ reveal: false, auto: true });
  if (est === undefined) return;
  const text = askText(est);
  if (!text) return;
  const box = $('ask-run');
  $('ask-run-text').textContent = text;
  const gb = (v) => Math.round(v).toLocaleString('en-GB');
  const sc = f.scenario;
  const tight = sc.solver && sc.solver.rtol < session.pageDefault.solver.rtol
    ? `, a solver tolerance of ${sc.solver.rtol} (the page's is ${session.pageDefault.solver.rtol})` : '';
  const short = est.fields.some((x) => x.startsWith('loading.kxx_m')) ? ', a very short roll or pitch period (kxx, kyy)' : '';
  $('ask-run-why').textContent = `It came with the page's address or from your last visit, so it was not started. `
    + `What makes it long: ${gb(sc.duration_s)} s of simulated time${tight}${short}, on ${gb(est.panels)} panels `
    + `(${gb(est.evaluations)} evaluations of the wave loads). You can also change the inputs first and press Run simulation.`;
  box.hidden = false;
  session.asking = true;
  setStatus('Not run yet: this case is long. Run it, or change the inputs first.');
  $('ask-run-yes').onclick = () => { runSimulate({ reveal: false }); };
  $('ask-run-no').onclick = () => { box.hidden = true; session.asking = false; setStatus('Not run. Change the inputs, or press Run simulation when ready.'); };
  $('ask-run-yes').focus({ preventScroll: true });
}

/**
 * Run the form's case; `reveal: false` (the page's own first run) leaves the scroll alone.
 * With `auto` (a case the page opened with, autoRun) the core first estimates its cost in
 * the worker and a long case is not run: the estimate is returned instead, for the page to
 * ask (undefined otherwise).
 */
export async function runSimulate(opts = {}) {
  try {
    return await simulateCase(opts);
  } finally {
    firstRunOver();
  }
}

async function simulateCase(opts) {
  if (session.busy) return undefined;
  $('ask-run').hidden = true;
  session.asking = false;
  const reveal = opts.reveal !== false;
  const f = currentCase();
  const errors = simErrors(f);
  showMsgs(f.errors);
  if (errors.length) {
    setStatus('Not run: check the highlighted fields.', 'error');
    if (session.sim) voidSim('the highlighted fields need a change first.');
    focusFirst(errors);
    return undefined;
  }
  setBusy('simulate', 'Simulating the roll response…');
  const t0 = performance.now();
  try {
    let r;
    if (opts.auto) {
      const a = await simEngine().call('autoSimulate', { scenario: f.scenario, askAboveS: ASK_ABOVE_S, wasmSlower: WASM_SLOWER });
      if (!a.simulation) return a.estimate;
      r = a.simulation;
      notePace(a.estimate, a.seconds);
    } else r = await simEngine().call('simulate', { scenario: f.scenario });
    session.sim = r;
    session.simCase = f;
    // The floating of the case run (the statics are of the form when it started).
    session.simStatics = session.statics && JSON.stringify(session.staticsCase) === JSON.stringify(f.scenario) ? session.statics : null;
    coreErrors.clear();
    showMsgs(f.errors);
    showSim(r);
    markStale(readForm());
    if (reveal) revealResults();
    if (!performance.getEntriesByName('hw:first-result').length) performance.mark('hw:first-result');
    setStatus(`Simulation done in ${fmt((performance.now() - t0) / 1000, 1)} s: dynamic angle ${fmt(r.dynamic_angle_deg, 1)}°${r.capsized ? ' — CAPSIZED' : ''}.`);
    // The numbers are painted first, the charts of the same run just after (unless a newer
    // run replaced it meanwhile).
    afterPaint(() => {
      if (session.sim !== r) return;
      drawSimCharts();
      if (!performance.getEntriesByName('hw:sim-charts-drawn').length) performance.mark('hw:sim-charts-drawn');
    });
  } catch (e) {
    if (e instanceof Cancelled) setStatus('Simulation cancelled. The page is ready.');
    else {
      const id = showCoreError(message(e));
      voidSim(explain(message(e)).text);
      // The statics and criteria shown, when of an earlier form, go too (this form's come
      // with its statics, or say why not).
      if (JSON.stringify(session.staticsCase) !== JSON.stringify(f.scenario)) notComputed('the last run of this case failed (see the message by the field).');
      if (id) $(id)?.focus?.();
    }
  } finally {
    setBusy(null);
  }
  return undefined;
}

export async function runSweep() {
  if (session.busy) return;
  // The sea chosen stops the sweep (its button says why): the stale note's button too.
  if (seaBlocked('run-sweep')) { setStatus(`Not run: ${$('run-sweep').dataset.seaNeed}`, 'error'); return; }
  const f = currentCase();
  showMsgs(f.errors);
  if (f.errors.length) { setStatus('Not run: check the highlighted fields.', 'error'); focusFirst(f.errors); return; }
  const positions = f.positions;
  const full = f.ui.sweep.full;
  setBusy('sweep', `Sweep of ${positions.length} crest positions: start-up (settling the ship in the wave)…`);
  const t0 = performance.now();
  try {
    pool ??= new Pool(session.module);
    const p = $('progress');
    p.max = positions.length;
    const { result, workers } = await pool.sweep(f.scenario, positions, full, (done, total) => {
      p.value = done;
      const text = `Sweep: ${done} of ${total} crest positions done`;
      $('progress-label').textContent = text;
      setStatus(`${text}…`, 'busy');
    });
    const seconds = (performance.now() - t0) / 1000;
    const name = runName(f, session.pageDefault, session.runs.map((r) => r.name));
    session.lastSweep = { ...result, name, scenario: linkScenario(f), sweep: f.ui.sweep, seconds, workers, full };
    session.runs.push({ name, ...result });
    while (session.runs.length > state.MAX_RUNS) session.runs.shift();
    state.saveRuns(session.runs);
    saveState(readForm());
    coreErrors.clear();
    showMsgs([]);
    drawRuns();
    showSweepSummary(result, name, seconds, workers);
    markStale(readForm());
    revealResults();
    setStatus(`Sweep done: ${positions.length} crest positions in ${fmt(seconds, 1)} s on ${workers} worker${workers > 1 ? 's' : ''}${full ? ' (whole runs)' : ' (first swing)'}.`);
  } catch (e) {
    if (e instanceof Cancelled) setStatus('Sweep cancelled: the workers were stopped. The page is ready.');
    else {
      pool?.terminate();
      pool = null;
      voidSweep();
      const id = showCoreError(message(e));
      if (id) $(id)?.focus?.();
    }
  } finally {
    setBusy(null);
  }
}

/** On a phone the results are below the form: bring them into view after a run asked for. */
function revealResults() {
  if (window.matchMedia('(max-width: 700px)').matches) $('results').scrollIntoView({ block: 'start' });
}

export function cancel() {
  pool?.terminate();
  pool = null;
  runEngine?.terminate();
  runEngine = null;
}

/** Check at once whether the chosen hydrodynamics can be built, and say so by the field. */
export async function probeHydro() {
  const f = readForm();
  if (simErrors(f).length) return;
  $('hydro-msg').textContent = '';
  try {
    await staticsEngine().call('probe', { scenario: f.scenario });
  } catch (e) {
    if (e instanceof Cancelled) return;
    if ($('hydro').value === f.scenario.hydrodynamics) {
      const { text, precise } = explain(message(e));
      coreErrors.set('hydro', [text, precise]);
      setMsg('hydro', text, precise);
    }
  }
}
