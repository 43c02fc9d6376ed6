// A module worker running the heelwave core. The page posts the compiled WebAssembly.Module
// first ({type: 'init', module}), then jobs ({type: 'job', id, kind, ...}); the worker posts
// progress and one result or error per job. A hull file arrives once as bytes
// ({type: 'hull', name, bytes}) and is kept in the core's memory (registerHullFile): jobs
// name it in their scenario's `hull`. Nothing here touches the network.
import init, * as hw from './pkg/heelwave.js';

let ready = null;

function message(e) {
  return e && e.message ? e.message : String(e);
}

/** What the form needs after every change: hydrostatics, the hull, the GZ curve, the lever. */
function statics(scenario, gz) {
  const hydro = hw.hydrostatics(scenario);
  const outline = hw.hullOutline(scenario);
  const out = { hydro, outline, heeling: null, gz: null, heelingError: null, gzError: null };
  try { out.heeling = hw.heeling(scenario); } catch (e) { out.heelingError = message(e); }
  try { out.gz = hw.gz(scenario, gz ?? null); } catch (e) { out.gzError = message(e); }
  return out;
}

const jobs = {
  statics: (m) => statics(m.scenario, m.gz),
  simulate: (m) => hw.simulate(m.scenario),
  // The stability rules' verdicts on the loading (officer-ui.js's criteria card).
  criteria: (m) => hw.criteria(m.scenario, { time_domain: false }),
  // An imported mesh against its time-domain mesh at the same loading (runs.js compareMeshes).
  meshComparison: (m) => hw.meshComparison(m.scenario),
  // What a command would cost, without running it (asked before a case the visitor did not start).
  estimate: (m) => hw.estimateCost(m.command, m.scenario, m.options ?? null),
  // Checks that the scenario's hydrodynamics can be built (the start-up, no response runs).
  probe: (m) => { hw.sweepPositions(m.scenario, [], false); return true; },
  sweepPositions: (m) => hw.sweepPositions(m.scenario, m.positions, m.full,
    (done, total) => self.postMessage({ type: 'progress', id: m.id, done, total })),
  // The statistics of a sea state (probability.js): a share of a probability run split over
  // the pool, the merge of the shares, the roll maxima without the moment.
  probability: (m) => hw.probability(m.scenario, m.options,
    (done, total) => self.postMessage({ type: 'progress', id: m.id, done, total })),
  probabilityMerge: (m) => hw.probabilityMerge(m.parts),
  rollStats: (m) => hw.rollStats(m.scenario, m.options,
    (done, total) => self.postMessage({ type: 'progress', id: m.id, done, total })),
  // The paper's analyses (analyses.js).
  gmWave: (m) => hw.gmWave(m.scenario, m.options),
  spectrum: (m) => hw.spectrum(m.scenario),
  mathieu: (m) => hw.mathieu(m.scenario),
  decayFit: (m) => hw.decayFit(m.csv),
  // Throws what a trap throws, to exercise the page's restart of a trapped worker
  // (tests/e2e/page.test.mjs); computes nothing.
  trapForTest: () => { throw new WebAssembly.RuntimeError('unreachable executed (test job)'); },
};

self.onmessage = async (ev) => {
  const m = ev.data;
  if (m.type === 'init') {
    ready = init({ module_or_path: m.module }).catch((e) => {
      self.postMessage({ type: 'init-error', message: message(e) });
      throw e;
    });
    return;
  }
  if (m.type === 'hull') {
    // Queued behind the init like a job, so that the module is ready when it is stored.
    ready = ready.then(() => { hw.registerHullFile(m.name, m.bytes); });
    return;
  }
  if (m.type !== 'job') return;
  try {
    await ready;
    const run = jobs[m.kind];
    if (!run) throw new Error(`unknown job ${m.kind}`);
    self.postMessage({ type: 'result', id: m.id, result: run(m) });
  } catch (e) {
    // A WebAssembly trap (a Rust panic, running out of memory) leaves the module's memory in
    // an unknown state: the page replaces this worker (engine.js) before the next job.
    const fatal = e instanceof WebAssembly.RuntimeError;
    self.postMessage({ type: 'error', id: m.id, message: message(e), fatal });
  }
};
