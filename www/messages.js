// Messages: the status line, the notice box, and the message under each field. The core's
// errors name the scenario field they are about (``scenario field `loading.kg_m` = …``);
// `inputOf` maps that field to the form's input so the message lands next to it. Core
// messages are kept per input until the core has seen that input again (`coreErrors`).
// `inputOf` is pure (tests/js/messages.test.mjs); the rest writes to the page, only ever
// through textContent.

import { fieldId, LABELS } from './officer.js';
import { SEA_LABELS } from './sea.js';
import { rangeText } from './schema.js';

const $ = (id) => document.getElementById(id);

/** Scenario fields whose input is made from the schema (officer-ui.js): the id is fieldId(path). */
const MADE = /^(criteria\.|hull_spec\.|heeling\.cause\.|sea_state\.|loading\.free_surface_moment_t_m$|hull_lpp_m$|hull_ap_x_m$)/;

/** The form's input of each scenario field (and of the sweep options the core names). */
export const FIELD_INPUT = {
  hull: 'hull', mesh: 'mesh', mesh_stations: 'mesh-stations',
  'loading.displacement_t': 'displacement', 'loading.draft_m': 'draft', 'loading.kg_m': 'kg',
  'loading.lcg_m': 'lcg', 'loading.kxx_m': 'kxx', 'loading.kyy_m': 'kyy',
  'damping.alpha_per_s': 'alpha', 'damping.beta_per_rad': 'beta',
  'wave.omega_rad_s': 'wave-value', 'wave.height_m': 'height-value', 'wave.steepness': 'height-value',
  'wave.heading_deg': 'heading', speed_m_s: 'speed-ms',
  heeling: 'moment-value', 'heeling.shape': 'moment-by', 'heeling.cause': 'moment-by', 'heeling.cause.kind': 'moment-by',
  hull_spec: 'hull', 'heeling.lever_m': 'moment-value', 'heeling.target_dynamic_angle_deg': 'moment-value',
  'heeling.crest_position': 'crest', 'heeling.pulse_roll_periods': 'pulse',
  duration_s: 'duration', initial_heel_deg: 'heel0', hydrodynamics: 'hydro', radiation: 'radiation',
  'crest.from': 'sweep-from', 'crest.to': 'sweep-to', 'crest.step': 'sweep-step', crest_position: 'sweep-from',
  decay_csv: 'decay-csv',
  'sea_state.tp_s': 'sea-period', 'sea_state.tz_s': 'sea-period', 'sea_state.heading_deg': 'heading',
};

/** The input a core error message is about, if it names one. */
export function inputOf(msg) {
  const m = /(?:scenario |sweep |option )?field `([^`]+)`/.exec(msg);
  if (m) {
    if (FIELD_INPUT[m[1]]) return FIELD_INPUT[m[1]];
    if (/^sea_state\.components\[/.test(m[1])) return 'sea-state-components';
    if (MADE.test(m[1])) return fieldId(m[1]);
    const top = m[1].split('.')[0];
    if (top === 'loading' || top === 'damping') return 'loading';
  }
  if (/^(hull file|hull |unknown hull)/.test(msg)) return 'hull';
  if (/^loading:/.test(msg)) return 'loading';
  return null;
}

/** A length the core states (a wave length), to the metre (one decimal under 10 m). */
const whole = (t) => {
  const v = Number(t);
  return Number.isFinite(v) ? v.toLocaleString('en-GB', { maximumFractionDigits: v < 10 ? 1 : 0 }) : t;
};

const num = (t) => {
  const v = Number(t);
  return Number.isFinite(v) ? v.toLocaleString('en-GB', { maximumFractionDigits: 3 }) : t;
};

/**
 * The core's precise errors said in the page's words: [pattern, input id, sentence(match)].
 * Each sentence names the thing as the form labels it, gives the limit and says what to do.
 */
const PLAIN = [
  [/no equilibrium found.*(stable upright|too light|nearly sunk)/, 'loading',
    () => 'The ship finds no upright floating position with this loading: the displacement, KG or LCG is far from what the hull can carry. Check them, or press “Use the hull’s own loading”.'],
  [/`loading\.(displacement_t|draft_m)` = ([^:]+): (?:gives a displacement of ([^ ]+) t, which )?is too light for (.+) to float on its mesh/, (m) => (m[1] === 'draft_m' ? 'draft' : 'displacement'),
    (m) => `Too light: ${m[4]} ${m[1] === 'draft_m' ? `at a draft of ${num(m[2])} m displaces only ${num(m[3])} t` : `cannot float at ${num(m[2])} t`}, a film of water under the hull. Enter a larger ${m[1] === 'draft_m' ? 'draft' : 'displacement'}, or clear the box for the hull’s own.`],
  [/`loading\.displacement_t` = ([^:]+): is more than (.+) can float: ([\d.]+) t/, 'displacement',
    (m) => `Too heavy: ${m[2]} floats at most ${num(m[3])} t even fully immersed. Enter a smaller displacement, or clear the box for the hull’s own.`],
  [/`loading\.kg_m` = ([^:]+): is above the deck of (.+) \(highest point ([\d.]+) m/, 'kg',
    (m) => `KG ${num(m[1])} m is above the deck (${num(m[3])} m above the base): enter a KG below it, or clear the box for the hull’s own.`],
  [/`loading\.draft_m` = ([^:]+): is above the deck \(([\d.]+) m\)/, 'draft',
    (m) => `A draft of ${num(m[1])} m is above the deck (${num(m[2])} m): enter a smaller draft.`],
  [/`wave\.(steepness|height_m)` = [^:]+: gives steepness H\/λ = ([\d.]+), above the breaking limit/, 'height-value',
    (m) => `This wave would break: H/λ = ${m[2]} is steeper than the breaking limit 1/7 (0.143). Enter a lower ${m[1] === 'height_m' ? 'height' : 'steepness'} (the paper’s waves are 1/50 = 0.02 and 1/40 = 0.025).`],
  [/`wave\.steepness` = [^:]+: gives a wave ([\d.]+) m high at .* above the ([\d.]+) m/, 'height-value',
    (m) => `This steepness gives a wave ${num(m[1])} m high at this wave frequency, above the ${num(m[2])} m the tool allows. Enter a lower steepness, or give the wave height instead.`],
  [/`wave\.omega_rad_s` = [^:]+: gives an encounter frequency of ([^ ]+) rad\/s/, 'wave-value',
    (m) => `The crest hardly moves along the hull (encounter frequency ${m[1]} rad/s, at least 0.02 is needed): change the wave frequency or the ship speed.`],
  [/rides the wave: encounter frequency ([\d.]+) rad\/s/, 'wave-value',
    (m) => `The crest hardly moves along the hull (encounter frequency ${m[1]} rad/s, at least 0.02 is needed): change the wave frequency or the ship speed.`],
  [/`heeling\.target_dynamic_angle_deg` = ([^:]+): must be below the vanishing angle ([\d.]+)°/, 'moment-value',
    (m) => `No steady moment gives a dynamic angle of ${num(m[1])}° in still water: the GZ curve vanishes at ${m[2]}°. Enter a smaller angle.`],
  [/`decay_csv` = (\d+) samples.*needs at least (\d+) samples/, 'decay-csv',
    (m) => `The record has ${m[1]} samples: a fit needs at least ${m[2]} lines of time (s), roll (deg), e.g. “0.2,9.96”.`],
  [/`criteria\.(windage_area_m2|windage_height_m)` = null: must be given with/, (m) => fieldId(`criteria.${m[1]}`),
    () => 'Give both the windage area and the height of its centre above the waterline: the wind lever of the weather criterion (IS Code 2.3) needs the two. Or clear both: then no weather criterion is checked.'],
  [/`criteria\.windage_area_m2` = null: must be given for the wind cause/, 'criteria-windage-area-m2',
    () => 'The wind cause needs the windage: enter the windage area and its height above the waterline under “For the stability rules”.'],
  [/`criteria\.(crowding_persons|crowding_shift_m)` = [^:]+: (must be given for a passenger ship|the crowding cause needs)/, (m) => fieldId(`criteria.${m[1]}`),
    (m) => `${m[2].startsWith('must') ? 'A passenger ship' : 'Passengers crowding'} needs the number of passengers and how far their centre moves to the side (IS Code 3.1): enter both.`],
  [/`heeling\.cause\.(\w+)` = null: must be given for the cause/, (m) => fieldId(`heeling.cause.${m[1]}`),
    () => 'This cause needs this value: enter a number.'],
  [/`loading\.free_surface_moment_t_m` = [^:]+: raises KG by ([\d.]+) m to ([\d.]+) m, above the deck/, 'loading-free-surface-moment-t-m',
    (m) => `This free-surface moment raises KG by ${num(m[1])} m to ${num(m[2])} m, above the deck: check the value (t·m, the tanks’ moment, not a weight).`],
  [/`hull_spec\.(\w+)` = ([^:]+): (.+)$/, (m) => fieldId(`hull_spec.${m[1]}`),
    (m) => `The dimensions do not make a hull: ${m[3]}.`],
  [/`heeling\.shape` = [^:]+: is the weather criterion's sequence/, 'moment-by',
    () => 'The gust shape is the weather criterion’s: choose the wind cause for it, or a step or pulse.'],
  // The sea held to the regular wave's breaking limit (the core's sea_state check_breaking).
  [/`sea_state\.hs_m` = ([^:]+): gives a significant steepness Hs\/λp = ([\d.]+) at the peak period ([^ ]+) s \(λp = ([^ ]+) m\), above the breaking limit/, 'sea-state-hs-m',
    (m) => `This sea would break: its steepness Hs/λp = ${num(m[1])} m / ${whole(m[4])} m = ${m[2]} (λp the wave length at the peak period ${num(m[3])} s) is over the breaking limit 1/7 (0.143). Enter a lower Hs or a longer period.`],
  [/`sea_state\.hs_m` = ([^:]+): puts a component of height ([^ ]+) m at ([^ ]+) rad\/s \(λ = ([^ ]+) m\) into the band, steepness H\/λ = ([\d.]+), above the breaking limit/, 'sea-state-hs-m',
    (m) => `One wave of this sea would break: its component ${num(m[2])} m high at ${num(m[3])} rad/s (λ ${whole(m[4])} m) has H/λ = ${m[5]}, over the breaking limit 1/7 (0.1429). Enter a lower Hs, or more components or a wider band (“More about the sea”).`],
  [/`sea_state\.components\[(\d+)\]\.amplitude_m` = ([^:]+): gives steepness H\/λ = ([\d.]+) at ([^ ]+) rad\/s \(λ = ([^ ]+) m\), above the breaking limit/, 'sea-state-components',
    (m) => `Component ${Number(m[1]) + 1} would break: amplitude ${num(m[2])} m at ${num(m[4])} rad/s (λ ${whole(m[5])} m) makes H/λ = ${m[3]}, steeper than the breaking limit 1/7 (0.143). Enter a smaller amplitude (the height is twice it) or a lower frequency.`],
  [/`sea_state\.tz_s` = ([^:]+): gives a peak period of ([^ ]+) s, outside \[1, 40\] s/, 'sea-period',
    (m) => `With this spectrum a zero-upcrossing period of ${num(m[1])} s means a peak period of ${num(m[2])} s, outside the 1–40 s the tool takes: enter a shorter or longer Tz, or give Tp instead.`],
  [/`sea_state\.omega_max_rad_s` = ([^:]+): must be above sea_state\.omega_min_rad_s \(([^ ]+) rad\/s\)/, 'sea-state-omega-max-rad-s',
    (m) => `The highest frequency (${num(m[1])} rad/s) must be at least 1 % above the lowest (${num(m[2])} rad/s): raise it, or clear both boxes to take the band from the spectrum.`],
  [/`sea_state\.components` = [^:]+: spectrum `components` needs at least one/, 'sea-state-components',
    () => 'Give at least one wave component, one a line: amplitude (m), ω (rad/s), phase (deg), e.g. “1.5, 0.63, 0”.'],
  [/`sea_state` = [^:]+: (sweep|gm-wave|gz-wave|the Mathieu chart|[\w-]+) runs in a regular wave( or still water| only)/, null,
    (m) => `${{ sweep: 'The crest sweep', 'gm-wave': 'GM in the wave', 'gz-wave': 'GZ in the wave', 'the Mathieu chart': 'The Mathieu chart' }[m[1]] ?? `The ${m[1]}`} needs a regular wave${m[2] === ' only' ? '' : ' or still water'}: in a sea state the crest at the onset is a matter of chance. Use “Probability” under Analyses for the dynamic angle’s distribution, or choose a regular wave.`],
  [/`sea_state` = null: (probability|roll-stats) needs an irregular sea/, 'sea',
    (m) => `${m[1] === 'probability' ? 'The probability of a dynamic angle' : 'Roll statistics'} needs a sea state: choose “sea state (irregular)” under Sea first.`],
  [/explicit components have no random phases: use one seed/, null,
    () => 'Explicit wave components have no random phases, so every realisation would be the same sea: set the realisations to 1.'],
  [/the roll stays at zero: in a long-crested head or following sea/, 'heel0',
    () => 'The upright ship does not roll in a head or following sea unless something starts it (the wave can only pump a roll that is there): give an initial heel of a few degrees, or use the probability with the moment.'],
  [/`radiation` = [^:]+: needs radiation coefficients/, 'radiation',
    () => 'Radiation memory is fitted to the added mass and damping of strip theory: choose strip theory under Radiation and diffraction, or constant radiation forces.'],
  [/`hydrodynamics` = [^:]+: panel-code results are read from files by the command line/, 'hydro',
    () => 'Panel-code (WAMIT) results can only be used from the command line: choose strip theory or none here.'],
];

/**
 * Every scenario field and command option a core message can name, in the form's words (the
 * officer's and the sea's fields take their form labels). tests/js/messages.test.mjs holds
 * it to the core's schema and to every field and option the core's sources name in an error.
 */
export const WORDS = {
  ...LABELS, ...SEA_LABELS,
  hull: 'Hull', mesh: 'Panel density', mesh_stations: 'Time-domain mesh', hull_spec: 'Hull from dimensions',
  'hull_spec.displacement_t': 'Displacement of the hull from dimensions', 'hull_spec.density_kg_m3': 'Water density of the hull from dimensions',
  loading: 'Loading', 'loading.displacement_t': 'Displacement Δ', 'loading.draft_m': 'Draft T', 'loading.kg_m': 'KG',
  'loading.lcg_m': 'LCG', 'loading.kxx_m': 'Roll radius of gyration kxx', 'loading.kyy_m': 'Pitch radius of gyration kyy',
  water: 'Water', 'water.density_kg_m3': 'Water density', 'water.gravity_m_s2': 'Gravity',
  damping: 'Roll damping', 'damping.alpha_per_s': 'Roll damping α', 'damping.beta_per_rad': 'Roll damping β',
  bilge_keels: 'Bilge keels', 'bilge_keels.length_m': 'Length of each bilge keel', 'bilge_keels.breadth_m': 'Breadth of each bilge keel',
  'bilge_keels.distance_from_roll_axis_m': 'Distance of the bilge keels from the roll axis',
  wave: 'Wave', 'wave.omega_rad_s': 'Wave frequency ω', 'wave.height_m': 'Wave height H', 'wave.steepness': 'Wave steepness H/λ',
  'wave.heading_deg': 'Heading', sea_state: 'Sea state', 'sea_state.heading_deg': 'Heading',
  'sea_state.components[].amplitude_m': 'Amplitude of a component', 'sea_state.components[].omega_rad_s': 'Frequency of a component',
  'sea_state.components[].phase_deg': 'Phase of a component',
  speed_m_s: 'Ship speed V', heeling: 'Heeling moment', 'heeling.lever_m': 'Heeling lever',
  'heeling.target_dynamic_angle_deg': 'Dynamic angle of the study mode', 'heeling.shape': 'Moment shape',
  'heeling.crest_position': 'Crest position at the onset', 'heeling.pulse_roll_periods': 'Pulse length',
  'heeling.phase_at_g_deg': 'Wave phase at G at the onset', 'heeling.cause': 'Heeling cause', 'heeling.cause.kind': 'Heeling cause',
  hydrodynamics: 'Radiation and diffraction', radiation: 'Radiation forces', duration_s: 'Run length after the onset',
  initial_heel_deg: 'Initial heel', solver: 'Solver', 'solver.rtol': 'Solver tolerance (relative)', 'solver.atol': 'Solver tolerance (absolute)',
  'criteria.underwater_lateral_centre_depth_m': 'Depth of the underwater lateral centre', 'criteria.sharp_bilge': 'Sharp bilge',
  'criteria.full_load_draught_m': 'Full-load draught', 'criteria.crowding_mass_per_person_kg': 'Mass of a passenger',
  'criteria.second_generation': 'Second-generation criteria', 'criteria.free_surface_moment_t_m': 'Free-surface moment',
  // Fields of the sea state and of its components named without their group.
  hs_m: 'Significant wave height Hs', tp_s: 'Peak period Tp', tz_s: 'Zero-upcrossing period Tz', gamma: 'Peak enhancement γ',
  omega_min_rad_s: 'Lowest frequency', omega_max_rad_s: 'Highest frequency', heading_deg: 'Heading', components: 'Wave components',
  amplitude_m: 'Amplitude of a component', phase_deg: 'Phase of a component', omega_rad_s: 'Wave frequency ω', alpha_per_s: 'Roll damping α',
  // The commands' options (the Analyses' and the sweep's boxes).
  crest: 'Crest positions', 'crest.from': 'Sweep from', 'crest.to': 'Sweep to', 'crest.step': 'Sweep step', crest_position: 'Crest position',
  positions: 'Crest positions', omega: 'Frequencies', 'omega.from': 'Lowest frequency', 'omega.to': 'Highest frequency',
  'omega.step': 'Frequency step', frequencies: 'Frequencies', speed: 'Ship speed', heel_max_deg: 'Largest heel of the GZ curve',
  heel_step_deg: 'Heel step of the GZ curve', epsilon: 'Damping of the Mathieu chart ε', tongue: 'Instability tongue', segment: 'Part of the record',
  decay: 'Decay record', decay_csv: 'Decay record', record: 'Record', record_s: 'Record of each realisation', samples: 'Samples',
  maxima: 'Roll maxima', onsets: 'Onsets a realisation', seeds: 'Realisations', confidence: 'Confidence of the intervals',
  thresholds_deg: 'Thresholds', parts: 'Parts of the run', part: 'Part of the run', 'part.index': 'Part of the run', 'part.count': 'Parts of the run',
  max_sections: 'Sections of the time-domain mesh', coefficients: 'Coefficients', 'crane.weight_t': 'Weight', command: 'Command', options: 'Options',
  '--work-limit': 'Work limit', '--seeds': 'Realisations', '--record': 'Record of each realisation', '--csv': 'Decay record', '--crest': 'Crest positions',
};

/** Units of the schema's fields as the form writes them. */
const UNIT_WORDS = { deg: '°', 'x/Lpp': '× Lpp', '-': '' };

/** The schema's fields by path, for the ranges (app.js sets it from the core's schema). */
let SCHEMA = null;
export function setSchemaFields(byPath) { SCHEMA = byPath; }

const escapeRe = (t) => t.replace(/[.*+?^${}()|[\]\\]/g, '\\$&');
/** Every name a core message may carry, longest first (so `wave.height_m` goes before `wave`). */
// Only the names no English sentence holds (dotted paths, snake_case, flags): a bare word of
// the core's text (hull, wave, record, part) stays as it is, unless the core quotes it.
const NAMES = Object.keys(WORDS).filter((n) => /[._[]/.test(n)).sort((a, b) => b.length - a.length);
const NAME_RE = new RegExp(`(?<![\\w.-])(${NAMES.map(escapeRe).join('|')})(?![\\w])`, 'g');

/** Words inside a sentence: a label's first letter in lower case, unless it is a symbol (KG, Hs, Δ). */
const inner = (w) => (/^[A-Z][a-z]/.test(w) && !/^[A-Z][a-z]?( |$)/.test(w) ? w.charAt(0).toLowerCase() + w.slice(1) : w);

/** A field or option in words (its last part's words, or the name with its underscores as spaces). */
export function wordsOf(name) {
  const n = name.replace(/\[\d+\]/g, '[]').trim();
  if (WORDS[n]) return WORDS[n];
  const paren = /\(([^)]+)\)/.exec(n);
  if (paren && WORDS[paren[1]]) return WORDS[paren[1]];
  const last = n.replace(/^-+/, '').split('.').pop();
  return WORDS[last] ?? last.replace(/_(m|s|t|deg|kg|rad|m2|m3)\b/g, '').replace(/[_-]+/g, ' ');
}

/** Text of the core with its field and option names, flags and backticks in the form's words. */
export function plainNames(text) {
  return String(text)
    // A quoted name in the form's words; quoted user text (a file's value, a name) in quotes.
    .replace(/`([^`]*)`/g, (m, q) => (WORDS[q.replace(/\[\d+\]/g, '[]')] ? inner(wordsOf(q)) : `“${q}”`))
    .replace(/\b(sea_state\.components)\[\d+\]\.(\w+)/g, (m, a, b) => WORDS[`${a}[].${b}`] ?? wordsOf(b))
    .replace(NAME_RE, (m) => inner(wordsOf(m)))
    .replace(/ in the scenario\b/g, ' in the form')
    .replace(/(^|\s)--([a-z][a-z-]*)/g, (m, sp, o) => `${sp}${wordsOf(o.replace(/-/g, '_'))}`)
    .replace(/\b[a-z]+(?:_[a-z0-9]+)+\b/g, (m) => m.replace(/_(m|s|t|deg|kg|rad|m2|m3|per)\b/g, '').replace(/_/g, ' '))
    .replace(/`/g, '');
}

/**
 * A range the core states ("must be between 0 and 10 rad/s", "must be positive and at most
 * 30") in the page's words from the schema's bounds when the field is the schema's ("above 0
 * and at most 10 rad/s"), else said plainly from the text.
 */
export function plainRange(reason, path = null) {
  const f = path && SCHEMA?.get(path.replace(/\[\d+\]/g, '[]'));
  const isRange = /^must be (between|positive and at most|at least|at most) [-\d.e]+/.test(reason);
  if (f && isRange && (f.min || f.max)) return `must be ${rangeText(f, UNIT_WORDS[f.unit] ?? f.unit)}`;
  return reason
    .replace(/must be between ([-\d.e]+) and ([-\d.e]+)(.*?) \(exclusive\)/, 'must be above $1 and below $2$3')
    .replace(/must be positive and at most/, 'must be above 0 and at most')
    .replace(/must be between ([-\d.e]+) and ([-\d.e]+)/, 'must be at least $1 and at most $2')
    .replace(/must be in \(([-\d.e]+), ([-\d.e]+)\]/, 'must be above $1 and at most $2')
    .replace(/must be in \[([-\d.e]+), ([-\d.e]+)\]/, 'must be at least $1 and at most $2')
    .replace(/must be in \(([-\d.e]+), ([-\d.e]+)\)/, 'must be above $1 and below $2')
    .replace(/must be in \[([-\d.e]+), ([-\d.e]+)\)/, 'must be at least $1 and below $2')
    .replace(/must be finite and > 0/, 'must be a number above 0')
    .replace(/must be finite and >= ?0/, 'must be a number, 0 or more')
    .replace(/must be finite and <= ?([-\d.e]+)/, 'must be a number of at most $1')
    .replace(/must be > ?0\b/, 'must be above 0');
}

/** The value of a message with the field's unit, as the form writes numbers. */
function valueText(value, path) {
  const f = path && SCHEMA?.get(path.replace(/\[\d+\]/g, '[]'));
  const v = Number(value);
  if (/^[[{]/.test(value.trim())) return '';
  if (!Number.isFinite(v) || value.trim() === '') return ` “${value}”`;
  const unit = f ? (UNIT_WORDS[f.unit] ?? f.unit) : '';
  const shown = v.toLocaleString('en-GB', { maximumSignificantDigits: 6 }).replace('-', '−');
  return ` ${shown}${unit ? (unit === '°' ? '°' : ` ${unit}`) : ''}`;
}

/** Any core message in the page's words (the fallback of `explain`): no field path, option or backtick. */
export function plainMessage(msg) {
  let m = /^scenario field `([^`]+)` = (.*?): (.*)$/s.exec(msg);
  if (m) {
    const [, path, value, reason] = m;
    const what = value === 'null' ? wordsOf(path) : `${wordsOf(path)}${valueText(value, path)}`;
    return capital(`${what}: ${plainNames(plainRange(reason, path))}`);
  }
  m = /^option `([^`]+)` = (.*?): (.*)$/s.exec(msg);
  if (m) {
    const [, option, value, reason] = m;
    const path = /\(([^)]+)\)/.exec(option)?.[1] ?? null;
    return capital(`${wordsOf(option)}${valueText(value, path)}: ${plainNames(plainRange(reason, path))}`);
  }
  m = /^scenario: (.*)$/s.exec(msg);
  if (m) return `The case could not be read: ${plainNames(m[1])}`;
  return capital(plainNames(msg));
}

const capital = (t) => t.charAt(0).toUpperCase() + t.slice(1);

/**
 * A core error in the page's words: {id, text, precise} — the input it is about (or null),
 * a sentence for a student with the limit and the fix, and the core's own message (kept for
 * the curious and for scripts, shown as the message's tooltip).
 */
export function explain(msg) {
  for (const [re, id, say] of PLAIN) {
    const m = re.exec(msg);
    if (m) return { id: typeof id === 'function' ? id(m) : id, text: plainNames(say(m)), precise: msg };
  }
  return { id: inputOf(msg), text: plainMessage(msg), precise: msg };
}

export function message(e) {
  return e && e.message ? e.message : String(e);
}

export function setStatus(text, kind = '') {
  const s = $('status');
  s.textContent = text;
  s.className = kind;
}

export function showNotice(lines) {
  const n = $('notice');
  n.replaceChildren();
  if (!lines.length) { n.hidden = true; return; }
  for (const line of lines) {
    const p = document.createElement('p');
    // A link's or a stored case's notes name the fields they dropped: in the form's words.
    const text = plainNames(line);
    p.textContent = text.charAt(0).toUpperCase() + text.slice(1);
    n.append(p);
  }
  const close = document.createElement('button');
  close.type = 'button';
  close.className = 'small';
  close.textContent = 'Dismiss';
  close.addEventListener('click', () => { n.hidden = true; });
  n.append(close);
  n.hidden = false;
}

/** Input id → [sentence, the core's message], shown until the core has seen that input again. */
export const coreErrors = new Map();

export function setMsg(id, text, precise = null) {
  const m = $(`${id}-msg`);
  if (m) {
    m.textContent = text || '';
    if (precise && precise !== text) m.title = `heelwave core: ${precise}`;
    else m.removeAttribute('title');
  }
  const input = $(id);
  if (input && input.tagName !== 'DIV') {
    if (text) input.setAttribute('aria-invalid', 'true');
    else input.removeAttribute('aria-invalid');
  }
  if (id === 'speed-ms') {
    if (text) $('speed-kn').setAttribute('aria-invalid', 'true');
    else $('speed-kn').removeAttribute('aria-invalid');
  }
}

export function clearMsgs() {
  for (const m of document.querySelectorAll('.inputs .msg')) m.textContent = '';
  for (const i of document.querySelectorAll('.inputs [aria-invalid]')) i.removeAttribute('aria-invalid');
}

/** Show the form's own errors ([id, text]) and the core's kept ones for the other inputs. */
export function showMsgs(errors) {
  clearMsgs();
  for (const [id, text] of errors) setMsg(id, text);
  for (const [id, [text, precise]] of coreErrors) if (!errors.some(([e]) => e === id)) setMsg(id, text, precise);
}

/** Show a core error next to its field (or in the status line); returns the field id. */
export function showCoreError(msg, where = 'status') {
  const { id, text, precise } = explain(msg);
  if (id) {
    coreErrors.set(id, [text, precise]);
    setMsg(id, text, precise);
    if (where === 'status') setStatus(`Not run: ${text}`, 'error');
  } else {
    setStatus(`Error: ${text}`, 'error');
  }
  return id;
}

/** Focus the first input with an error. */
export function focusFirst(errors) {
  const id = errors[0]?.[0];
  const el = id && $(id);
  if (el && typeof el.focus === 'function') el.focus();
}
