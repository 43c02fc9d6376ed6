// What the page lets you take away: the time series, the sweeps, the probability and the
// roll statistics as CSV, everything as JSON; and the one `saveBlob` of the page (the charts'
// PNGs too). A CSV opened in a spreadsheet must never run a formula from a text cell (a run name
// comes from the user): a text cell starting with = + - @, a tab or a carriage return gets a
// leading apostrophe (OWASP's advice for CSV injection); numbers stay plain numbers.
// The text builders are pure (tests/js/downloads.test.mjs); `save*` hand a Blob to the browser.

/** One CSV cell: numbers as they are, text quoted and defused, null/undefined empty. */
export function csvCell(v) {
  if (v === null || v === undefined) return '';
  if (typeof v === 'number') return Number.isFinite(v) ? String(v) : '';
  if (typeof v === 'boolean') return String(v);
  let t = String(v);
  if (/^[=+\-@\t\r]/.test(t)) t = `'${t}`;
  return `"${t.replace(/"/g, '""')}"`;
}

/** CSV text: the header (column names, written as they are) and the rows of cells. */
export function csvText(header, rows) {
  return `${[header.join(','), ...rows.map((r) => r.map(csvCell).join(','))].join('\n')}\n`;
}

/** The CSV of a `simulate()` result's series: one column per series, one row per sample. */
export function seriesCsv(sim) {
  const s = sim.series;
  const cols = Object.keys(s);
  const rows = [];
  for (let i = 0; i < s.t_s.length; i++) rows.push(cols.map((c) => s[c][i]));
  return csvText(cols, rows);
}

/** The CSV of the kept sweep runs: one row per run and crest position. */
export function sweepCsv(runs) {
  const header = ['run', 'crest_position', 'dynamic_angle_deg', 'max_roll_deg', 'capsized', 't_moment_s', 'energy_balance_dynamic_angle_deg'];
  const rows = [];
  for (const r of runs) {
    r.crest_position.forEach((c, i) => rows.push([r.name, c, r.dynamic_angle_deg[i], r.max_roll_deg?.[i],
      r.capsized[i], r.t_moment_s?.[i], r.energy_balance_dynamic_angle_deg]));
  }
  return csvText(header, rows);
}

/**
 * The CSV of a probability result (the core's `probability`), in three sections one after
 * the other, each with its header: the samples (one row an onset), the exceedance table
 * (each threshold with its interval) and the convergence (each threshold's estimate after
 * the first n samples). `scenario` is the case that made it (its JSON in the first line).
 */
export function probabilityCsv(r, scenario, options) {
  const head = csvText(['heelwave', 'scenario', 'options'], [['probability', JSON.stringify(scenario), JSON.stringify(options)]]);
  const samples = csvText(['sample', 'seed', 'onset_index', 't_moment_s', 'roll_at_onset_deg', 'dynamic_angle_deg', 'capsized', 'without_peak'],
    r.dynamic_angle_deg.map((a, i) => [i + 1, r.seed[i], r.onset_index[i], r.t_moment_s[i], r.roll_at_onset_deg[i], a, r.capsized[i], r.without_peak[i]]));
  const exceed = csvText(['threshold', 'threshold_deg', 'exceed', 'n', 'probability', 'lower', 'upper', 'confidence'],
    r.exceedance.map((e) => [e.name, e.threshold_deg, e.exceed, e.n, e.probability, e.lower, e.upper, e.confidence]));
  const conv = csvText(['threshold', 'threshold_deg', 'n', 'probability', 'lower', 'upper'],
    r.convergence.flatMap((c) => c.n.map((n, i) => [c.name, c.threshold_deg, n, c.probability[i], c.lower[i], c.upper[i]])));
  return `${head}\n${samples}\n${exceed}\n${conv}`;
}

/**
 * The CSV of a roll-statistics result (the core's `roll-stats`): the fits (Rayleigh and
 * Weibull: shape, scale, the most probable largest roll in an hour), then the roll maxima.
 */
export function rollStatsCsv(r, scenario, options) {
  const head = csvText(['heelwave', 'scenario', 'options'], [['roll statistics', JSON.stringify(scenario), JSON.stringify(options)]]);
  const fits = csvText(['fit', 'shape', 'scale_deg', 'largest_in_an_hour_deg'],
    [['rayleigh', r.rayleigh.shape, r.rayleigh.scale_deg, r.rayleigh.largest_in_an_hour_deg],
      ['weibull', r.weibull.shape, r.weibull.scale_deg, r.weibull.largest_in_an_hour_deg]]);
  const maxima = csvText(['maximum', 'roll_maximum_deg'], r.maxima_deg.map((m, i) => [i + 1, m]));
  return `${head}\n${fits}\n${maxima}`;
}

/** Save text as a file through the browser's download. */
export function saveText(text, type, filename) {
  saveBlob(new Blob([text], { type }), filename);
}

export function saveBlob(blob, filename) {
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = filename;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10000);
}
