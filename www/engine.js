// The page's workers. The WebAssembly modules are compiled once here and the compiled
// WebAssembly.Module is posted to every worker (www/worker.js), which instantiates it: no
// worker fetches or compiles anything. Two modules of the same core (scripts/build-wasm.sh):
// the first (pkg/first/: statics, simulate, sweeps, estimates), which every worker gets at
// once, and the whole one (pkg/: also the criteria, the analyses, the sea-state statistics),
// compiled on the first job that needs it (the worker asks: `need-extras`) and then posted
// to every worker that asks. No SharedArrayBuffer, no special headers. A worker
// can be made before the module is compiled (given the compile's promise): it loads its
// script meanwhile and gets the module when it is there.
// The first jobs of each worker leave User Timing marks and measures on the page's timeline
// (`hw:NAME KIND sent`; `hw:NAME init`, `hw:NAME KIND`, from the spans the worker reports),
// read by scripts/bench-page.mjs and the start-up test.
// A hull file crosses into each worker once, as bytes (`setHullFile`): the scenarios sent
// with every job name it, and the worker's core reads it from its own memory.

/** The hull file the workers hold ({name, bytes: Uint8Array}), and the workers alive. */
let hullFile = null;
const live = new Set();

/** Give every worker, now and later, this hull file (the bytes are copied once per worker). */
export function setHullFile(file) {
  hullFile = file;
  for (const e of live) e.sendHullFile();
}

/**
 * Compile the core once: streaming when the server sends application/wasm, else from bytes.
 * The compile boot.js started while the page parsed is taken when it succeeded.
 */
export async function compileCore() {
  const early = await globalThis.heelwaveBoot?.compiled;
  if (early) return early;
  return compileUrl(new URL('./pkg/first/heelwave_bg.wasm', import.meta.url));
}

let extras = null;
/**
 * The whole module (pkg/: every export of the core), compiled once, on first demand: for the
 * jobs and charts the first module leaves out.
 */
export function compileExtras() {
  // A failed compile (the network gone) is tried again on the next demand.
  extras ??= compileUrl(new URL('./pkg/heelwave_bg.wasm', import.meta.url)).catch((e) => { extras = null; throw e; });
  return extras;
}

async function compileUrl(url) {
  if (WebAssembly.compileStreaming) {
    try {
      return await WebAssembly.compileStreaming(fetch(url));
    } catch (e) {
      // Wrong MIME type from a plain server: fall back to compiling the bytes.
    }
  }
  const r = await fetch(url);
  if (!r.ok) throw new Error(`could not load ${url.pathname}: HTTP ${r.status}`);
  return WebAssembly.compile(await r.arrayBuffer());
}

/** Jobs per worker whose spans become performance measures (the start-up's, not a session's). */
const MEASURED_JOBS = 6;

/** A span [start, end] of a worker (epoch ms of the shared clock) as a measure on this page. */
function measure(name, span) {
  if (!span || !performance.measure) return;
  const [start, end] = span.map((t) => t - performance.timeOrigin);
  try { performance.measure(name, { start, end }); } catch (e) { /* an old browser: no timing marks */ }
}

export class Cancelled extends Error {
  constructor() { super('cancelled'); this.name = 'Cancelled'; }
}

/**
 * One worker running the core; call(kind, payload, onProgress) → Promise of the result.
 * `module`: the compiled core, or a promise of it; `name` names its timing measures.
 */
export class Engine {
  constructor(module, name = 'worker') {
    this.module = module;
    this.name = name;
    this.measured = 0;
    this.jobs = new Map();
    this.next = 1;
    this.dead = false;
    /** Workers replaced after a WebAssembly trap (see #receive). */
    this.restarts = 0;
    this.#start();
  }

  #start() {
    // One of the workers boot.js started while the page parsed, or a new one.
    const early = this.restarts === 0 ? globalThis.heelwaveBoot?.workers.shift() : null;
    this.made = early ? early.made : performance.timeOrigin + performance.now();
    this.worker = early ? early.worker : new Worker(new URL('./worker.js', import.meta.url), { type: 'module', name: 'heelwave core' });
    this.worker.onmessage = (ev) => this.#receive(ev.data);
    this.worker.onerror = (ev) => {
      ev.preventDefault();
      this.#failAll(new Error(`the worker failed: ${ev.message || 'could not start'}`));
    };
    if (early) {
      for (const m of early.messages) this.#receive(m);
      if (early.error) this.#failAll(new Error(`the worker failed: ${early.error}`));
    }
    this.worker.onmessageerror = () => this.#failAll(new Error('the worker sent an unreadable message'));
    const worker = this.worker;
    Promise.resolve(this.module).then(
      (module) => { if (this.worker === worker && !this.dead) worker.postMessage({ type: 'init', module }); },
      (e) => { if (this.worker === worker) this.#failAll(new Error(`the core could not be compiled: ${e?.message ?? e}`)); },
    );
    this.sentHull = null;
    live.add(this);
    this.sendHullFile();
  }

  /** Post the whole module to this worker (it asked: a job the first module cannot run). */
  #sendExtras() {
    const worker = this.worker;
    compileExtras().then(
      (module) => { if (this.worker === worker && !this.dead) worker.postMessage({ type: 'init-extras', module }); },
      (e) => { if (this.worker === worker) this.#failAll(new Error(`the core could not be compiled: ${e?.message ?? e}`)); },
    );
  }

  /** Post the current hull file to this worker unless it has it already. */
  sendHullFile() {
    if (this.dead || !hullFile || this.sentHull === hullFile) return;
    this.sentHull = hullFile;
    this.worker.postMessage({ type: 'hull', name: hullFile.name, bytes: hullFile.bytes });
  }

  get busy() { return this.jobs.size > 0; }

  call(kind, payload = {}, onProgress = null) {
    if (this.dead) return Promise.reject(new Cancelled());
    const id = this.next++;
    if (id <= MEASURED_JOBS) performance.mark?.(`hw:${this.name} ${kind} sent`);
    return new Promise((resolve, reject) => {
      this.jobs.set(id, { resolve, reject, onProgress, kind });
      this.worker.postMessage({ type: 'job', id, kind, ...payload });
    });
  }

  terminate() {
    if (this.dead) return;
    this.dead = true;
    live.delete(this);
    this.worker.terminate();
    this.#failAll(new Cancelled());
  }

  #receive(m) {
    if (m.type === 'init-error') { this.#failAll(new Error(`the core could not start in a worker: ${m.message}`)); return; }
    if (m.type === 'loaded') { measure(`hw:${this.name} script`, [this.made, m.t]); return; }
    if (m.type === 'ready') { measure(`hw:${this.name} init`, m.span); return; }
    if (m.type === 'need-extras') { this.#sendExtras(); return; }
    const job = this.jobs.get(m.id);
    if (!job) return;
    if (m.type === 'progress') { job.onProgress?.(m.done, m.total, m.record); return; }
    this.jobs.delete(m.id);
    if (this.measured < MEASURED_JOBS && m.span) { this.measured++; measure(`hw:${this.name} ${job.kind}`, m.span); }
    if (m.type === 'result') job.resolve(m.result);
    else {
      job.reject(new Error(m.message));
      // After a trap the worker's module memory cannot be trusted: jobs already queued
      // there fail with the same error, and a fresh worker takes the next ones.
      if (m.fatal && !this.dead) {
        this.worker.terminate();
        this.#failAll(new Error(`${m.message} (the core was restarted)`));
        this.restarts++;
        this.#start();
      }
    }
  }

  #failAll(err) {
    const jobs = [...this.jobs.values()];
    this.jobs.clear();
    for (const j of jobs) j.reject(err);
  }
}

/** Split positions over n workers, interleaved (each worker gets every n-th position). */
export function share(positions, n) {
  const parts = Array.from({ length: n }, () => ({ idx: [], pos: [] }));
  positions.forEach((p, i) => { parts[i % n].idx.push(i); parts[i % n].pos.push(p); });
  return parts.filter((p) => p.pos.length > 0);
}

/** Merge the per-worker sweepPositions results back in the order of the positions. */
export function merge(positions, parts, results) {
  const n = positions.length;
  const out = {
    crest_position: positions.slice(), dynamic_angle_deg: new Array(n).fill(null),
    max_roll_deg: new Array(n).fill(null), capsized: new Array(n).fill(false),
    t_moment_s: new Array(n).fill(null),
    energy_balance_dynamic_angle_deg: results[0]?.energy_balance_dynamic_angle_deg ?? null,
    lever_m: results[0]?.lever_m ?? null,
    stats: { rhs_evaluations: 0, accepted_steps: 0, rejected_steps: 0 },
  };
  parts.forEach((part, k) => {
    const r = results[k];
    part.idx.forEach((i, j) => {
      out.dynamic_angle_deg[i] = r.dynamic_angle_deg[j];
      out.max_roll_deg[i] = r.max_roll_deg[j];
      out.capsized[i] = r.capsized[j];
      out.t_moment_s[i] = r.t_moment_s[j];
    });
    if (r.stats) for (const key of Object.keys(out.stats)) out.stats[key] += r.stats[key] || 0;
  });
  return out;
}

/** A pool of up to 8 workers for sweeps; terminated on cancel and rebuilt next time. */
export class Pool {
  constructor(module) { this.module = module; this.engines = []; }

  size(wanted) {
    while (this.engines.length < wanted) this.engines.push(new Engine(this.module, `pool ${this.engines.length + 1}`));
    return this.engines.slice(0, wanted);
  }

  terminate() {
    for (const e of this.engines) e.terminate();
    this.engines = [];
  }

  /** Sweep the positions over min(hardwareConcurrency, 8, positions) workers. */
  async sweep(scenario, positions, full, onProgress) {
    const cores = Math.max(1, navigator.hardwareConcurrency || 2);
    const n = Math.max(1, Math.min(cores, 8, positions.length));
    const parts = share(positions, n);
    const engines = this.size(parts.length);
    const done = new Array(parts.length).fill(0);
    const results = await Promise.all(parts.map((part, k) => engines[k].call(
      'sweepPositions', { scenario, positions: part.pos, full },
      (d) => { done[k] = d; onProgress?.(done.reduce((a, b) => a + b, 0), positions.length); },
    )));
    return { result: merge(positions, parts, results), workers: parts.length };
  }

  /** Workers a probability of `options` runs on: min(hardwareConcurrency, 8, onsets). */
  static probabilityWorkers(options) {
    const cores = Math.max(1, navigator.hardwareConcurrency || 2);
    return Math.max(1, Math.min(cores, 8, options.onsets));
  }

  /**
   * The core's `probability` split over the pool: worker k of n runs every realisation and
   * the onsets k, k + n, … of each (options `part`), and the core merges the shares
   * (`probabilityMerge`) into the whole run's numbers, the same as one worker would give.
   * `onProgress(done, total, records)` counts the onsets of all the workers; `records` is
   * how much of the realisations' records the slowest worker has simulated (every worker
   * simulates every realisation before branching its onsets there: 1.5 is the first whole
   * and half the second), which moves while no onset can be done.
   */
  async probability(scenario, options, onProgress) {
    const n = Pool.probabilityWorkers(options);
    const engines = this.size(n);
    const total = options.onsets * options.seeds;
    const done = new Array(n).fill(0);
    const records = new Array(n).fill(0);
    const report = (k, d, record) => {
      if (record) records[k] = record[0] + record[1];
      else if (d !== undefined) done[k] = d;
      onProgress?.(done.reduce((a, b) => a + b, 0), total, Math.min(...records));
    };
    if (n === 1) {
      const result = await engines[0].call('probability', { scenario, options }, (d, _t, record) => report(0, d, record));
      return { result, workers: 1 };
    }
    const parts = await Promise.all(engines.map((e, k) => e.call(
      'probability', { scenario, options: { ...options, part: { index: k, count: n } } },
      (d, _t, record) => report(k, d, record),
    )));
    const result = await engines[0].call('probabilityMerge', { parts });
    return { result, workers: n };
  }
}
