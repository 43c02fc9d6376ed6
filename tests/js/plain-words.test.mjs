// Plain words everywhere (issue 29, point 4): every message class the core can give that
// names a field or an option (src/error.rs: `InvalidField`, `InvalidOption`, and the
// `Scenario` document errors) goes through the page's mapper (www/messages.js `explain`), and
// what the page would show may hold no field path, no option name, no flag and no backtick.
// The classes are read from the core's sources (every `Error::field` / `Error::option` call:
// its field or option and its reason, the `{…}` of a format string filled with a number) and
// from the core's schema (every field, with the range message `FieldSpec::check` gives).
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { loadCore, pageModule } from './core.mjs';
import { buildSchema } from '../../www/schema.js';

const here = path.dirname(fileURLToPath(import.meta.url));
const src = path.resolve(here, '../../src');
let hw, M, schema;

before(async () => {
  hw = await loadCore();
  M = await pageModule('messages.js');
  schema = buildSchema(hw.schema().fields);
  M.setSchemaFields(schema.byPath);
});

function rustFiles(dir) {
  return fs.readdirSync(dir, { withFileTypes: true }).flatMap((e) => {
    const p = path.join(dir, e.name);
    return e.isDirectory() ? rustFiles(p) : e.name.endsWith('.rs') ? [p] : [];
  });
}

/** The text of a call's arguments from `start` (just after its opening parenthesis). */
function callArgs(text, start) {
  let depth = 1;
  let i = start;
  let inStr = false;
  for (; i < text.length && depth > 0; i++) {
    const c = text[i];
    if (inStr) { if (c === '\\') i++; else if (c === '"') inStr = false; } else if (c === '"') inStr = true;
    else if (c === '(') depth++;
    else if (c === ')') depth--;
  }
  return text.slice(start, i - 1);
}

const literals = (args) => [...args.matchAll(/"((?:[^"\\]|\\.)*)"/g)].map((m) => m[1]);
const fill = (t) => t.replace(/\{[^}]*\}/g, '1').replace(/\\"/g, '"');

/**
 * Every `Error::field(…)` / `Error::option(…)` of the core: [kind, name, reason]. A name made
 * at run time (`format!("hull_spec.{field}")`) is expanded over the schema's fields of its
 * group; one held in a variable is left to the schema's and the options' walk below.
 */
function sourceClasses(paths) {
  const out = [];
  for (const file of rustFiles(src)) {
    const text = fs.readFileSync(file, 'utf8');
    for (const m of text.matchAll(/Error::(field|option)\(/g)) {
      const args = callArgs(text, m.index + m[0].length);
      const lits = literals(args);
      const direct = /^\s*&?(format!\(\s*)?"/.test(args);
      if (!direct || lits.length < 2) continue;
      const name = lits[0];
      const reason = fill(lits.slice(1).sort((a, b) => b.length - a.length)[0]);
      const names = name.includes('{')
        ? paths.filter((p) => p.startsWith(name.slice(0, name.indexOf('{'))))
        : [name];
      for (const n of names) out.push([m[1], n, reason, path.relative(src, file)]);
    }
  }
  return out;
}

/** The names a shown text may not carry: every schema path and every option the core names. */
function forbidden(text, names) {
  const bad = [];
  if (text.includes('`')) bad.push('a backtick');
  if (/(^|\s)--[a-z]/.test(text)) bad.push('a command-line flag');
  const snake = text.match(/\b[a-z]+(?:_[a-z0-9]+)+\b/g);
  if (snake) bad.push(`the code word(s) ${snake.join(', ')}`);
  for (const n of names) {
    if (!/[._]/.test(n)) continue; // a one-word option (seeds) is also a word of English
    const re = new RegExp(`(?<![\\w.])${n.replace(/[.*+?^${}()|[\]\\]/g, '\\$&')}(?![\\w])`);
    if (re.test(text)) bad.push(`the field path ${n}`);
  }
  return bad;
}

test('every core message that names a field or an option reaches the page in plain words', () => {
  const paths = schema.fields.map((f) => f.path);
  const classes = sourceClasses(paths);
  assert.ok(classes.length > 100, `found ${classes.length} message classes in the core's sources`);
  const messages = [];
  for (const [kind, name, reason, file] of classes) {
    const value = kind === 'field' && /null/.test(reason) ? 'null' : '1';
    messages.push([kind === 'field' ? `scenario field \`${name}\` = ${value}: ${reason}` : `option \`${name}\` = 1: ${reason}`, file]);
  }
  // The schema's own checks of every field (FieldSpec::check), through the core itself.
  for (const f of schema.fields) {
    if (f.kind !== 'number') continue;
    messages.push([`scenario field \`${f.path}\` = NaN: must be a finite number`, 'schema.rs']);
    const lo = f.min ? f.min.value - 1 : null;
    if (lo !== null) {
      let msg = null;
      try { hw.hydrostatics(JSON.parse(JSON.stringify(setAt({}, f.path, lo)))); } catch (e) { msg = e.message; }
      if (msg && msg.includes(`\`${f.path}\``)) messages.push([msg, 'the core (hydrostatics)']);
    }
  }
  // An option the command line names with the request field it sets.
  messages.push(['option `--crest (crest.to)` = 2: must be in (0, 1]', 'bin/heelwave.rs']);
  messages.push(['scenario: unknown field `lodaing`, expected one of `hull`, `mesh`, `loading`', 'error.rs']);
  const names = [...new Set([...paths, ...classes.map((c) => c[1]), ...Object.keys(M.WORDS)])];
  const failures = [];
  for (const [msg, file] of messages) {
    const { text } = M.explain(msg);
    const bad = forbidden(text, names);
    if (bad.length) failures.push(`${file}: ${msg}\n    → ${text}\n    has ${bad.join('; ')}`);
  }
  assert.deepEqual(failures, [], `${failures.length} of ${messages.length} messages`);
});

function setAt(o, p, v) {
  const parts = p.split('.');
  let x = o;
  for (const k of parts.slice(0, -1)) x = (x[k] ??= {});
  x[parts[parts.length - 1]] = v;
  return o;
}

test('every field of the schema has words of its own', () => {
  const missing = schema.fields.map((f) => f.path).filter((p) => !M.WORDS[p]);
  assert.deepEqual(missing, []);
});

test('ranges read as the schema bounds them, and the issue\'s examples read plainly', () => {
  const ex = (m) => M.explain(m).text;
  assert.equal(ex('scenario field `loading.kg_m` = -3: must be above the keel (positive)'), 'KG −3 m: must be above the keel (positive)');
  assert.equal(ex('scenario field `heeling` = {}: give heeling.lever_m or heeling.cause'), 'Heeling moment: give heeling lever or heeling cause');
  assert.equal(ex('scenario field `criteria.downflooding_angle_deg` = null: give criteria.downflooding_angle_deg in the scenario'),
    'Downflooding angle: give downflooding angle in the form');
  const omega = schema.byPath.get('wave.omega_rad_s');
  assert.ok(omega.min.exclusive && !omega.max.exclusive, 'ω is above its least and at most its largest');
  assert.match(ex(`scenario field \`wave.omega_rad_s\` = 0: must be between ${omega.min.value} and ${omega.max.value} rad/s`),
    new RegExp(`^Wave frequency ω 0 rad/s: must be above ${omega.min.value} and at most ${omega.max.value}`));
  assert.equal(ex('scenario field `omega.from` = 0: must be in (0, 10] rad/s'), 'Lowest frequency 0: must be above 0 and at most 10 rad/s');
});
