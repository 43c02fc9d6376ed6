// The scenario schema as the core exports it (`schema()` of the wasm module, src/schema.rs):
// one flat list of fields {path, kind, unit, min, max, optional, choices, default,
// description}. This module turns it into what the page needs: a tree to check untrusted
// JSON against (links, localStorage), the default scenario, and the range check of one number
// with a message that gives the limit. Nothing here lists a field by hand: a field the core
// adds is carried by links and checked without a change to the page.
// Pure functions, no DOM: unit-tested in Node (tests/js/schema.test.mjs).

/** Longest text a link may carry in a text field (a hull name; file contents never go in links). */
export const LINK_TEXT_MAX = 200;

/**
 * Build the page's view of the core's field list: `byPath` (path → field), `tree` (the nested
 * shape for `clean`), `defaults` (the default scenario, `wave` null: still water),
 * `waveDefaults` (the fields of `wave` at their defaults, for a page that starts in a wave)
 * and `seaDefaults` (those of `sea_state`, for the sea-state choice).
 */
export function buildSchema(fields) {
  if (!Array.isArray(fields) || fields.length === 0) throw new Error('the core gave no schema fields');
  const byPath = new Map();
  const tree = { t: 'obj', fields: {} };
  for (const f of fields) {
    byPath.set(f.path, f);
    const parts = f.path.split('.');
    let node = tree;
    for (const p of parts.slice(0, -1)) {
      node.fields[p] ??= { t: 'obj', fields: {} };
      node = node.fields[p];
    }
    const leaf = parts[parts.length - 1];
    const prev = node.fields[leaf];
    node.fields[leaf] = nodeOf(f, prev);
  }
  const defaults = {};
  for (const f of fields) {
    if (f.kind === 'object') continue;
    setAt(defaults, f.path, f.default === undefined ? null : structuredClone(f.default));
  }
  const waveDefaults = defaults.wave ?? null;
  const seaDefaults = defaults.sea_state ?? null;
  for (const f of fields) if (f.kind === 'object') setAt(defaults, f.path, f.default ?? null);
  return { fields, byPath, tree, defaults, waveDefaults, seaDefaults };
}

function nodeOf(f, prev) {
  const nullable = !!f.optional;
  switch (f.kind) {
    case 'number': return { t: 'num', nullable, field: f };
    case 'text': return { t: 'str', nullable, max: LINK_TEXT_MAX, field: f };
    case 'choice': return { t: 'enum', nullable, values: f.choices, field: f };
    case 'object': return { t: 'obj', nullable, fields: prev?.fields ?? {}, field: f };
    // A list of objects (`sea_state.components`): each entry is checked against the core's
    // `items` (the entry's own fields, in range; one the entry must give has a null default).
    case 'list': {
      const items = {};
      for (const it of f.items ?? []) items[it.path] = nodeOf(it);
      const required = (f.items ?? []).filter((it) => !it.optional && it.default === null).map((it) => it.path);
      return { t: 'list', nullable, field: f, items, required };
    }
    case 'boolean': return { t: 'bool', nullable, field: f };
    default: throw new Error(`schema field ${f.path}: unknown kind ${f.kind}`);
  }
}

/** Set `obj.a.b.c = v` for the path `a.b.c`, making the objects on the way. */
export function setAt(obj, path, v) {
  const parts = path.split('.');
  let o = obj;
  for (const p of parts.slice(0, -1)) {
    if (o[p] === null || typeof o[p] !== 'object') o[p] = {};
    o = o[p];
  }
  o[parts[parts.length - 1]] = v;
}

/** The value at `a.b.c` of `obj`, or undefined. */
export function getAt(obj, path) {
  let o = obj;
  for (const p of path.split('.')) {
    if (o === null || typeof o !== 'object' || !Object.prototype.hasOwnProperty.call(o, p)) return undefined;
    o = o[p];
  }
  return o;
}

const formats = new Map();
/**
 * `v.toLocaleString('en-GB', {minimumFractionDigits: min, maximumFractionDigits: max})`,
 * the same text, from one Intl.NumberFormat per pair of digits: toLocaleString makes a new
 * formatter on every call, which the page's start paid some thousand times.
 */
export function formatEnGb(v, min, max) {
  const key = `${min}/${max}`;
  let f = formats.get(key);
  if (!f) {
    f = new Intl.NumberFormat('en-GB', { ...(min === null ? {} : { minimumFractionDigits: min }), maximumFractionDigits: max });
    formats.set(key, f);
  }
  return f.format(v);
}

/** A number as a person reads it in a limit: 10000000 → "10,000,000", 1e-12 → "1e-12". */
export function fmtLimit(v) {
  if (v !== 0 && Math.abs(v) < 1e-3) return String(v);
  if (Math.abs(v) >= 1e9) return v.toExponential().replace('e+', 'e');
  return formatEnGb(v, null, 6);
}

/** The range of a number field in words: "above 0 and at most 10,000,000 t". */
export function rangeText(f, unit = f.unit) {
  const u = unit ? ` ${unit}` : '';
  const lo = f.min ? `${f.min.exclusive ? 'above' : 'at least'} ${fmtLimit(f.min.value)}` : null;
  const hi = f.max ? `${f.max.exclusive ? 'below' : 'at most'} ${fmtLimit(f.max.value)}` : null;
  if (lo && hi) return `${lo} and ${hi}${u}`;
  return `${lo || hi || 'any number'}${u}`;
}

/** Whether `v` is inside the field's range (finite, and within min and max). */
/** The most entries a list in a link may have (the core's own limit is `sea_state.components`'). */
export const LIST_MAX = 2000;

export function inRange(f, v) {
  if (typeof v !== 'number' || !Number.isFinite(v)) return false;
  if (f.min && (f.min.exclusive ? !(v > f.min.value) : !(v >= f.min.value))) return false;
  if (f.max && (f.max.exclusive ? !(v < f.max.value) : !(v <= f.max.value))) return false;
  return true;
}

/**
 * Check `value` against a node of `tree`; returns the clean value (undefined when dropped)
 * and pushes what was dropped, with its dotted path, onto `notes`. Unknown fields are dropped;
 * numbers out of the core's range are dropped with the range.
 */
export function clean(value, node, path, notes) {
  const at = path || 'scenario';
  if (value === null && node.nullable) return null;
  switch (node.t) {
    case 'num':
      if (typeof value !== 'number' || !Number.isFinite(value)) { notes.push(`${at}: not a number, ignored`); return undefined; }
      if (node.field && !inRange(node.field, value)) {
        notes.push(`${at} = ${fmtLimit(value)}: must be ${rangeText(node.field)}, ignored`); return undefined;
      }
      return value;
    case 'bool':
      if (typeof value === 'boolean') return value;
      notes.push(`${at}: not true/false, ignored`); return undefined;
    case 'str':
      if (typeof value === 'string' && value.length <= node.max) return value;
      notes.push(`${at}: not a short text, ignored`); return undefined;
    case 'list': {
      if (!Array.isArray(value) || value.length > LIST_MAX) { notes.push(`${at}: not a list of at most ${LIST_MAX} entries, ignored`); return undefined; }
      const out = [];
      value.forEach((e, i) => {
        const entry = clean(e, { t: 'obj', nullable: false, fields: node.items }, `${at}[${i}]`, notes);
        if (entry === undefined) return;
        const missing = node.required.filter((k) => typeof entry[k] !== 'number');
        if (missing.length) { notes.push(`${at}[${i}]: no ${missing.join(', ')}, entry ignored`); return; }
        out.push(entry);
      });
      return out;
    }
    case 'enum':
      if (node.values.includes(value)) return value;
      notes.push(`${at}: must be one of ${node.values.join(', ')}, ignored`); return undefined;
    case 'obj': {
      if (typeof value !== 'object' || value === null || Array.isArray(value)) {
        notes.push(`${at}: not an object, ignored`); return undefined;
      }
      const out = {};
      for (const key of Object.keys(value)) {
        const p = path ? `${path}.${key}` : key;
        if (!Object.prototype.hasOwnProperty.call(node.fields, key)) { notes.push(`unknown field \`${p}\` ignored`); continue; }
        const v = clean(value[key], node.fields[key], p, notes);
        if (v !== undefined) out[key] = v;
      }
      return out;
    }
    default: return undefined;
  }
}

/** `a` with `b` written over it, objects merged key by key (arrays and null replace). */
export function deepMerge(a, b) {
  if (b === undefined) return structuredClone(a);
  if (b === null || typeof b !== 'object' || Array.isArray(b)) return structuredClone(b);
  const out = a && typeof a === 'object' && !Array.isArray(a) ? structuredClone(a) : {};
  for (const k of Object.keys(b)) out[k] = deepMerge(out[k], b[k]);
  return out;
}
