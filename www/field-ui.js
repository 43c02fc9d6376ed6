// A form field made from the core's schema, on the DOM: the label (with its hint and the
// field's description as a tooltip), an input with its unit, a select for a choice or a
// checkbox for a boolean, and the message line under it. The officer's fields
// (officer-ui.js) and the sea state's (sea-ui.js) are made here, each with its own words.
// Only textContent reaches the page.
import { session } from './session.js';
import { rangeText } from './schema.js';
import { fieldId } from './officer.js';

/** The schema's field at `path` (throws if the core has none: the page and core disagree). */
export function schemaSpec(path) {
  const f = session.schema.byPath.get(path);
  if (!f) throw new Error(`the core's schema has no field ${path}`);
  return f;
}

/**
 * The field at `path` with the page's `words`: `label` and `hint` (text), `choice(value)`
 * (an option's text), `inputMode` of a number ('decimal' unless given) and `absent` (the
 * placeholder of an optional field without a default).
 */
export function schemaField(path, words) {
  const f = schemaSpec(path);
  const id = fieldId(path);
  const text = words.label || path;
  const div = document.createElement('div');
  div.className = 'field';
  div.id = `f-${id}`;
  if (f.kind === 'boolean') {
    div.className = 'field check-field';
    const label = document.createElement('label');
    label.className = 'check';
    const cb = document.createElement('input');
    cb.type = 'checkbox'; cb.id = id;
    label.append(cb, ` ${text}`);
    label.title = f.description;
    div.append(label);
    return div;
  }
  const label = document.createElement('label');
  label.htmlFor = id;
  label.textContent = text;
  if (words.hint) { const h = document.createElement('span'); h.className = 'hint'; h.textContent = ` ${words.hint}`; label.append(h); }
  label.title = f.description;
  const msg = document.createElement('p');
  msg.className = 'msg'; msg.id = `${id}-msg`;
  if (f.kind === 'choice') {
    const sel = document.createElement('select');
    sel.id = id; sel.setAttribute('aria-describedby', msg.id);
    for (const c of f.choices) { const o = document.createElement('option'); o.value = c; o.textContent = words.choice?.(c) || c; sel.append(o); }
    div.append(label, sel, msg);
    return div;
  }
  const iu = document.createElement('div');
  iu.className = 'iu';
  const input = document.createElement('input');
  input.id = id; input.inputMode = words.inputMode || 'decimal';
  input.setAttribute('aria-describedby', msg.id);
  input.placeholder = f.default != null ? String(f.default) : (f.optional ? words.absent : '');
  input.title = `${f.description} (${rangeText(f)})`;
  const unit = document.createElement('span');
  unit.className = 'unit'; unit.textContent = f.unit || '–';
  iu.append(input, unit);
  div.append(label, iu, msg);
  return div;
}
