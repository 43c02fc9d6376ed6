//! Four lanes at a time: the transcendental work of [`wave_loads`](super::wave_loads) (the
//! per-vertex half-angle sin/cos and e^{−kZ/2}, the per-edge midpoint factor e^{−kζ}) on
//! `wide::f64x4`, which is two SSE2 registers natively on baseline x86-64 and two `simd128`
//! registers in WebAssembly built with `+simd128` (scalar arrays without it). The
//! polynomials, their coefficients and the order of every operation are those of
//! `fast_math`'s scalar functions, with no fused multiply-add, so each lane is bit-identical
//! to the scalar call (a test holds it); a chunk whose arguments leave a polynomial's range
//! (or are not finite) is done lane by lane by the scalar function, fallback included.
//! Negation is by the sign bit (`wide`'s `-x` is `0 − x`, which loses the sign of zero).
//! Depends on: `fast_math`, wide.

use crate::fast_math::{
    exp_near_zero, sin_cos_reduced, Exp11, Exp15, Exp9, SmallExp, COS_TAYLOR, EXP_TAYLOR, PIO2_1,
    PIO2_1T, SHIFT, SIN_TAYLOR,
};
use wide::{f64x4, CmpEq, CmpLe, CmpLt};

/// Lanes per vector.
pub(super) const LANES: usize = 4;

#[inline(always)]
fn splat(x: f64) -> f64x4 {
    f64x4::splat(x)
}

/// −x by the sign bit, lane by lane.
#[inline(always)]
fn neg(x: f64x4) -> f64x4 {
    x ^ splat(-0.0)
}

/// `fast_math::sin_cos_polynomial` on four lanes.
#[inline(always)]
fn sin_cos_polynomial(x: f64x4) -> (f64x4, f64x4) {
    let x2 = x * x;
    let x4 = x2 * x2;
    let x8 = x4 * x4;
    let ps = |c: &[f64], i: usize| splat(c[i]) + splat(c[i + 1]) * x2;
    let (s, k) = (&SIN_TAYLOR, &COS_TAYLOR);
    let sn = (ps(s, 0) + ps(s, 2) * x4) + (ps(s, 4) + ps(s, 6) * x4) * x8;
    let cs = (ps(k, 0) + ps(k, 2) * x4) + (ps(k, 4) + ps(k, 6) * x4) * x8 + splat(k[8]) * x8 * x8;
    (sn * x, cs)
}

/// [`sin_cos_reduced`] on four lanes: (sin x, cos x).
#[inline(always)]
pub(super) fn sin_cos_reduced4(x: f64x4) -> (f64x4, f64x4) {
    if !x.abs().cmp_lt(splat(1e5)).all() {
        // Some lane is large or not finite: std's sin_cos for it, as the scalar function does.
        let (mut s, mut c) = ([0.0; LANES], [0.0; LANES]);
        for (i, xi) in x.to_array().into_iter().enumerate() {
            (s[i], c[i]) = sin_cos_reduced(xi);
        }
        return (f64x4::new(s), f64x4::new(c));
    }
    let n = (x * splat(std::f64::consts::FRAC_2_PI) + splat(SHIFT)) - splat(SHIFT);
    let r = (x - n * splat(PIO2_1)) - n * splat(PIO2_1T);
    let (s, c) = sin_cos_polynomial(r);
    // The quadrant n mod 4 from m = n − 4 round(n/4), exact and in {−2, …, 2}: m ≡ n (mod 4).
    let m = n - ((n * splat(0.25) + splat(SHIFT)) - splat(SHIFT)) * splat(4.0);
    let (one, two) = (m.abs().cmp_eq(splat(1.0)), m.abs().cmp_eq(splat(2.0)));
    let (m_one, m_minus_one) = (m.cmp_eq(splat(1.0)), m.cmp_eq(splat(-1.0)));
    // Quadrants 0 … 3: (s, c), (c, −s), (−s, −c), (−c, s).
    let a = one.blend(c, s);
    let b = one.blend(s, c);
    let sin = (two | m_minus_one).blend(neg(a), a);
    let cos = (two | m_one).blend(neg(b), b);
    (sin, cos)
}

/// e^x of [`exp_near_zero`] on four lanes.
#[inline(always)]
pub(super) fn exp_near_zero4(x: f64x4) -> f64x4 {
    // Out of the polynomial's range (or NaN) in some lane: the scalar function lane by lane.
    if !x.abs().cmp_le(splat(0.5)).all() {
        return per_lane(x, exp_near_zero);
    }
    let c = &EXP_TAYLOR;
    let x2 = x * x;
    let x4 = x2 * x2;
    let x8 = x4 * x4;
    let p = |i: usize| splat(c[i]) + splat(c[i + 1]) * x;
    let q = |i: usize| p(i) + p(i + 2) * x2;
    let lo = q(0) + q(4) * x4;
    let hi = q(8) + q(12) * x4;
    lo + hi * x8
}

/// `f` lane by lane.
#[inline(always)]
fn per_lane(x: f64x4, f: fn(f64) -> f64) -> f64x4 {
    let mut v = x.to_array();
    for vi in &mut v {
        *vi = f(*vi);
    }
    f64x4::new(v)
}

/// The midpoint exponential of `fast_math::SmallExp` on four lanes, same polynomial.
pub(super) trait LaneExp: SmallExp {
    fn exp4(x: f64x4) -> f64x4;
}

impl LaneExp for Exp9 {
    #[inline(always)]
    fn exp4(x: f64x4) -> f64x4 {
        let c = &EXP_TAYLOR;
        let x2 = x * x;
        let x4 = x2 * x2;
        let p = |i: usize| splat(c[i]) + splat(c[i + 1]) * x;
        (p(0) + p(2) * x2) + (p(4) + p(6) * x2) * x4 + p(8) * (x4 * x4)
    }
}

impl LaneExp for Exp11 {
    #[inline(always)]
    fn exp4(x: f64x4) -> f64x4 {
        let c = &EXP_TAYLOR;
        let x2 = x * x;
        let x4 = x2 * x2;
        let p = |i: usize| splat(c[i]) + splat(c[i + 1]) * x;
        let q = |i: usize| p(i) + p(i + 2) * x2;
        q(0) + q(4) * x4 + q(8) * (x4 * x4)
    }
}

impl LaneExp for Exp15 {
    #[inline(always)]
    fn exp4(x: f64x4) -> f64x4 {
        exp_near_zero4(x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fast_math::sin_cos_reduced;

    fn bits(v: f64x4) -> [u64; 4] {
        v.to_array().map(f64::to_bits)
    }

    #[test]
    fn lanes_are_bit_identical_to_the_scalar_functions() {
        // Phases of every quadrant, signed zeros, both sides of the polynomials' ranges,
        // the large-argument and non-finite fallbacks.
        let mut xs: Vec<f64> = (0..4000)
            .map(|i| (i as f64 * 0.618_033_988_75 - 1234.5) * 0.37)
            .collect();
        xs.extend([
            0.0,
            -0.0,
            0.5,
            -0.5,
            0.5000001,
            1e5,
            -2e6,
            f64::NAN,
            f64::INFINITY,
        ]);
        xs.extend((0..400).map(|i| (i as f64 - 200.0) * 0.003));
        while xs.len() % LANES != 0 {
            xs.push(0.25);
        }
        for ch in xs.chunks(LANES) {
            let x = f64x4::new([ch[0], ch[1], ch[2], ch[3]]);
            let (s, c) = sin_cos_reduced4(x);
            let want: Vec<(f64, f64)> = ch.iter().map(|&v| sin_cos_reduced(v)).collect();
            assert_eq!(
                bits(s),
                want.iter().map(|w| w.0.to_bits()).collect::<Vec<_>>()[..]
            );
            assert_eq!(
                bits(c),
                want.iter().map(|w| w.1.to_bits()).collect::<Vec<_>>()[..]
            );
            let small = x * splat(1e-3);
            let e: Vec<u64> = small
                .to_array()
                .iter()
                .map(|&v| exp_near_zero(v).to_bits())
                .collect();
            assert_eq!(bits(exp_near_zero4(small))[..], e[..], "{ch:?}");
            let e: Vec<u64> = x
                .to_array()
                .iter()
                .map(|&v| exp_near_zero(v).to_bits())
                .collect();
            let got = bits(exp_near_zero4(x));
            for (g, w) in got.iter().zip(&e) {
                // NaN lanes: any NaN.
                assert!(g == w || (f64::from_bits(*g).is_nan() && f64::from_bits(*w).is_nan()));
            }
            for (r, f4, f1) in [
                (
                    Exp9::RANGE,
                    Exp9::exp4 as fn(f64x4) -> f64x4,
                    Exp9::exp as fn(f64) -> f64,
                ),
                (Exp11::RANGE, Exp11::exp4, Exp11::exp),
                (0.5, Exp15::exp4, Exp15::exp),
            ] {
                let v = small * splat(r * 1e3 / 1234.5);
                let want: Vec<u64> = v.to_array().iter().map(|&u| f1(u).to_bits()).collect();
                assert_eq!(bits(f4(v))[..], want[..]);
            }
        }
    }
}
