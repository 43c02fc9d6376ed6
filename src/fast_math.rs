//! Fast maths for the hot loops of the pressure integral: e^x and (sin x, cos x) by fixed
//! Taylor polynomials on the small arguments the lean wave path meets, with std's functions
//! as the fallback outside their ranges, and a Cody–Waite reduction for the per-vertex wave
//! phase. Written out (instead of calling std or a libm crate) because these polynomials
//! inline into the loops and are several times cheaper than full-range functions, most of
//! all in WebAssembly, where `exp` and `sin_cos` are software; each is held to std within a
//! few ulp by the tests below.
//! Depends on: nothing but std.

/// e^x by its Taylor polynomial of degree 15 where |x| ≤ 1/2 (truncation below 1e-18 of the
/// value), std's `exp` elsewhere. Written out because the arguments of `pressure::wave_loads` are
/// nearly always small (k ζ ≤ π/7 at the breaking limit, e^{−kZ/2} over a hull's depth) and
/// this fixed polynomial inlines into the loops, several times cheaper than a full-range exp
/// (most of all in WebAssembly, where `exp` is software).
#[inline(always)]
pub fn exp_near_zero(x: f64) -> f64 {
    if x.abs() > 0.5 {
        return x.exp();
    }
    // Σ x^n/n!, n ≤ 15, by Estrin's scheme: pairs, then pairs of pairs, so the chain of
    // dependent multiplications is 5 deep instead of Horner's 15 (the loop is latency-bound).
    const C: [f64; 16] = EXP_TAYLOR;
    let x2 = x * x;
    let x4 = x2 * x2;
    let x8 = x4 * x4;
    let p = |i: usize| C[i] + C[i + 1] * x;
    let q = |i: usize| p(i) + p(i + 2) * x2;
    let lo = q(0) + q(4) * x4;
    let hi = q(8) + q(12) * x4;
    lo + hi * x8
}

/// The Taylor coefficients 1/n! of e^x, n = 0 … 15 (also read by `pressure::lanes`).
pub(crate) const EXP_TAYLOR: [f64; 16] = [
    1.0,
    1.0,
    0.5,
    1.0 / 6.0,
    1.0 / 24.0,
    1.0 / 120.0,
    1.0 / 720.0,
    1.0 / 5_040.0,
    1.0 / 40_320.0,
    1.0 / 362_880.0,
    1.0 / 3_628_800.0,
    1.0 / 39_916_800.0,
    1.0 / 479_001_600.0,
    1.0 / 6_227_020_800.0,
    1.0 / 87_178_291_200.0,
    1.0 / 1_307_674_368_000.0,
];

/// e^x on a range |x| ≤ `RANGE` known before the loop: the midpoint factor e^{−kζ} of
/// `pressure::wave_loads` has |kζ| ≤ k a, so a call picks the shortest polynomial exact to
/// round-off on its wave's range once, and the loops carry no branch for it. Fewer terms matter
/// most in WebAssembly, where every coefficient is materialised as an immediate in the loop.
pub(crate) trait SmallExp {
    /// Largest |x| (rad·m/m) for which the truncation stays below 2e-17 of the value.
    const RANGE: f64;
    fn exp(x: f64) -> f64;
}

/// Degree 9: truncation x¹⁰/10! e^{|x|} ≤ 2.8e-17 at |x| = 0.1 (H/λ up to 1/31).
pub(crate) struct Exp9;
/// Degree 11: truncation x¹²/12! e^{|x|} ≤ 3.3e-17 at |x| = 0.22 (H/λ up to 1/14).
pub(crate) struct Exp11;
/// Degree 15 with the std fallback ([`exp_near_zero`]): any steepness.
pub(crate) struct Exp15;

impl SmallExp for Exp9 {
    const RANGE: f64 = 0.1;
    #[inline(always)]
    fn exp(x: f64) -> f64 {
        const C: [f64; 16] = EXP_TAYLOR;
        let x2 = x * x;
        let x4 = x2 * x2;
        let p = |i: usize| C[i] + C[i + 1] * x;
        (p(0) + p(2) * x2) + (p(4) + p(6) * x2) * x4 + p(8) * (x4 * x4)
    }
}

impl SmallExp for Exp11 {
    const RANGE: f64 = 0.22;
    #[inline(always)]
    fn exp(x: f64) -> f64 {
        const C: [f64; 16] = EXP_TAYLOR;
        let x2 = x * x;
        let x4 = x2 * x2;
        let p = |i: usize| C[i] + C[i + 1] * x;
        let q = |i: usize| p(i) + p(i + 2) * x2;
        q(0) + q(4) * x4 + q(8) * (x4 * x4)
    }
}

impl SmallExp for Exp15 {
    const RANGE: f64 = f64::INFINITY;
    #[inline(always)]
    fn exp(x: f64) -> f64 {
        exp_near_zero(x)
    }
}

/// (sin x, cos x) by Taylor polynomials (degrees 15 and 16, truncation below 1e-16) where
/// |x| ≤ π/4, std's `sin_cos` elsewhere; used for the small phase steps along an edge in
/// `pressure::wave_loads`, for the same reason as [`exp_near_zero`].
#[inline(always)]
pub fn sin_cos_near_zero(x: f64) -> (f64, f64) {
    if x.abs() > std::f64::consts::FRAC_PI_4 {
        return x.sin_cos();
    }
    sin_cos_polynomial(x)
}

/// fdlibm's pio2_1 (the first 33 bits of π/2) and pio2_1t (π/2 − pio2_1), by their bits: the
/// two-part π/2 of [`sin_cos_reduced`] (also read by `pressure::lanes`).
pub(crate) const PIO2_1: f64 = f64::from_bits(0x3FF9_21FB_5440_0000);
pub(crate) const PIO2_1T: f64 = f64::from_bits(0x3DD0_B461_1A62_6331);
/// Nearest integer by the 1.5·2^52 shift, (x + SHIFT) − SHIFT (exact for |x| < 2^51; ties to
/// even, which the reduction does not care about): `f64::round` is a libm call on baseline
/// x86-64 and in WebAssembly's code generation, a measurable share of the integral.
pub(crate) const SHIFT: f64 = 6_755_399_441_055_744.0;

/// (sin x, cos x) for any |x| < 1e5 rad: Cody–Waite reduction by π/2 (fdlibm's two-part
/// constant, 33 + 53 bits, exact products for |n| < 2^20) onto |r| ≤ π/4 and the polynomials
/// of [`sin_cos_near_zero`]; std's `sin_cos` beyond. Within 2 ulp of std (a test holds it);
/// written out for the per-vertex wave phase of `pressure::wave_loads`, where std's call was a
/// tenth of the integral natively and more in WebAssembly.
#[inline(always)]
pub fn sin_cos_reduced(x: f64) -> (f64, f64) {
    if x.is_nan() || x.abs() >= 1e5 {
        return x.sin_cos();
    }
    let n = (x * std::f64::consts::FRAC_2_PI + SHIFT) - SHIFT;
    let r = (x - n * PIO2_1) - n * PIO2_1T;
    let (s, c) = sin_cos_polynomial(r);
    match (n as i64) & 3 {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    }
}

/// sin x = x Σ S_n (x²)^n, S_n = (−1)^n/(2n+1)!, n ≤ 7 (also read by `pressure::lanes`).
pub(crate) const SIN_TAYLOR: [f64; 8] = [
    1.0,
    -1.0 / 6.0,
    1.0 / 120.0,
    -1.0 / 5_040.0,
    1.0 / 362_880.0,
    -1.0 / 39_916_800.0,
    1.0 / 6_227_020_800.0,
    -1.0 / 1_307_674_368_000.0,
];
/// cos x = Σ K_n (x²)^n, K_n = (−1)^n/(2n)!, n ≤ 8 (also read by `pressure::lanes`).
pub(crate) const COS_TAYLOR: [f64; 9] = [
    1.0,
    -0.5,
    1.0 / 24.0,
    -1.0 / 720.0,
    1.0 / 40_320.0,
    -1.0 / 3_628_800.0,
    1.0 / 479_001_600.0,
    -1.0 / 87_178_291_200.0,
    1.0 / 20_922_789_888_000.0,
];

/// Taylor polynomials of sin and cos for |x| ≤ π/4 (Estrin's scheme in x²).
#[inline(always)]
fn sin_cos_polynomial(x: f64) -> (f64, f64) {
    let x2 = x * x;
    let x4 = x2 * x2;
    let x8 = x4 * x4;
    const S: [f64; 8] = SIN_TAYLOR;
    const K: [f64; 9] = COS_TAYLOR;
    let ps = |c: &[f64], i: usize| c[i] + c[i + 1] * x2;
    let sn = (ps(&S, 0) + ps(&S, 2) * x4) + (ps(&S, 4) + ps(&S, 6) * x4) * x8;
    let cs = (ps(&K, 0) + ps(&K, 2) * x4) + (ps(&K, 4) + ps(&K, 6) * x4) * x8 + K[8] * x8 * x8;
    (sn * x, cs)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn small_argument_polynomials_match_std_to_round_off() {
        for i in -1200..=1200 {
            let x = i as f64 / 1000.0; // −1.2 … 1.2: the polynomials and the fallbacks
            let e = exp_near_zero(x);
            assert!(
                (e - x.exp()).abs() <= 4.0 * f64::EPSILON * x.exp(),
                "exp({x})"
            );
            let (s, c) = sin_cos_near_zero(x);
            assert!((s - x.sin()).abs() <= 4.0 * f64::EPSILON, "sin({x})");
            assert!((c - x.cos()).abs() <= 4.0 * f64::EPSILON, "cos({x})");
        }
        // The midpoint exponentials on their ranges (and the degree-15 one to 1/2).
        for (range, f) in [
            (Exp9::RANGE, Exp9::exp as fn(f64) -> f64),
            (Exp11::RANGE, Exp11::exp),
            (0.5, Exp15::exp),
        ] {
            for i in -1000..=1000 {
                let x = range * i as f64 / 1000.0;
                let rel = (f(x) - x.exp()).abs() / x.exp();
                assert!(rel <= 2.0 * f64::EPSILON, "exp({x}) on ±{range}: {rel:e}");
            }
        }
        // The reduced sin/cos over the phases a run meets (|x| up to 1e4 rad) and beyond.
        let mut worst: f64 = 0.0;
        for i in 0..200_000 {
            let x = (i as f64 * 0.618_033_988_75 - 61_803.4) * 0.17; // ±1.05e4, irregular
            let (s, c) = sin_cos_reduced(x);
            worst = worst.max((s - x.sin()).abs()).max((c - x.cos()).abs());
        }
        assert!(
            worst <= 2.0 * f64::EPSILON,
            "sin_cos_reduced off by {worst:e}"
        );
        for x in [1e5, -3e7, f64::INFINITY] {
            let (s, c) = sin_cos_reduced(x);
            let (s0, c0) = x.sin_cos();
            assert!(s.to_bits() == s0.to_bits() && c.to_bits() == c0.to_bits());
        }
    }
}
