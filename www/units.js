// The form's unit conversions. Wave frequency, period and length convert through the core's
// own functions (the wasm module's periodOfOmega, omegaOfPeriod, wavelengthOfOmega,
// omegaOfWavelength: deep water, λ = 2π g/ω²), so the page and the core cannot disagree; the
// knot is exact by definition (1852 m per hour). A range of the core's field is turned into
// the unit the user types in by the same conversions (`convertRange`). The heading's words
// (`headingWords`) are labels of the angle, as the core's own.
// No DOM: unit-tested in Node with the module loaded (tests/js/units.test.mjs).
import { fmtLimit } from './schema.js';

/** One knot in m/s (exact: the international nautical mile, 1852 m, per hour). */
export const KNOT = 1852 / 3600;

/** The wave conversions over a loaded core `hw` (the module's namespace). */
export function waveUnits(hw) {
  return {
    /** ω (rad/s) of a wave given `by` 'omega' (rad/s), 'period' (s) or 'length' (m). */
    omegaOf(by, v, g) {
      if (by === 'omega') return v;
      if (by === 'period') return hw.omegaOfPeriod(v);
      if (by === 'length') return hw.omegaOfWavelength(v, g);
      throw new Error(`unknown wave quantity ${by}`);
    },
    /** The value `by` 'omega', 'period' or 'length' of a wave of frequency ω (rad/s). */
    valueOf(by, omega, g) {
      if (by === 'omega') return omega;
      if (by === 'period') return hw.periodOfOmega(omega);
      if (by === 'length') return hw.wavelengthOfOmega(omega, g);
      throw new Error(`unknown wave quantity ${by}`);
    },
    /** Deep-water wave length λ (m) of ω (rad/s). */
    lengthOf(omega, g) { return hw.wavelengthOfOmega(omega, g); },
    periodOf(omega) { return hw.periodOfOmega(omega); },
  };
}

/**
 * A field's range (`{min, max}` bounds of the core's schema) in another unit: `to` maps the
 * field's value to the typed one (monotone; a decreasing map swaps the ends). Returns
 * `{min, max}` bounds like the schema's, or null ends where the map is not defined.
 */
export function convertRange(field, to) {
  const map = (b) => {
    if (!b) return null;
    try {
      const v = to(b.value);
      return Number.isFinite(v) ? { value: v, exclusive: b.exclusive } : null;
    } catch (e) { return null; }
  };
  const lo = map(field.min);
  const hi = map(field.max);
  // Which way the map runs, from two points inside the range.
  const a = field.min?.value;
  const b = field.max?.value;
  const [x1, x2] = a !== undefined && b !== undefined ? [a + (b - a) / 3, a + (2 * (b - a)) / 3]
    : a !== undefined ? [a + 1, a + 2] : b !== undefined ? [b - 2, b - 1] : [1, 2];
  let decreasing = false;
  try { decreasing = to(x2) < to(x1); } catch (e) { /* taken as increasing */ }
  return decreasing ? { min: hi, max: lo } : { min: lo, max: hi };
}

/** A converted range in words, e.g. "above 1.26 and at most 126 s" (3 significant digits). */
export function convertedRangeText(range, unit) {
  const r = (b) => fmtLimit(Number(b.value.toPrecision(3)));
  const u = unit ? ` ${unit}` : '';
  if (range.min && range.max) {
    return `${range.min.exclusive ? 'above' : 'at least'} ${r(range.min)} and ${range.max.exclusive ? 'below' : 'at most'} ${r(range.max)}${u}`;
  }
  if (range.min) return `${range.min.exclusive ? 'above' : 'at least'} ${r(range.min)}${u}`;
  if (range.max) return `${range.max.exclusive ? 'below' : 'at most'} ${r(range.max)}${u}`;
  return 'a number';
}

/**
 * The heading `deg` (deg) in words for captions and legends, with `short` the one-word form
 * of a head or following sea ("head", "following"): a label, folded to (−180°, 180°] as the
 * core's own words are; an angle without a name of its own is given as a number.
 */
export function headingWords(deg, short = false) {
  let d = Number(deg ?? 180) % 360;
  if (d > 180) d -= 360;
  if (d <= -180) d += 360;
  if (d === 180) return short ? 'head' : 'head sea';
  if (d === 0) return short ? 'following' : 'following sea';
  const side = d > 0 ? 'starboard' : 'port';
  const a = Math.abs(d);
  const kind = a === 90 ? 'beam sea' : a === 135 ? 'bow quartering sea' : a === 45 ? 'stern quartering sea' : null;
  return kind ? `${kind} from ${side}` : `sea at heading ${Number(d.toPrecision(12))}°`;
}
