// The irregular sea of the page (issue 16): the `sea_state` fields in the form's words, the
// explicit components as lines of text, the caption of a sea, and the probability options
// the page keeps with the case. Units, ranges and defaults are the core's schema's
// (session.schema); this module only names the fields and reads or writes the text of the
// components. Pure functions, no DOM: unit-tested in Node (tests/js/sea.test.mjs).
import { inRange, rangeText } from './schema.js';
import { headingWords } from './units.js';

/** The form's label of each `sea_state` field it shows. */
export const SEA_LABELS = {
  'sea_state.spectrum': 'Spectrum',
  'sea_state.hs_m': 'Significant wave height Hs',
  'sea_state.tp_s': 'Peak period Tp',
  'sea_state.tz_s': 'Zero-upcrossing period Tz',
  'sea_state.gamma': 'Peak enhancement γ',
  'sea_state.sigma_a': 'Spectral width σa',
  'sea_state.sigma_b': 'Spectral width σb',
  'sea_state.component_count': 'Wave components',
  'sea_state.omega_min_rad_s': 'Lowest frequency',
  'sea_state.omega_max_rad_s': 'Highest frequency',
  'sea_state.seed': 'Seed of the random phases',
  'sea_state.components': 'Explicit components',
};

export const SEA_HINTS = {
  'sea_state.sigma_a': 'below the peak',
  'sea_state.sigma_b': 'above the peak',
  'sea_state.omega_min_rad_s': 'blank: from the spectrum',
  'sea_state.omega_max_rad_s': 'blank: from the spectrum',
  'sea_state.seed': 'same seed, same sea',
};

/** The spectrum choices in words. */
export const SPECTRUM_LABELS = {
  jonswap: 'JONSWAP (fetch-limited, peaked)',
  ittc: 'ITTC / Bretschneider (fully developed)',
  components: 'explicit wave components',
};

/** The fields shown for each spectrum (the period is one box: Tp or Tz, `sea-period`). */
export const SHOWN = {
  jonswap: ['sea_state.hs_m', 'sea_state.gamma', 'sea_state.component_count', 'sea_state.seed', 'sea_state.sigma_a', 'sea_state.sigma_b', 'sea_state.omega_min_rad_s', 'sea_state.omega_max_rad_s'],
  ittc: ['sea_state.hs_m', 'sea_state.component_count', 'sea_state.seed', 'sea_state.omega_min_rad_s', 'sea_state.omega_max_rad_s'],
  components: [],
};

/** Every number field of `sea_state` the form makes (in the order shown). */
export const SEA_NUMBERS = ['sea_state.hs_m', 'sea_state.gamma', 'sea_state.component_count', 'sea_state.seed'];
/** The ones under “More about the sea”. */
export const SEA_MORE = ['sea_state.sigma_a', 'sea_state.sigma_b', 'sea_state.omega_min_rad_s', 'sea_state.omega_max_rad_s'];

/** Fields of one explicit component, in the order of a line of text. */
const COLUMNS = ['amplitude_m', 'omega_rad_s', 'phase_deg'];

/**
 * Read the explicit components from text, one a line: amplitude (m), ω (rad/s) and, if
 * given, the phase (deg), separated by commas, semicolons, tabs or spaces; `#` starts a
 * comment. `items` are the core's fields of an entry (schema `sea_state.components` items).
 * Returns {components, errors[]} with each error naming its line.
 */
export function parseComponents(text, items) {
  const spec = new Map(items.map((it) => [it.path, it]));
  const components = [];
  const errors = [];
  String(text ?? '').split(/\r?\n/).forEach((raw, i) => {
    const line = raw.replace(/#.*/, '').trim();
    if (!line) return;
    const cells = line.split(/[\s,;]+/).filter(Boolean);
    if (cells.length < 2 || cells.length > 3) {
      errors.push(`line ${i + 1}: give the amplitude (m), ω (rad/s) and, if you like, the phase (deg)`);
      return;
    }
    const c = {};
    for (let k = 0; k < COLUMNS.length; k++) {
      const name = COLUMNS[k];
      const f = spec.get(name);
      if (k >= cells.length) { c[name] = f?.default ?? 0; continue; }
      const v = Number(cells[k]);
      if (!Number.isFinite(v)) { errors.push(`line ${i + 1}: “${cells[k].slice(0, 20)}” is not a number`); return; }
      if (f && !inRange(f, v)) { errors.push(`line ${i + 1}: the ${f.description.replace(/ of an explicit component$/, '')} must be ${rangeText(f)}`); return; }
      c[name] = v;
    }
    components.push(c);
  });
  return { components, errors };
}

/** The components as the text `parseComponents` reads. */
export function componentsText(list) {
  return (list ?? []).map((c) => [c.amplitude_m, c.omega_rad_s, c.phase_deg ?? 0].map((v) => String(Number(Number(v).toPrecision(10)))).join(', ')).join('\n');
}

/** The sea in a few words, for the caption of a chart: “JONSWAP Hs 4 m Tp 10 s γ 3.3, seed 1, head sea”. */
export function seaCaption(sea, fmt) {
  const heading = headingWords(sea.heading_deg);
  if (sea.spectrum === 'components') {
    const n = sea.components?.length ?? 0;
    return `${heading} of ${n} explicit component${n === 1 ? '' : 's'}`;
  }
  const name = sea.spectrum === 'ittc' ? 'ITTC' : 'JONSWAP';
  const period = sea.tp_s != null ? `Tp ${fmt(sea.tp_s, 1)} s` : `Tz ${fmt(sea.tz_s, 1)} s`;
  const gamma = sea.spectrum === 'jonswap' ? ` γ ${fmt(sea.gamma, 1)}` : '';
  return `${heading} ${name} Hs ${fmt(sea.hs_m, 2)} m ${period}${gamma}, ${sea.component_count} components, seed ${sea.seed}`;
}

/**
 * The ranges of the probability options (onsets a realisation, realisations, record length
 * in s, confidence), as the core's `probability` checks them (src/requests.rs): the page
 * says what is wrong by the box before it sends a run; the core checks them again. The
 * options' defaults are the core's (`optionDefaults().probability`).
 */
export const PROBABILITY_RANGES = {
  onsets: [1, 10000], seeds: [1, 1000], record_s: [10, 36000], confidence: [0.5, 0.999],
};
/** The roll statistics' options' ranges (`optionDefaults().roll_stats` their defaults). */
export const ROLL_STATS_RANGES = { seeds: [1, 1000], record_s: [10, 36000] };

/**
 * Check the probability options typed ({name: value}); returns [name, message] for each
 * that is out of the core's range (whole numbers for counts).
 */
export function checkOptions(o, ranges = PROBABILITY_RANGES) {
  const bad = [];
  for (const [k, [lo, hi]] of Object.entries(ranges)) {
    if (!(k in o)) continue;
    const v = o[k];
    const whole = k === 'onsets' || k === 'seeds';
    if (typeof v !== 'number' || !Number.isFinite(v) || v < lo || v > hi || (whole && !Number.isInteger(v))) {
      bad.push([k, `must be ${whole ? 'a whole number ' : ''}at least ${lo.toLocaleString('en-GB')} and at most ${hi.toLocaleString('en-GB')}`]);
    }
  }
  return bad;
}

/**
 * The time left of a probability run (s) from what it has measured so far, or null before it
 * can tell: `t` s elapsed, `records` of the `seeds` realisations' records simulated (the
 * slowest worker's), `done` of `total` onsets. A record takes the time the first one took
 * (or, during the first, the elapsed time over its share done); an onset the time left over
 * from the records over the onsets done. Measured once the first record is a tenth done, and
 * for the onsets once a few are done; until then the onsets are counted at the core's
 * estimate (`seconds`, the whole run) less the records measured.
 */
export function timeLeft({ t, records, seeds, done, total, firstRecordS, seconds }) {
  const tr = firstRecordS ?? (records >= 0.1 ? t / records : null);
  if (tr == null) return null;
  const inRecords = tr * records;
  const perOnset = done >= 3 ? Math.max(0, t - inRecords) / done
    : Math.max(0, seconds - tr * seeds) / Math.max(1, total);
  return (seeds - records) * tr + (total - done) * perOnset;
}
