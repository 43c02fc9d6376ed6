//! The exponential integral E1 of complex argument and the two functions of it that the
//! deep-water free-surface Green function of the 2D sections needs:
//! F(z) = e^z E1(z) and H(z) = F(z) + ln z (an antiderivative of F, finite at z = 0).
//!
//! Principal branch, with a point on the negative real axis taken on its upper side
//! (Im z = +0): the arguments the Green function produces, K (Y + i|X|) with Y ≤ 0, all lie in
//! the closed second quadrant. Evaluation (after Newman's practice for this kernel):
//! the power series for |z| ≤ 2 and near the negative real axis (arg z ≥ 3π/4, |z| < 40,
//! where its terms do not cancel), the continued fraction of Legendre elsewhere below
//! |z| = 40 (modified Lentz), the asymptotic series beyond. Relative accuracy about 1e-12.
//! Depends on: nalgebra's `Complex` (num-complex).

use nalgebra::Complex;
use std::cell::Cell;

type C = Complex<f64>;

thread_local! {
    /// Terms evaluated on this thread (series terms, continued-fraction steps, asymptotic
    /// terms): the work unit the budget prices the Green function in (`work_count`). A
    /// thread-local cell, not an atomic, because it is bumped once per evaluation of E1.
    static TERMS: Cell<u64> = const { Cell::new(0) };
}

fn count_terms(n: u64) {
    TERMS.with(|t| t.set(t.get() + n));
}

/// Terms of E1 evaluated on this thread so far (see `work_count`).
pub fn terms_on_this_thread() -> u64 {
    TERMS.with(Cell::get)
}

/// Euler–Mascheroni constant γ.
pub const EULER_GAMMA: f64 = 0.577_215_664_901_532_9;

const SERIES_RADIUS: f64 = 2.0;
/// In the second quadrant (Re z ≤ 0 ≤ Im z) the series terms grow at most like e^{|z|} while
/// |E1| ≥ e^{|Re z|}/|z|·O(1): up to |z| = 8 the series loses fewer than 5 digits there.
const SERIES_RADIUS_LEFT: f64 = 8.0;
const ASYMPTOTIC_RADIUS: f64 = 40.0;

/// Which algorithm evaluates E1 at `z`.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Region {
    Series,
    Fraction,
    Asymptotic,
}

// The tests on |z| compare squared moduli: `norm()` is a call to libm's correctly rounded
// hypot, which was a fifth of a sea command's set-up (perf), and no test here needs the
// protection against overflow it buys (|z| < 1e150).
fn region(z: C) -> Region {
    let r2 = z.norm_sqr();
    if r2 >= ASYMPTOTIC_RADIUS * ASYMPTOTIC_RADIUS {
        Region::Asymptotic
    } else if r2 <= SERIES_RADIUS * SERIES_RADIUS
        || (z.re < 0.0 && z.im.abs() <= -z.re)
        || (z.re <= 0.0 && r2 <= SERIES_RADIUS_LEFT * SERIES_RADIUS_LEFT)
    {
        Region::Series
    } else {
        Region::Fraction
    }
}

/// S(z) = Σ_{n≥1} (−z)^n / (n · n!), so that E1(z) = −γ − ln z − S(z).
fn series_tail(z: C) -> C {
    let mut term = C::new(1.0, 0.0);
    let mut sum = C::new(0.0, 0.0);
    let mut terms = 0;
    for n in 1..400 {
        let nf = n as f64;
        term *= -z / nf; // (−z)^n / n!
        let add = term / nf;
        sum += add;
        terms = n;
        if add.norm_sqr() <= 1e-34 * sum.norm_sqr().max(1e-300) {
            break;
        }
    }
    count_terms(terms);
    sum
}

/// e^z E1(z) by Legendre's continued fraction, even form
/// E1(z) = e^{−z} / (z + 1 − 1²/(z + 3 − 2²/(z + 5 − …))), modified Lentz.
fn fraction_scaled(z: C) -> C {
    let tiny = 1e-300;
    let mut b = z + 1.0;
    let mut c = C::new(1.0 / tiny, 0.0);
    let mut d = C::new(1.0, 0.0) / b;
    let mut h = d;
    let mut steps = 0;
    for i in 1..5000 {
        steps = i;
        let an = -((i * i) as f64);
        b += 2.0;
        d = C::new(1.0, 0.0) / (an * d + b);
        c = b + an / c;
        let del = c * d;
        h *= del;
        if (del - 1.0).norm_sqr() < 1e-30 {
            break;
        }
    }
    count_terms(steps);
    h
}

/// e^z E1(z) by the asymptotic series, truncated at its smallest term.
fn asymptotic_scaled(z: C) -> C {
    let mut term = C::new(1.0, 0.0) / z;
    let mut sum = term;
    let mut last = term.norm_sqr();
    let mut terms = 1;
    for n in 1..200 {
        terms = n + 1;
        let next = term * (-(n as f64)) / z;
        let nn = next.norm_sqr();
        if nn >= last {
            break;
        }
        sum += next;
        term = next;
        last = nn;
        if nn < 1e-34 * sum.norm_sqr() {
            break;
        }
    }
    count_terms(terms);
    sum
}

/// Principal-branch logarithm with the negative real axis taken from above.
fn ln_upper(z: C) -> C {
    let im = if z.im == 0.0 { 0.0 } else { z.im };
    // ln|z| from |z|² (no hypot, see `region`): the arguments here have |z| ≥ 1e-150.
    C::new(0.5 * z.norm_sqr().ln(), im.atan2(z.re))
}

/// E1(z), principal branch (upper side of the cut). Infinite at z = 0.
pub fn e1(z: C) -> C {
    match region(z) {
        Region::Series => -EULER_GAMMA - ln_upper(z) - series_tail(z),
        Region::Fraction => fraction_scaled(z) * (-z).exp(),
        Region::Asymptotic => asymptotic_scaled(z) * (-z).exp(),
    }
}

/// F(z) = e^z E1(z). Logarithmically infinite at z = 0.
pub fn f_scaled(z: C) -> C {
    match region(z) {
        Region::Series => z.exp() * (-EULER_GAMMA - ln_upper(z) - series_tail(z)),
        Region::Fraction => fraction_scaled(z),
        Region::Asymptotic => asymptotic_scaled(z),
    }
}

/// H(z) = e^z E1(z) + ln z, with H(0) = −γ; dH/dz = F(z).
pub fn h_scaled(z: C) -> C {
    f_and_h(z).1
}

/// (F(z), H(z)) together, one evaluation of E1. F(0) is infinite, H(0) = −γ.
pub fn f_and_h(z: C) -> (C, C) {
    if z.re == 0.0 && z.im == 0.0 {
        return (C::new(f64::INFINITY, 0.0), C::new(-EULER_GAMMA, 0.0));
    }
    match region(z) {
        Region::Series => {
            // F = e^z(−γ − ln z − S); H = F + ln z = −γ e^z − (e^z − 1) ln z − e^z S
            let ez = z.exp();
            let lz = ln_upper(z);
            let s = series_tail(z);
            let f = ez * (-EULER_GAMMA - lz - s);
            let h = -EULER_GAMMA * ez - exp_m1(z) * lz - ez * s;
            (f, h)
        }
        _ => {
            let f = f_scaled(z);
            (f, f + ln_upper(z))
        }
    }
}

/// e^z − 1 without cancellation for small |z|.
fn exp_m1(z: C) -> C {
    if z.norm_sqr() < 1e-6 {
        z * (1.0 + z * (0.5 + z / 6.0))
    } else {
        z.exp() - 1.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: C, b: C, tol: f64) -> bool {
        (a - b).norm() <= tol * b.norm().max(1e-300)
    }

    #[test]
    fn tabulated_values() {
        // Abramowitz & Stegun 5.1: E1(1) = 0.219383934395520, E1(2) = 0.048900510708061,
        // E1(i) = −Ci(1) + i(Si(1) − π/2) = −0.337403922900968 − 0.624713256427714 i.
        assert!(close(
            e1(C::new(1.0, 0.0)),
            C::new(0.219_383_934_395_520, 0.0),
            1e-13
        ));
        assert!(close(
            e1(C::new(2.0, 0.0)),
            C::new(0.048_900_510_708_061, 0.0),
            1e-12
        ));
        assert!(close(
            e1(C::new(0.0, 1.0)),
            C::new(-0.337_403_922_900_968, -0.624_713_256_427_714),
            1e-13
        ));
        // E1(−1 + i0) = −Ei(1) − iπ, Ei(1) = 1.895117816355937.
        assert!(close(
            e1(C::new(-1.0, 0.0)),
            C::new(-1.895_117_816_355_937, -std::f64::consts::PI),
            1e-13
        ));
        // E1(10) = 4.156968929685324e-6 (A&S Table 5.1 via e^10 E1(10) = 0.0915633339).
        assert!(close(
            e1(C::new(10.0, 0.0)),
            C::new(4.156_968_929_685_324e-6, 0.0),
            1e-10
        ));
    }

    #[test]
    fn regions_agree_at_their_borders() {
        // Series against continued fraction just outside |z| = 2, and the fraction against
        // the asymptotic series at |z| = 40, across the second quadrant.
        for k in 0..=18 {
            // Up to 3π/4 + a little: beyond it the series alone is used.
            let arg = std::f64::consts::FRAC_PI_2 * (1.0 + 0.52 * k as f64 / 18.0);
            for r in [2.05, 3.0, 6.0] {
                let z = C::from_polar(r, arg);
                let s = z.exp() * (-EULER_GAMMA - ln_upper(z) - series_tail(z));
                if z.im > 1e-12 {
                    let f = fraction_scaled(z);
                    assert!(close(f, s, 1e-10), "z = {z}: {f} vs {s}");
                }
            }
            let z = C::from_polar(39.0, arg.min(2.3));
            assert!(close(fraction_scaled(z), asymptotic_scaled(z), 1e-10));
        }
    }

    #[test]
    fn h_is_an_antiderivative_of_f() {
        for z in [
            C::new(-0.3, 0.7),
            C::new(-2.5, 1.5),
            C::new(-0.01, 3.0),
            C::new(-5.0, 0.0),
        ] {
            let h = 1e-5;
            let d = (h_scaled(z + h) - h_scaled(z - h)) / (2.0 * h);
            assert!(close(d, f_scaled(z), 1e-7), "z = {z}");
        }
        assert!(close(
            h_scaled(C::new(1e-12, 1e-12)),
            C::new(-EULER_GAMMA, 0.0),
            1e-9
        ));
    }
}
