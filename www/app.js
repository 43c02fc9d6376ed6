// heelwave page: start-up and wiring. The WebAssembly core's first module (pkg/first: what
// the first answer needs; engine.js and charts.js load the whole module, pkg/, when asked) is
// compiled once here; this thread uses it for the schema, the unit conversions and the
// charts, and workers
// (engine.js, worker.js) run every computation so the page never freezes. The parts:
// form.js (reading and writing the form, the URL), messages.js (status line, messages next
// to the fields), runs.js (the statics, simulations and sweeps in workers), results.js
// (numbers, tables, charts), downloads.js (CSV, JSON), analyses.js (the paper's analyses),
// state.js (links and localStorage, checked against the core's schema of schema.js).
// User data only ever reaches the page through textContent.
import init, * as hw from './pkg/first/heelwave.js';
import { compileCore, setHullFile } from './engine.js';
import * as state from './state.js';
import { buildSchema } from './schema.js';
import { readHullFile } from './hullfile.js';
import * as charts from './charts.js';
import { setupAnalyses } from './analyses.js';
import { session } from './session.js';
import {
  FILE_OPTION, HULL_LABELS, LOADING_INPUTS, defaultUi, readForm, writeForm, restore, linkScenario, saveState,
  markAuto, setVal, setLoadedFile, resetLoading, convertWaveValue, convertHeight, convertMoment,
  parseNumber, fmt, fmtIn, isMeshFile, setMeshStations, DEFAULT_MESH_STATIONS,
} from './form.js';
import { KNOT } from './units.js';
import { coreErrors, setStatus, setMsg, showNotice, message, explain, setSchemaFields } from './messages.js';
import { onChange, runSimulate, runSweep, cancel, probeHydro, warmUp, currentCase, autoRun } from './runs.js';
import { EMPTY, drawRuns, drawSimCharts, numberBox, caseCaption } from './results.js';
import { seriesCsv, sweepCsv, saveText } from './downloads.js';
import { TERMS, termId, lookup } from './glossary.js';
import { setupGuided } from './guided.js';
import { buildOfficerFields, seedDimensions, forgetHullFields, DIMENSIONS, redrawCriteriaGz } from './officer-ui.js';
import { buildSeaFields } from './sea-ui.js';
import { setCommandSeas } from './sea-needs.js';
import { setupProbability, showOptions, probabilityCaption } from './probability.js';
import { setupWeatherTimeDomain } from './weather-td.js';

const $ = (id) => document.getElementById(id);

// ---------------------------------------------------------------- downloads

function downloadSeriesCsv() {
  if (session.sim) saveText(seriesCsv(session.sim), 'text/csv', 'heelwave-time-series.csv');
}

function downloadSweepCsv() {
  saveText(sweepCsv(session.runs), 'text/csv', 'heelwave-sweeps.csv');
}

/**
 * Every result the page shows, each with the scenario that made it: the statics of the form,
 * the simulation, the sweeps (the last one's case), the probability and the roll statistics.
 */
function downloadJson() {
  const f = readForm();
  const { statics, sim, simCase, probability: p, rollStats: rs, lastSweep } = session;
  const doc = {
    heelwave: hw.version(),
    scenario: linkScenario(f),
    statics_scenario: statics ? session.staticsCase : null,
    hydrostatics: statics?.hydro ?? null, heeling: statics?.heeling ?? null, gz: statics?.gz ?? null,
    simulation: sim ? { scenario: linkScenario(simCase), result: sim } : null,
    sweeps: session.runs,
    last_sweep: lastSweep ? { scenario: lastSweep.scenario, sweep: lastSweep.sweep, name: lastSweep.name } : null,
    probability: p ? { scenario: p.scenario, options: p.options, result: p.result } : null,
    roll_stats: rs ? { scenario: rs.scenario, options: rs.options, result: rs.result } : null,
  };
  saveText(JSON.stringify(doc, null, 1), 'application/json', 'heelwave-results.json');
}

async function copyLink() {
  try {
    await navigator.clipboard.writeText(location.href);
    setStatus('Link to this case copied.');
  } catch (e) {
    setStatus('Copy the address bar: it holds the whole case.');
  }
}

/** Write fitted roll damping into the form's α and β fields (the "use in scenario" button). */
function applyDamping(alpha, beta) {
  markAuto('alpha', false);
  markAuto('beta', false);
  setVal('alpha', alpha);
  setVal('beta', beta);
  onChange('alpha');
  coreErrors.delete('beta');
}

/** The caption of a downloaded chart: the case of the run it shows, or of the form. */
function captionOf(canvas) {
  const { sim, simCase, simStatics, statics } = session;
  const prob = probabilityCaption(canvas);
  if (prob) return prob;
  if (['chart-roll', 'chart-motions', 'chart-profile', 'chart-sea'].includes(canvas) && sim && simCase) {
    return caseCaption(simCase, (simStatics ?? statics)?.hydro, sim);
  }
  const f = readForm();
  if (canvas === 'chart-sweep') {
    const names = session.runs.map((r) => r.name).join('; ');
    return `heelwave · sweep runs: ${names || 'none'} · ${f.ui.hullFile || statics?.hydro?.hull || f.scenario.hull}`;
  }
  return caseCaption(f, statics?.hydro, null);
}

// ---------------------------------------------------------------- hull files

/** Give the workers a hull file's bytes once (engine.js) and offer it in the form. */
function useHullFile(file) {
  setHullFile(file);
  setLoadedFile(file);
}

async function takeFile(file) {
  if (!file) return;
  setMsg('hull', '');
  setStatus(`Reading ${file.name}…`, 'busy');
  try {
    const f = await readHullFile(file, session.limits.hull_file);
    useHullFile({ name: f.name, bytes: f.bytes });
    forgetHullFields(session.base, FILE_OPTION);
    // A mesh runs on a time-domain mesh cut from it unless the visitor picks its own.
    if (isMeshFile(f.name)) setMeshStations(DEFAULT_MESH_STATIONS);
    const kept = state.saveHullFile(f.name, f.bytes);
    resetLoading();
    const notes = [f.note, kept ? null : `${f.name} is too large to keep in this browser: after a reload, choose it again.`].filter(Boolean);
    if (notes.length) showNotice(notes);
    setStatus(`${f.name} loaded: computing its hydrostatics…`);
    onChange();
  } catch (e) {
    const { text } = explain(message(e));
    setMsg('hull', text, message(e));
    setStatus(`Hull file not loaded: ${text}`, 'error');
  }
}

// ---------------------------------------------------------------- layout

/**
 * On a desktop the form is a column of its own that scrolls; keep its bottom (the run bar)
 * inside the window whatever the page's scroll, so that Run is always in view.
 */
function fitForm() {
  const form = $('form');
  if (!window.matchMedia('(min-width: 701px)').matches) { form.style.maxHeight = ''; return; }
  const top = Math.max(form.getBoundingClientRect().top, 8);
  form.style.maxHeight = `${Math.max(300, window.innerHeight - top - 8)}px`;
}

function watchLayout() {
  let queued = false;
  const later = () => {
    if (queued) return;
    queued = true;
    requestAnimationFrame(() => { queued = false; fitForm(); });
  };
  window.addEventListener('scroll', later, { passive: true });
  window.addEventListener('resize', later);
  fitForm();
}

// ---------------------------------------------------------------- wiring

function wire() {
  const form = $('form');
  form.addEventListener('submit', (e) => { e.preventDefault(); runSimulate(); });
  form.addEventListener('input', (e) => {
    const t = e.target;
    if (LOADING_INPUTS.includes(t.id)) markAuto(t.id, t.value.trim() === '');
    if (t.id === 'speed-ms') {
      session.ui.speedBy = 'ms';
      const v = parseNumber(t.value);
      if (Number.isFinite(v)) $('speed-kn').value = fmtIn(Number((v / KNOT).toFixed(3)));
    } else if (t.id === 'speed-kn') {
      session.ui.speedBy = 'kn';
      const v = parseNumber(t.value);
      if (Number.isFinite(v)) $('speed-ms').value = fmtIn(Number((v * KNOT).toFixed(4)));
    }
    // Typing another heading chooses it.
    if (t.id === 'heading-other') document.querySelector('input[name="heading"][value="other"]').checked = true;
    if (t.type !== 'radio' && t.type !== 'checkbox' && t.tagName !== 'SELECT') onChange(t.id);
  });
  form.addEventListener('change', (e) => {
    const t = e.target;
    if (t.id === 'hull') {
      resetLoading();
      if (t.value !== FILE_OPTION) setMsg('hull', '');
      forgetHullFields(session.base, t.value);
      if (t.value === DIMENSIONS) seedDimensions(session.statics);
    }
    if (t.id === 'wave-by') convertWaveValue(t.value);
    if (t.id === 'height-by') convertHeight(t.value);
    if (t.id === 'moment-by') {
      convertMoment(t.value);
      // The gust is the wind's: another cause goes back to a step.
      const gust = document.querySelector('input[name="shape"][value="gust"]');
      if (t.value !== 'wind' && gust.checked) document.querySelector('input[name="shape"][value="step"]').checked = true;
    }
    if (t.name === 'load-by' && t.value === 'draft' && !$('draft').value && session.statics) setVal('draft', Number(session.statics.hydro.draft_m.toFixed(3)));
    if (t.type === 'radio' || t.type === 'checkbox' || t.tagName === 'SELECT') onChange(t.type === 'radio' ? t.name : t.id);
    if (t.id === 'hydro' && t.value !== 'none') probeHydro();
  });
  $('loading-reset').addEventListener('click', () => { resetLoading(); onChange(); });
  $('run-sweep').addEventListener('click', runSweep);
  // "Run again" on every out-of-date result and chart.
  for (const b of document.querySelectorAll('button.rerun')) b.addEventListener('click', runSimulate);
  $('rerun-sweep').addEventListener('click', runSweep);
  $('cancel').addEventListener('click', cancel);
  $('clear-runs').addEventListener('click', () => {
    session.runs = []; state.saveRuns(session.runs); session.lastSweep = null; $('sweep-summary').hidden = true; drawRuns();
    saveState(readForm());
  });
  $('dl-csv').addEventListener('click', downloadSeriesCsv);
  $('dl-sweep-csv').addEventListener('click', downloadSweepCsv);
  $('dl-json').addEventListener('click', downloadJson);
  $('copy-link').addEventListener('click', copyLink);
  for (const b of document.querySelectorAll('button.png')) {
    b.addEventListener('click', () => charts.downloadPng(b.dataset.canvas, b.dataset.name, captionOf(b.dataset.canvas)));
  }

  wireHullFiles();
  window.addEventListener('hashchange', onHashChange);
  charts.watchResize(document.querySelector('.outputs'));
  keepMessagesInView();
  $('criteria-more').addEventListener('toggle', redrawCriteriaGz);
  window.addEventListener('resize', redrawCriteriaGz);
  watchLayout();
}

/** A hull file chosen or dropped on the ship's fieldset (a drop elsewhere does nothing). */
function wireHullFiles() {
  const input = $('hull-file');
  $('choose-file').addEventListener('click', () => input.click());
  input.addEventListener('change', () => { takeFile(input.files[0]); input.value = ''; });
  const drop = $('drop');
  const ship = $('fs-ship');
  ship.addEventListener('dragover', (e) => { e.preventDefault(); drop.classList.add('over'); });
  ship.addEventListener('dragleave', (e) => { if (!ship.contains(e.relatedTarget)) drop.classList.remove('over'); });
  ship.addEventListener('drop', (e) => { e.preventDefault(); drop.classList.remove('over'); takeFile(e.dataTransfer?.files?.[0]); });
  // A file dropped elsewhere must not navigate away from the page.
  window.addEventListener('dragover', (e) => e.preventDefault());
  window.addEventListener('drop', (e) => e.preventDefault());
}

/** A link pasted into the address bar (or the history) loads its case. */
function onHashChange() {
  const f = readForm();
  if (location.hash === state.encode(linkScenario(f), f.ui, session.runs)) return;
  const r = restore();
  showNotice([...r.notes, ...writeForm(r.scenario, r.ui, { onHullFile: setHullFile })]);
  showOptions();
  if (r.runs) { session.runs = r.runs; state.saveRuns(session.runs); drawRuns(); }
  onChange();
}

// ---------------------------------------------------------------- help

/** Fill the glossary of the help layer; a “?” link opens the help on its term. */
function setupHelp() {
  const dl = $('glossary');
  for (const [term, text, model] of TERMS) {
    const div = document.createElement('div');
    div.id = termId(term);
    const dt = document.createElement('dt'); dt.textContent = term;
    const dd = document.createElement('dd'); dd.textContent = `${text} `;
    if (model) {
      const a = document.createElement('a');
      a.href = `model.html#${model}`;
      a.textContent = 'More in the model';
      dd.append(a);
    }
    div.append(dt, dd);
    dl.append(div);
  }
  // The form's labels that name a term get their "?" too (panel density, KG, kxx, α, …).
  for (const label of document.querySelectorAll('.inputs .field > label:not([for^="sweep-"])')) {
    const g = lookup(label.textContent.trim());
    if (!g) continue;
    label.title = g.text;
    const a = document.createElement('a');
    a.className = 'term';
    a.href = `#${g.id}`;
    a.setAttribute('aria-label', `${g.term}: what it means`);
    label.append(a);
  }
  // “What this means” links of the page's text name their term (data-term): they get the
  // term's entry as their target here (the page's HTML links no fragment of its own).
  for (const a of document.querySelectorAll('a[data-term]')) {
    const g = lookup(a.dataset.term);
    if (g) { a.href = `#${g.id}`; a.title = g.text; }
  }
  // A link to a term (#g-…) opens its entry in place: a panel just under the field (after
  // its message, which it never covers) or under the result it explains, with a way back;
  // the link itself never enters the URL (which holds the case).
  document.addEventListener('click', (e) => {
    const a = e.target.closest?.('a[href^="#g-"]');
    if (!a || a.closest('#term-pop')) return;
    e.preventDefault();
    openTerm(a);
  });
  document.addEventListener('keydown', (e) => { if (e.key === 'Escape' && $('term-pop')) closeTerm(); });
}

/** The link whose term panel is open (focus goes back to it). */
let termFrom = null;

/** Open the glossary entry of link `a` in a panel beside what it explains. */
function openTerm(a) {
  const id = a.getAttribute('href').slice(1);
  const g = TERMS.find(([term]) => termId(term) === id);
  const reopen = $('term-pop')?.dataset.term === id && termFrom === a;
  closeTerm({ focus: false });
  if (!g || reopen) return;
  const [term, text, model] = g;
  const pop = document.createElement('aside');
  pop.id = 'term-pop';
  pop.className = 'term-pop';
  pop.dataset.term = id;
  pop.setAttribute('role', 'note');
  pop.setAttribute('aria-label', `${term}: what it means`);
  const h = document.createElement('strong'); h.textContent = term;
  const p = document.createElement('p'); p.textContent = text;
  const links = document.createElement('p');
  links.className = 'term-links';
  if (model) {
    const m = document.createElement('a'); m.href = `model.html#${model}`; m.textContent = 'More in the model';
    links.append(m, ' · ');
  }
  const all = document.createElement('a');
  all.href = `#${id}`; all.textContent = 'All terms';
  all.addEventListener('click', (e) => {
    e.preventDefault();
    closeTerm({ focus: false });
    $('help').open = true;
    const entry = document.getElementById(id);
    entry?.scrollIntoView({ block: 'center' });
    entry?.classList.add('flash');
    setTimeout(() => entry?.classList.remove('flash'), 1500);
  });
  links.append(all);
  const close = document.createElement('button');
  close.type = 'button'; close.className = 'small'; close.textContent = 'Back';
  close.setAttribute('aria-label', `Close “${term}” and go back`);
  close.addEventListener('click', () => closeTerm());
  pop.append(h, p, links, close);
  // In the flow of the page, never over anything: at the end of a form field (under its
  // message), else after the table, list or paragraph the link sits in.
  const field = a.closest('.field');
  if (field) field.append(pop);
  else (a.closest('.table-wrap, table, dl, li, p, figure, section') ?? a.parentElement).after(pop);
  termFrom = a;
  a.setAttribute('aria-expanded', 'true');
  pop.scrollIntoView({ block: 'nearest' });
  close.focus({ preventScroll: true });
}

function closeTerm({ focus = true } = {}) {
  $('term-pop')?.remove();
  if (termFrom) {
    termFrom.setAttribute('aria-expanded', 'false');
    if (focus) termFrom.focus({ preventScroll: false });
  }
  if (!focus) return;
  termFrom = null;
}

/**
 * On a phone the run bar sticks to the bottom of the window: a field's message must not end
 * under it. Keep the field being typed in (its message included) above the bar.
 */
function keepMessagesInView() {
  const bar = $('run-bar');
  const lift = () => {
    const field = document.activeElement?.closest?.('.inputs .field');
    if (!field) return;
    const r = field.getBoundingClientRect();
    const top = bar.getBoundingClientRect().top;
    if (r.bottom <= top - 4 || field.contains(bar) || r.height > top) return;
    field.style.scrollMarginBottom = `${window.innerHeight - top + 8}px`;
    field.scrollIntoView({ block: 'nearest' });
  };
  for (const ev of ['focusin', 'input']) $('form').addEventListener(ev, () => requestAnimationFrame(lift));
  // A message that appears later (the core's answer) lifts its field too.
  new MutationObserver(() => requestAnimationFrame(lift)).observe($('form'), { subtree: true, childList: true, characterData: true });
}

// ---------------------------------------------------------------- start-up

async function main() {
  // Framed by another site: the page hides itself (frame-guard.js) and computes nothing.
  if (document.documentElement.dataset.framed) return;
  // The workers of the statics and the first run start now and load their scripts while the
  // module compiles; each gets the compiled module when it is there (engine.js).
  const compiled = compileCore();
  warmUp(compiled);
  session.module = await compiled;
  performance.mark('hw:module-compiled');
  await init({ module_or_path: session.module });
  performance.mark('hw:module-ready');
  session.hw = hw;
  session.schema = buildSchema(hw.schema().fields);
  setSchemaFields(session.schema.byPath);
  session.options = hw.optionDefaults();
  session.limits = hw.limits();
  setCommandSeas(hw.commandSeas());
  session.defaultUi = defaultUi(session.options);
  session.ui = structuredClone(session.defaultUi);
  // The page starts in the core's default wave (the paper's ω, steepness 1/50, head sea).
  session.pageDefault = { ...structuredClone(session.schema.defaults), wave: structuredClone(session.schema.waveDefaults) };
  buildOfficerFields();
  buildSeaFields();
  wire();
  $('version').textContent = hw.version();
  const hull = $('hull');
  for (const name of hw.builtinHulls()) {
    const o = document.createElement('option');
    o.value = name;
    o.textContent = HULL_LABELS[name] || name;
    hull.append(o);
  }
  const r = restore();
  const notes = [...r.notes, ...writeForm(r.scenario, r.ui, { onHullFile: setHullFile })];
  if (notes.length) showNotice(notes);
  setupWeatherTimeDomain();
  setupProbability({
    module: session.module,
    currentCase: () => { const f = currentCase(); f.errors = f.errors.filter(([id]) => !id.startsWith('sweep-')); return f; },
  });
  // The link's sweep runs when it has some, else the ones kept in this browser.
  session.runs = r.runs ?? state.loadRuns();
  if (r.runs) state.saveRuns(session.runs);
  setStatus('Computing the hydrostatics…', 'busy');
  // The form's case goes to the workers first, the rest of the page is set up while they
  // compute: the statics and the first run side by side, so the charts say something as soon
  // as they can; a moment in kN·m needs the statics' displacement first. A long case (a
  // crafted link) waits for the visitor's yes (runs.js autoRun).
  onChange(null, { now: true });
  if (currentCase().provisional) session.autoRun = true;
  else autoRun();
  // The rest in short tasks, so that an answer of a worker is shown between them rather than
  // after all of them (on a slow phone this set-up takes about a second).
  const steps = [
    setupHelp,
    setupGuided,
    () => setupAnalyses({
      module: session.module, fmt, numberBox, applyDamping, limits: session.limits,
      currentCase: () => { const f = currentCase(); f.errors = f.errors.filter(([id]) => !id.startsWith('sweep-')); return f; },
    }),
    drawRuns,
    () => { if (!session.sim) drawSimCharts(); },
    () => { if (!session.statics && !session.staticsVoid) charts.draw('chart-gz', null, EMPTY.gz); },
  ];
  for (const step of steps) {
    await new Promise((resolve) => { setTimeout(resolve, 0); });
    step();
  }
  performance.mark('hw:page-set-up');
}

main().catch((e) => {
  setStatus(`The calculator could not start: ${message(e)}`, 'error');
});
