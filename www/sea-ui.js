// The sea-state part of the form on the DOM (sea.js holds the pure parts): the `sea_state`
// fields made from the core's schema (label, unit, range, default, description), reading them
// into the scenario, writing a scenario's sea back, which fields a spectrum shows, and the
// line under them (what the sea is). Only textContent reaches the page.
import { session } from './session.js';
import { schemaField, schemaSpec } from './field-ui.js';
import { fieldId } from './officer.js';
import {
  SEA_LABELS, SEA_HINTS, SPECTRUM_LABELS, SHOWN, SEA_NUMBERS, SEA_MORE, parseComponents, componentsText,
} from './sea.js';

const $ = (id) => document.getElementById(id);

const spec = schemaSpec;

/** One sea-state field, in the sea's words (the seed and the count are whole numbers). */
function makeField(path) {
  const whole = path === 'sea_state.seed' || path === 'sea_state.component_count';
  return schemaField(path, {
    label: SEA_LABELS[path], hint: SEA_HINTS[path], choice: (c) => SPECTRUM_LABELS[c], inputMode: whole ? 'numeric' : 'decimal', absent: 'from the spectrum',
  });
}

/** Make the sea-state fields from the core's schema (app.js, at start-up). */
export function buildSeaFields() {
  $('sea-spectrum-box').append(makeField('sea_state.spectrum'));
  const main = $('sea-main-fields');
  const period = $('f-sea-period');
  for (const p of SEA_NUMBERS) {
    const el = makeField(p);
    if (p === 'sea_state.hs_m') main.insertBefore(el, period); else main.append(el);
  }
  const more = $('sea-more-fields');
  for (const p of SEA_MORE) more.append(makeField(p));
}

/** The sea's defaults: the core's, with what the case had (`session.base`). */
function seaBase() {
  return { ...structuredClone(session.schema.seaDefaults), ...(structuredClone(session.base?.sea_state) || {}) };
}

/**
 * Read the sea-state fields into `s.sea_state` with the form's number reader `num(id,
 * path, {optional})`; errors of the components go onto `errors`. `heading` is the
 * heading radio's value (deg).
 */
export function readSea(s, num, errors, heading) {
  const sea = seaBase();
  const spectrum = $(fieldId('sea_state.spectrum')).value;
  sea.spectrum = spectrum;
  sea.heading_deg = heading;
  const wholeOk = (id, v) => {
    if (v !== null && !Number.isInteger(v)) { errors.push([id, 'must be a whole number']); return null; }
    return v;
  };
  if (spectrum === 'components') {
    const { components, errors: bad } = parseComponents($('sea-state-components').value, spec('sea_state.components').items);
    if (bad.length) errors.push(['sea-state-components', bad.slice(0, 3).join('; ')]);
    else if (!components.length) errors.push(['sea-state-components', 'give at least one component: amplitude (m), ω (rad/s), phase (deg)']);
    sea.components = components;
    return (s.sea_state = sea);
  }
  sea.components = [];
  for (const p of SHOWN[spectrum]) {
    const id = fieldId(p);
    const f = spec(p);
    const key = p.split('.')[1];
    const v = num(id, p, { optional: f.optional });
    if (key === 'seed' || key === 'component_count') sea[key] = wholeOk(id, v) ?? sea[key];
    else if (f.optional) sea[key] = v;
    else if (v !== null) sea[key] = v;
  }
  const by = $('sea-period-by').value;
  const t = num('sea-period', by === 'tp' ? 'sea_state.tp_s' : 'sea_state.tz_s');
  sea.tp_s = by === 'tp' ? t : null;
  sea.tz_s = by === 'tz' ? t : null;
  return (s.sea_state = sea);
}

const show = (v) => (v === null || v === undefined ? '' : String(v));

/** Write a scenario's sea (or the core's default sea) into the fields. */
export function writeSea(sea) {
  const v = { ...structuredClone(session.schema.seaDefaults), ...(sea || {}) };
  $(fieldId('sea_state.spectrum')).value = v.spectrum;
  for (const p of [...SEA_NUMBERS, ...SEA_MORE]) $(fieldId(p)).value = show(v[p.split('.')[1]]);
  const byTz = v.tp_s == null && v.tz_s != null;
  $('sea-period-by').value = byTz ? 'tz' : 'tp';
  $('sea-period').value = show(byTz ? v.tz_s : (v.tp_s ?? session.schema.seaDefaults.tp_s));
  $('sea-state-components').value = componentsText(v.components);
}

/** Show the fields of the spectrum chosen. */
export function seaVisibility() {
  const spectrum = $(fieldId('sea_state.spectrum')).value;
  const shown = new Set(SHOWN[spectrum]);
  for (const p of [...SEA_NUMBERS, ...SEA_MORE]) $(`f-${fieldId(p)}`).hidden = !shown.has(p);
  $('f-sea-period').hidden = spectrum === 'components';
  $('f-sea-state-components').hidden = spectrum !== 'components';
  $('sea-more').hidden = spectrum === 'components';
}

/**
 * The line under the sea fields: what the discretised sea will be. Its figures (Hs, Tp, ωp,
 * λp) are the core's (`seaFigures`, with the scenario's gravity): the page computes none.
 * `scenario` is the form's; a sea the core refuses gets no line (its message is by the field).
 */
export function seaInfo(scenario, fmt) {
  const sea = scenario?.sea_state;
  if (!sea) { $('sea-info').textContent = ''; return; }
  let fig;
  try { fig = session.hw.seaFigures(scenario); } catch (e) { $('sea-info').textContent = ''; return; }
  if (sea.spectrum === 'components') {
    const n = sea.components.length;
    $('sea-info').textContent = n
      ? `${n} component${n > 1 ? 's' : ''} · Hs = 4√m0 = ${fmt(fig.hs_m, 2)} m · one component is a regular wave of height 2a`
      : '';
    return;
  }
  const tz = sea.tp_s == null && sea.tz_s != null ? `Tz ${fmt(sea.tz_s, 2)} s: ` : '';
  $('sea-info').textContent = `Hs ${fmt(fig.hs_m, 2)} m · ${tz}Tp ${fmt(fig.tp_s, 2)} s: ωp = ${fmt(fig.omega_p_rad_s, 3)} rad/s, `
    + `λp = ${fmt(fig.lambda_p_m, 0)} m · ${sea.component_count} components · seed ${sea.seed}. `
    + 'The roll chart and the dynamic angle are of this one realisation: the Analyses’ “Probability” tab gives the distribution over many onsets.';
}
