// The page's functions are of a readable size (issue 25, point 5): none over 80 lines. A
// function is found by its declaration (`function name(`, `name(…) {` methods, or
// `const name = (…) => {` / `= function`) and ends at the first line, below it, that closes
// its brace at the declaration's indentation (the page's style, kept by this test).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const www = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../../www');
export const MAX_LINES = 80;

/** [file:line name, lines] of every function of `text` over `max` lines. */
export function longFunctions(file, text, max = MAX_LINES) {
  const lines = text.split('\n');
  const out = [];
  const decl = /^(\s*)(?:export\s+)?(?:async\s+)?(?:function\s*\*?\s*([\w$]+)\s*\(|(?:const|let)\s+([\w$]+)\s*=\s*(?:async\s*)?(?:\([^)]*\)|[\w$]+)\s*=>\s*\{\s*$|(?:const|let)\s+([\w$]+)\s*=\s*(?:async\s+)?function\b|([\w$]+)\s*\([^)]*\)\s*\{\s*$)/;
  lines.forEach((line, i) => {
    const m = decl.exec(line);
    if (!m || /^\s*(if|for|while|switch|catch|return)\b/.test(line)) return;
    if (!line.trimEnd().endsWith('{')) return; // a one-line function, or its body starts on a later line
    const indent = m[1];
    const name = m[2] || m[3] || m[4] || m[5];
    for (let j = i + 1; j < lines.length; j++) {
      if (lines[j].startsWith(`${indent}}`)) {
        const n = j - i + 1;
        if (n > max) out.push([`${file}:${i + 1} ${name}`, n]);
        return;
      }
    }
  });
  return out;
}

test('no function of the page is over 80 lines', () => {
  const long = [];
  for (const f of fs.readdirSync(www).filter((n) => n.endsWith('.js'))) {
    long.push(...longFunctions(f, fs.readFileSync(path.join(www, f), 'utf8')));
  }
  assert.deepEqual(long, []);
});

test('the size check finds a long function', () => {
  const body = Array.from({ length: 85 }, (_, i) => `  x += ${i};`).join('\n');
  assert.deepEqual(longFunctions('t.js', `export function big() {\n${body}\n}\n`), [['t.js:1 big', 87]]);
  assert.deepEqual(longFunctions('t.js', `const small = () => {\n  x();\n};\n`), []);
});
