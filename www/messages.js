// Messages: the status line, the notice box, and the message under each field. The core's
// errors name the scenario field they are about (``scenario field `loading.kg_m` = …``);
// `inputOf` maps that field to the form's input so the message lands next to it. Core
// messages are kept per input until the core has seen that input again (`coreErrors`).
// `inputOf` is pure (tests/js/messages.test.mjs); the rest writes to the page, only ever
// through textContent.

import { fieldId } from './officer.js';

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
 * A core error in the page's words: {id, text, precise} — the input it is about (or null),
 * a sentence for a student with the limit and the fix, and the core's own message (kept for
 * the curious and for scripts, shown as the message's tooltip).
 */
export function explain(msg) {
  for (const [re, id, say] of PLAIN) {
    const m = re.exec(msg);
    if (m) return { id: typeof id === 'function' ? id(m) : id, text: say(m), precise: msg };
  }
  return { id: inputOf(msg), text: msg, precise: msg };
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
    p.textContent = line;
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
