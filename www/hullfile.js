// Hull files dropped on or chosen in the page: STL (ASCII; binary STL is converted to ASCII
// text here, since the scenario's `hull` field carries the file contents as a string), WAMIT
// GDF and .hull.json. The contents stay in the page; nothing is uploaded.

export const MAX_BYTES = 20 * 1024 * 1024;
/** Binary STL grows about 5× as ASCII text: keep the converted text within reason. */
export const MAX_BINARY_FACETS = 200_000;

/** True when the bytes are a binary STL: 80-byte header, facet count, 50 bytes a facet. */
export function isBinaryStl(buf) {
  if (buf.byteLength < 84) return false;
  const n = new DataView(buf).getUint32(80, true);
  return 84 + 50 * n === buf.byteLength;
}

function f(v) {
  if (!Number.isFinite(v)) throw new Error('the binary STL holds a number that is not finite');
  return String(Number(v.toPrecision(9)));
}

/** Convert a binary STL to the ASCII STL text the core reads. */
export function binaryStlToAscii(buf, name = 'hull') {
  const dv = new DataView(buf);
  const n = dv.getUint32(80, true);
  if (n > MAX_BINARY_FACETS) {
    throw new Error(`${name}: a binary STL of ${n} facets is more than this page converts (${MAX_BINARY_FACETS}); give a coarser mesh`);
  }
  const out = ['solid converted\n'];
  for (let i = 0; i < n; i++) {
    const o = 84 + 50 * i;
    const r = (k) => dv.getFloat32(o + 4 * k, true);
    out.push(` facet normal ${f(r(0))} ${f(r(1))} ${f(r(2))}\n  outer loop\n`);
    for (let v = 1; v <= 3; v++) out.push(`   vertex ${f(r(3 * v))} ${f(r(3 * v + 1))} ${f(r(3 * v + 2))}\n`);
    out.push('  endloop\n endfacet\n');
  }
  out.push('endsolid converted\n');
  return out.join('');
}

/**
 * Read a File into {name, text, note}: checks the size and the format by name and contents.
 * Throws an Error with a message for the user.
 */
export async function readHullFile(file) {
  const name = file.name || 'hull file';
  if (file.size > MAX_BYTES) {
    throw new Error(`${name} is ${(file.size / 1048576).toFixed(1)} MB: hull files up to 20 MB are accepted`);
  }
  if (file.size === 0) throw new Error(`${name} is empty`);
  const lower = name.toLowerCase();
  if (!/\.(stl|gdf|json)$/.test(lower)) {
    throw new Error(`${name}: give an .stl (ASCII or binary), .gdf or .hull.json file`);
  }
  const buf = await file.arrayBuffer();
  if (lower.endsWith('.stl') && isBinaryStl(buf)) {
    const n = new DataView(buf).getUint32(80, true);
    return { name, text: binaryStlToAscii(buf, name), note: `${name}: binary STL of ${n} facets, converted to ASCII in the page` };
  }
  let text;
  try {
    text = new TextDecoder('utf-8', { fatal: true }).decode(buf);
  } catch (e) {
    throw new Error(`${name}: not text, and not a binary STL (80-byte header, facet count, 50 bytes a facet)`);
  }
  if (lower.endsWith('.stl') && !/^\s*solid/.test(text)) {
    throw new Error(`${name}: an ASCII STL starts with "solid"`);
  }
  if (lower.endsWith('.json')) {
    try { JSON.parse(text); } catch (e) { throw new Error(`${name}: not valid JSON (${e.message})`); }
  }
  return { name, text, note: null };
}
