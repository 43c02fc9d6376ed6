// What the page knows at a moment, in one place: the loaded core and its schema, the case
// the form started from, the last statics and results, the kept sweep runs. Each page module
// (form, runs, results, downloads) reads and writes these fields; app.js fills the first ones
// at start-up. Nothing else in the page keeps state at module level, apart from the workers
// (runs.js) and the core's kept messages (messages.js).

export const session = {
  /** The core's namespace (wasm-bindgen glue), instantiated on this thread for the charts. */
  hw: null,
  /** The compiled WebAssembly.Module the workers instantiate. */
  module: null,
  /** buildSchema(hw.schema().fields): byPath, tree, defaults, waveDefaults. */
  schema: null,
  /** hw.optionDefaults(): the commands' option defaults (sweep from/to/step, …). */
  options: null,
  /** hw.limits(): the core's input caps (decay CSV, hull files). */
  limits: null,
  /** The scenario the page starts from: the core's defaults, in the core's default wave. */
  pageDefault: null,
  /** The page's choices it starts from (DEFAULT_UI of form.js, with the core's sweep). */
  defaultUi: null,
  /** The scenario the form shows, with the fields it does not show (water, solver, …). */
  base: null,
  /** The page's choices of the form (units, sweep, hull file name). */
  ui: null,
  /** {name, bytes} of the hull file chosen or dropped, or null. */
  loadedFile: null,
  /** Last {hydro, outline, heeling, gz, …} of the current inputs. */
  statics: null,
  /** The scenario the statics are of. */
  staticsCase: null,
  /** Why the form has no statics (a field refused), or null: the cards say it. */
  staticsVoid: null,
  /** Last simulate() result, the form ({scenario, ui}) it was run for, and its statics
   * (null when they were not of that case: the current ones are drawn then). */
  sim: null,
  simCase: null,
  simStatics: null,
  /** Last criteria() result of the form's loading, and the scenario it is of. */
  criteria: null,
  criteriaCase: null,
  /** Kept sweep runs: {name, crest_position[], dynamic_angle_deg[], …}. */
  runs: [],
  /** The last probability shown ({scenario, options, result, …}) and roll statistics. */
  probability: null,
  rollStats: null,
  /** The last sweep with its case, for the summary. */
  lastSweep: null,
  /** This machine's computing time over the core's estimate, from the last run measured (runs.js pace). */
  pace: null,
  /** 'simulate' or 'sweep' while one runs, else null. */
  busy: null,
  /** Runs started so far (the statics only say "Ready" when none began meanwhile). */
  runsStarted: 0,
  /** Run the case once when the page has loaded it. */
  autoRun: false,
  /** The page asks whether to run a long case it opened with (runs.js autoRun). */
  asking: false,
};
