// A module worker running the heelwave core. The page posts the compiled WebAssembly.Module
// ({type: 'init', module}) and jobs ({type: 'job', id, kind, ...}); the worker posts
// progress and one result or error per job. The worker may start before the module is
// compiled (the page makes its workers first thing): jobs and hull files that arrive before
// the module wait for it. A hull file arrives once as bytes ({type: 'hull', name, bytes})
// and is kept in the core's memory (registerHullFile): jobs name it in their scenario's
// `hull`. Nothing here touches the network. Each answer carries its job's span on the
// clock shared with the page (`span`: [start, end], ms since the epoch of
// performance.timeOrigin), and the worker says when its script has loaded ({type: 'loaded',
// t}) and when its core is ready ({type: 'ready', span}), for the page's timing marks
// (engine.js).
// The core comes as two modules of the same Rust code (scripts/build-wasm.sh): the first
// (pkg/first/, posted at once) runs the jobs of the page's first answer; a job of EXTRAS
// asks the page for the whole module ({type: 'need-extras'}; it answers {type:
// 'init-extras', module}), whose glue this worker then imports, and runs there, after every
// hull file is stored in it too.
import init, * as first from './pkg/first/heelwave.js';

/** Now, on a clock every thread of the page shares (ms). */
const clock = () => performance.timeOrigin + performance.now();

// The script and the glue are loaded and evaluated: the page measures the worker's start.
self.postMessage({ type: 'loaded', t: clock() });

let gotModule;
/** The core instantiated (after the 'init' message), then every hull file stored, in order. */
let ready = new Promise((resolve) => { gotModule = resolve; }).then(async (module) => {
  const start = clock();
  try {
    await init({ module_or_path: module });
  } catch (e) {
    self.postMessage({ type: 'init-error', message: message(e) });
    throw e;
  }
  self.postMessage({ type: 'ready', span: [start, clock()] });
});

/** Hull files for the whole module (the latest two, as registerHullFile keeps), until stored. */
let pendingHulls = [];
let gotExtras;
let askedExtras = false;
/** The whole module instantiated (after 'init-extras'). */
const extrasReady = new Promise((resolve) => { gotExtras = resolve; }).then(async (module) => {
  const glue = await import('./pkg/heelwave.js');
  await glue.default({ module_or_path: module });
  return glue;
});

/** The jobs that need the whole module: the first one leaves their exports out. */
const EXTRAS = new Set([
  'criteria', 'criteriaTimeDomain', 'meshComparison', 'probability', 'probabilityMerge',
  'rollStats', 'gmWave', 'spectrum', 'mathieu', 'decayFit',
]);

/** The module for a job: the first, or (asked for once) the whole one with the hull files. */
async function coreFor(kind) {
  await ready;
  if (!EXTRAS.has(kind)) return first;
  if (!askedExtras) {
    askedExtras = true;
    self.postMessage({ type: 'need-extras' });
  }
  const hw = await extrasReady;
  for (const h of pendingHulls.splice(0)) hw.registerHullFile(h.name, h.bytes);
  return hw;
}

function message(e) {
  return e && e.message ? e.message : String(e);
}

/** What the form needs after every change: hydrostatics, the hull, the GZ curve, the lever. */
function statics(hw, scenario, gz) {
  const hydro = hw.hydrostatics(scenario);
  const outline = hw.hullOutline(scenario);
  const out = { hydro, outline, heeling: null, gz: null, heelingError: null, gzError: null };
  try { out.heeling = hw.heeling(scenario); } catch (e) { out.heelingError = message(e); }
  try { out.gz = hw.gz(scenario, gz ?? null); } catch (e) { out.gzError = message(e); }
  return out;
}

const jobs = {
  statics: (m, hw) => statics(hw, m.scenario, m.gz),
  simulate: (m, hw) => hw.simulate(m.scenario),
  // The case the page opened with: simulated at once unless the core's estimate says it is
  // long (over `askAboveS` s in this page), then only the estimate comes back for
  // the page to ask (runs.js autoRun). One job, so that no round trip through a busy page
  // thread sits between the estimate and the run.
  autoSimulate: (m, hw) => {
    let estimate = null;
    try {
      estimate = hw.estimateCost('simulate', m.scenario, null);
    } catch (e) {
      // A case the core refuses: the run says why, by the field.
    }
    // runs.js askText: asked when the estimate in this page's time is over askAboveS.
    if (estimate && estimate.within_limit && estimate.seconds * m.wasmSlower > m.askAboveS) return { estimate, simulation: null };
    const t0 = performance.now();
    const simulation = hw.simulate(m.scenario);
    // The run's own computing time in this worker: the page's measure of its pace against
    // the core's estimate (runs.js, probability.js).
    return { estimate, simulation, seconds: (performance.now() - t0) / 1000 };
  },
  // The stability rules' verdicts on the loading (officer-ui.js's criteria card).
  criteria: (m, hw) => hw.criteria(m.scenario, { time_domain: false }),
  // The weather criterion's gust in the time domain (weather-td.js).
  criteriaTimeDomain: (m, hw) => hw.criteria(m.scenario, { time_domain: true }),
  // An imported mesh against its time-domain mesh at the same loading (runs.js compareMeshes).
  meshComparison: (m, hw) => hw.meshComparison(m.scenario),
  // What a command would cost, without running it (asked before a case the visitor did not start).
  estimate: (m, hw) => hw.estimateCost(m.command, m.scenario, m.options ?? null),
  // Checks that the scenario's hydrodynamics can be built (the start-up, no response runs).
  // The sea is left out: the sweep refuses a sea state, and the coefficients do not depend on it.
  probe: (m, hw) => { hw.sweepPositions({ ...m.scenario, sea_state: null }, [], false); return true; },
  sweepPositions: (m, hw) => hw.sweepPositions(m.scenario, m.positions, m.full,
    (done, total) => self.postMessage({ type: 'progress', id: m.id, done, total })),
  // The statistics of a sea state (probability.js): a share of a probability run split over
  // the pool, the merge of the shares, the roll maxima without the moment.
  // Progress per onset, and while a realisation's record is simulated (before its onsets can
  // branch) the share of it done: `record` [realisation from 0, fraction].
  probability: (m, hw) => hw.probability(m.scenario, m.options,
    (done, total) => self.postMessage({ type: 'progress', id: m.id, done, total }),
    (k, fraction) => self.postMessage({ type: 'progress', id: m.id, record: [k, fraction] })),
  probabilityMerge: (m, hw) => hw.probabilityMerge(m.parts),
  rollStats: (m, hw) => hw.rollStats(m.scenario, m.options,
    (done, total) => self.postMessage({ type: 'progress', id: m.id, done, total })),
  // The paper's analyses (analyses.js).
  gmWave: (m, hw) => hw.gmWave(m.scenario, m.options),
  spectrum: (m, hw) => hw.spectrum(m.scenario),
  mathieu: (m, hw) => hw.mathieu(m.scenario),
  decayFit: (m, hw) => hw.decayFit(m.csv),
  // Throws what a trap throws, to exercise the page's restart of a trapped worker
  // (tests/e2e/page.test.mjs); computes nothing.
  trapForTest: () => { throw new WebAssembly.RuntimeError('unreachable executed (test job)'); },
};

self.onmessage = async (ev) => {
  const m = ev.data;
  if (m.type === 'init') {
    gotModule(m.module);
    return;
  }
  if (m.type === 'init-extras') {
    gotExtras(m.module);
    return;
  }
  if (m.type === 'hull') {
    // Queued behind the init like a job, so that the module is ready when it is stored.
    ready = ready.then(() => { first.registerHullFile(m.name, m.bytes); });
    pendingHulls = [...pendingHulls.filter((h) => h.name !== m.name), { name: m.name, bytes: m.bytes }].slice(-2);
    return;
  }
  if (m.type !== 'job') return;
  try {
    const run = jobs[m.kind];
    if (!run) throw new Error(`unknown job ${m.kind}`);
    const hw = await coreFor(m.kind);
    const start = clock();
    const result = run(m, hw);
    self.postMessage({ type: 'result', id: m.id, result, span: [start, clock()] });
  } catch (e) {
    // A WebAssembly trap (a Rust panic, running out of memory) leaves the module's memory in
    // an unknown state: the page replaces this worker (engine.js) before the next job.
    const fatal = e instanceof WebAssembly.RuntimeError;
    self.postMessage({ type: 'error', id: m.id, message: message(e), fatal });
  }
};
