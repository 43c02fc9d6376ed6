// The case lives in the URL (#s=<scenario JSON>&ui=<page choices JSON>, both
// encodeURIComponent'ed) and in localStorage, so a reload or a copied link restores it.
// Everything read back is untrusted: parsed as JSON only, checked field by field against
// the scenario schema of docs/interface.md, unknown fields dropped with a message, and
// never put into the page as markup (the page only ever uses textContent).

const STORE = 'heelwave.case.v1';
const RUNS = 'heelwave.runs.v1';
const HULLFILE = 'heelwave.hullfile.v1';

const num = { t: 'num' };
const numOpt = { t: 'num', nullable: true };
const str = (max) => ({ t: 'str', max });
const oneOf = (...values) => ({ t: 'enum', values });

/** The scenario schema (interface.md); `nullable` marks optional fields. */
export const SCHEMA = {
  t: 'obj', fields: {
    hull: str(200), mesh: oneOf('coarse', 'medium', 'fine'),
    loading: { t: 'obj', fields: { displacement_t: numOpt, draft_m: numOpt, kg_m: numOpt, lcg_m: numOpt, kxx_m: numOpt, kyy_m: numOpt } },
    water: { t: 'obj', fields: { density_kg_m3: num, gravity_m_s2: num } },
    damping: { t: 'obj', fields: { alpha_per_s: numOpt, beta_per_rad: numOpt } },
    wave: { t: 'obj', nullable: true, fields: { omega_rad_s: num, height_m: numOpt, steepness: numOpt, heading_deg: num } },
    speed_m_s: num,
    heeling: { t: 'obj', fields: { lever_m: numOpt, target_dynamic_angle_deg: numOpt, shape: oneOf('step', 'pulse'), crest_position: num, pulse_roll_periods: num } },
    hydrodynamics: str(200), duration_s: num, initial_heel_deg: num,
    solver: { t: 'obj', fields: { rtol: num, atol: num } },
  },
};

/** The page's own choices kept with the case. */
export const UI_SCHEMA = {
  t: 'obj', fields: {
    loadBy: oneOf('displacement', 'draft'), waveBy: oneOf('omega', 'period', 'length'),
    heightBy: oneOf('steepness', 'height'), momentBy: oneOf('angle', 'lever', 'moment'),
    moment_kn_m: numOpt, speedBy: oneOf('ms', 'kn'), waveValue: numOpt,
    sweep: { t: 'obj', fields: { from: num, to: num, step: num, full: { t: 'bool' } } },
    motions: { t: 'bool' }, hullFile: { t: 'str', max: 200, nullable: true },
  },
};

/**
 * Check `value` against `schema`; returns the clean value (undefined when dropped) and
 * pushes what was dropped, with its dotted path, onto `notes`.
 */
export function clean(value, schema, path, notes) {
  const at = path || 'scenario';
  if (value === null && schema.nullable) return null;
  switch (schema.t) {
    case 'num':
      if (typeof value === 'number' && Number.isFinite(value)) return value;
      notes.push(`${at}: not a number, ignored`); return undefined;
    case 'bool':
      if (typeof value === 'boolean') return value;
      notes.push(`${at}: not true/false, ignored`); return undefined;
    case 'str':
      if (typeof value === 'string' && value.length <= schema.max) return value;
      notes.push(`${at}: not a short text, ignored`); return undefined;
    case 'enum':
      if (schema.values.includes(value)) return value;
      notes.push(`${at}: must be one of ${schema.values.join(', ')}, ignored`); return undefined;
    case 'obj': {
      if (typeof value !== 'object' || value === null || Array.isArray(value)) {
        notes.push(`${at}: not an object, ignored`); return undefined;
      }
      const out = {};
      for (const key of Object.keys(value)) {
        const sub = schema.fields[key];
        const p = path ? `${path}.${key}` : key;
        if (!Object.prototype.hasOwnProperty.call(schema.fields, key)) { notes.push(`unknown field \`${p}\` ignored`); continue; }
        const v = clean(value[key], sub, p, notes);
        if (v !== undefined) out[key] = v;
      }
      return out;
    }
    default: return undefined;
  }
}

function parseJson(text, what, notes) {
  if (typeof text !== 'string' || text.length > 100000) { notes.push(`${what}: too long, ignored`); return undefined; }
  try {
    return JSON.parse(text);
  } catch (e) {
    notes.push(`${what}: not valid JSON, ignored`);
    return undefined;
  }
}

/** Read {scenario, ui} from a `#s=…&ui=…` string; notes say what was ignored. */
export function decode(hash) {
  const notes = [];
  const params = new URLSearchParams(String(hash || '').replace(/^#/, ''));
  const out = { scenario: null, ui: null, notes };
  const s = params.get('s');
  if (s !== null) {
    const v = parseJson(s, 'the link\'s scenario', notes);
    if (v !== undefined) out.scenario = clean(v, SCHEMA, '', notes) ?? null;
  }
  const u = params.get('ui');
  if (u !== null) {
    const v = parseJson(u, 'the link\'s page settings', notes);
    if (v !== undefined) out.ui = clean(v, UI_SCHEMA, 'ui', notes) ?? null;
  }
  return out;
}

/** The `#s=…&ui=…` string of a case (a hull file's contents are not put in links). */
export function encode(scenario, ui) {
  return `#s=${encodeURIComponent(JSON.stringify(scenario))}&ui=${encodeURIComponent(JSON.stringify(ui))}`;
}

function storage() {
  try { return window.localStorage; } catch (e) { return null; }
}

export function save(hash) {
  try { storage()?.setItem(STORE, hash); } catch (e) { /* full or disabled: the URL still has it */ }
}

export function load() {
  try { return storage()?.getItem(STORE) || null; } catch (e) { return null; }
}

/** Keep a hull file's contents for reloads in this browser (small files only). */
export function saveHullFile(name, text) {
  try {
    if (text.length > 3_000_000) { storage()?.removeItem(HULLFILE); return false; }
    storage()?.setItem(HULLFILE, JSON.stringify({ name, text }));
    return true;
  } catch (e) { return false; }
}

export function loadHullFile(name) {
  try {
    const v = JSON.parse(storage()?.getItem(HULLFILE) || 'null');
    if (v && typeof v.name === 'string' && typeof v.text === 'string' && v.name === name) return v.text;
  } catch (e) { /* ignore */ }
  return null;
}

const RUN_SCHEMA = {
  t: 'obj', fields: {
    name: str(200), crest_position: { t: 'arr' }, dynamic_angle_deg: { t: 'arr' }, max_roll_deg: { t: 'arr' },
    capsized: { t: 'arr' }, t_moment_s: { t: 'arr' }, energy_balance_dynamic_angle_deg: numOpt, lever_m: numOpt,
  },
};

/** The kept sweep runs, checked (arrays of numbers/null/booleans of equal length). */
export function loadRuns() {
  try {
    const v = JSON.parse(storage()?.getItem(RUNS) || '[]');
    if (!Array.isArray(v)) return [];
    return v.slice(0, 12).filter((r) => {
      if (typeof r !== 'object' || r === null || typeof r.name !== 'string' || r.name.length > 200) return false;
      const n = Array.isArray(r.crest_position) ? r.crest_position.length : -1;
      if (n < 1 || n > 1001) return false;
      const okNum = (a, nullable) => Array.isArray(a) && a.length === n
        && a.every((x) => (nullable && x === null) || (typeof x === 'number' && Number.isFinite(x)));
      return okNum(r.crest_position, false) && okNum(r.dynamic_angle_deg, true)
        && Array.isArray(r.capsized) && r.capsized.length === n && r.capsized.every((x) => typeof x === 'boolean')
        && (r.energy_balance_dynamic_angle_deg === null || r.energy_balance_dynamic_angle_deg === undefined
          || Number.isFinite(r.energy_balance_dynamic_angle_deg));
    }).map((r) => {
      const out = {};
      for (const k of Object.keys(RUN_SCHEMA.fields)) if (k in r) out[k] = r[k];
      return out;
    });
  } catch (e) { return []; }
}

export function saveRuns(runs) {
  try { storage()?.setItem(RUNS, JSON.stringify(runs)); } catch (e) { /* ignore */ }
}
