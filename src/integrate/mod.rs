//! Adaptive Runge–Kutta 5(4) integrator (Dormand–Prince, the method of MATLAB's `ode45`) for
//! fixed-size states `[f64; N]`.
//!
//! Job: advance the time-domain ship model `dy/dt = f(t, y)` from `t0` to `t_end` (time in s)
//! with error control, stopping exactly at given times (where the heeling moment switches on,
//! where a wave record changes, ...), handing every accepted step with its dense output to an
//! observer (sampling, roll-peak and capsize detection with [`find_crossing`]), and returning
//! what a later call needs to resume.
//!
//! Depends on: `core`/`std` and `thiserror` only; nothing else in the crate. The model
//! implements [`System`]; any `FnMut(f64, &[f64; N], &mut [f64; N])` closure does too.
//!
//! Why our own integrator instead of an ODE crate:
//! - **exact stops at discontinuities**: the step is shortened to land on each stop time, and
//!   the right-hand side is never evaluated *at* a stop (one ulp inside the current interval
//!   instead), so a jump written as `t < t_s` or `t <= t_s` is never straddled or smeared;
//! - **dense output shared with event detection**: the observer gets the 4th-order continuous
//!   extension of each step, and [`find_crossing`] locates events on it with no extra
//!   right-hand-side evaluations;
//! - **fixed-size, allocation-free state**: stages, dense-output coefficients and the error
//!   estimate live in `[f64; N]` arrays on the stack; nothing is allocated per step (the test
//!   suite checks this with a counting allocator);
//! - **resume from a saved state** for branching parameter sweeps: a call returns the final
//!   `(t, y)` and the step size the controller proposes next ([`Outcome::h_last`]), which a
//!   later call takes as [`Options::h_initial`], skipping the initial-step guess.
//!
//! Layout: `tableau` holds the Dormand–Prince coefficients, `controller` the PI
//! step-size controller and the initial-step guess, `solver` the step loop, [`Step`] and
//! [`find_crossing`], `dense` the dense output kept after a run ([`DenseOutput`]). Only
//! forward integration (`t_end > t0`) is supported.

mod controller;
mod dense;
mod solver;
mod tableau;

pub use dense::DenseOutput;
pub use solver::{
    find_crossing, integrate, interpolate_coefficients, Control, DenseSegment, Outcome, Step,
    CROSSING_SAMPLES, CROSSING_TOL,
};

use std::ops::{Add, AddAssign};

/// A system of first-order ODEs `dy/dt = f(t, y)` with a state of `N` components.
pub trait System<const N: usize> {
    /// dy/dt at time `t` (s) and state `y`; writes into `dy`, no allocation.
    ///
    /// The integrator never calls this exactly at `t0`, at a stop time or at `t_end`: at such
    /// a boundary it evaluates one ulp inside the interval being integrated, so a
    /// discontinuity at a stop can be written either way (`t < t_s` or `t <= t_s`).
    fn rhs(&mut self, t: f64, y: &[f64; N], dy: &mut [f64; N]);
}

impl<const N: usize, F> System<N> for F
where
    F: FnMut(f64, &[f64; N], &mut [f64; N]),
{
    fn rhs(&mut self, t: f64, y: &[f64; N], dy: &mut [f64; N]) {
        self(t, y, dy)
    }
}

/// Integrator settings. Build with `Options { rtol: 1e-8, ..Options::default() }`.
#[derive(Clone, Debug)]
pub struct Options {
    /// Relative tolerance (dimensionless), in `[0, 1)`; if positive, at least
    /// [`Options::MIN_RTOL`]. Default `1e-6`.
    pub rtol: f64,
    /// Absolute tolerance, in the units of the state components (the same for all of them);
    /// finite and `>= 0`, not zero together with `rtol`. Default `1e-8`.
    ///
    /// The local error of component `i` is measured against
    /// `sc_i = atol + rtol * max(|y0_i|, |y1_i|)` (Hairer's RMS norm over the components).
    pub atol: f64,
    /// Largest step (s), `> 0`; `f64::INFINITY` (the default) for no limit.
    pub h_max: f64,
    /// Relative step-size floor (dimensionless), finite, in `[0, 1)`. Default `1e-12`.
    ///
    /// The call fails with [`IntegrateError::StepSizeUnderflow`] when the controller asks for
    /// a step `h < h_min * max(|t|, t_end - t0)` — relative to the larger of the current time
    /// and the span of the call, so it means the same whether time is counted from 0 or from
    /// 1e6 s — or `h < 4 ulp(t)` (always applied, so `t + h` always moves). A step that is short
    /// only because it lands on a stop or on `t_end` is exempt.
    pub h_min: f64,
    /// Most step attempts (accepted + rejected) in one call, `>= 1`. Default `10_000_000`.
    pub max_steps: usize,
    /// First step size to try (s), finite and `> 0` (clipped to `h_max`); `None` (the
    /// default) for Hairer's automatic guess, which costs one right-hand-side evaluation.
    /// Pass the previous call's [`Outcome::h_last`] to resume.
    pub h_initial: Option<f64>,
}

impl Options {
    /// Smallest positive relative tolerance accepted: 100 machine epsilons (about 2.2e-14);
    /// below that the error test cannot be met in `f64` arithmetic.
    pub const MIN_RTOL: f64 = 100.0 * f64::EPSILON;

    /// Checks the settings; [`IntegrateError::InvalidOptions`] names the first bad one.
    pub fn validate(&self) -> Result<(), IntegrateError> {
        let bad = |msg: String| Err(IntegrateError::InvalidOptions(msg));
        if !(self.rtol >= 0.0 && self.rtol < 1.0) {
            return bad(format!("rtol = {} must be in [0, 1)", self.rtol));
        }
        if self.rtol > 0.0 && self.rtol < Self::MIN_RTOL {
            return bad(format!(
                "rtol = {:e} is below {:e} (100 machine epsilons): unattainable in f64",
                self.rtol,
                Self::MIN_RTOL
            ));
        }
        if !(self.atol >= 0.0 && self.atol.is_finite()) {
            return bad(format!("atol = {} must be finite and >= 0", self.atol));
        }
        if self.rtol == 0.0 && self.atol == 0.0 {
            return bad("rtol and atol are both zero: no error test is possible".into());
        }
        if self.h_max.is_nan() || self.h_max <= 0.0 {
            return bad(format!(
                "h_max = {} s must be > 0 (or infinity)",
                self.h_max
            ));
        }
        if !(self.h_min >= 0.0 && self.h_min < 1.0) {
            return bad(format!(
                "h_min = {} must be a relative floor in [0, 1)",
                self.h_min
            ));
        }
        if self.max_steps == 0 {
            return bad("max_steps must be >= 1".into());
        }
        if let Some(h) = self.h_initial {
            if !(h > 0.0 && h.is_finite()) {
                return bad(format!("h_initial = {h} s must be finite and > 0"));
            }
        }
        Ok(())
    }
}

impl Default for Options {
    fn default() -> Self {
        Options {
            rtol: 1e-6,
            atol: 1e-8,
            h_max: f64::INFINITY,
            h_min: 1e-12,
            max_steps: 10_000_000,
            h_initial: None,
        }
    }
}

/// Work counters of one or more calls; `+=` adds those of several segments.
///
/// For one call that ends normally and never met non-finite values in a trial step:
/// `rhs_evaluations == 6 * (accepted_steps + rejected_steps) + 1 + g + s`, where the `1` is
/// the derivative at `t0` (later steps reuse the last stage of the previous one, FSAL),
/// `g` is 1 if the initial step was guessed (`h_initial == None`) and 0 otherwise, and `s`
/// is the number of stop times the integration continued past (after landing on a stop the
/// derivative is re-evaluated on the far side, see [`System::rhs`]). A trial step that meets
/// a non-finite value is abandoned at that stage and counted as rejected.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Stats {
    /// Calls of [`System::rhs`].
    pub rhs_evaluations: usize,
    /// Steps that passed the error test (each one was handed to the observer).
    pub accepted_steps: usize,
    /// Steps that failed the error test (or met non-finite values) and were retried shorter.
    pub rejected_steps: usize,
}

impl AddAssign for Stats {
    fn add_assign(&mut self, other: Stats) {
        self.rhs_evaluations += other.rhs_evaluations;
        self.accepted_steps += other.accepted_steps;
        self.rejected_steps += other.rejected_steps;
    }
}

impl Add for Stats {
    type Output = Stats;
    fn add(mut self, other: Stats) -> Stats {
        self += other;
        self
    }
}

/// Why an integration failed. Every variant that happens during stepping names the time (s).
#[derive(Debug, thiserror::Error, Clone, PartialEq)]
pub enum IntegrateError {
    /// The controller asked for a step below the floor set by [`Options::h_min`].
    #[error("integrator step size underflow at t = {t:.6} s (h = {h:.3e} s): the equations are too stiff or singular there")]
    StepSizeUnderflow {
        /// Time reached (s).
        t: f64,
        /// The step size asked for (s).
        h: f64,
    },
    /// The initial state or its derivative is not finite, or every trial step from `t` kept
    /// meeting NaN or infinity until the step size underflowed.
    #[error("non-finite state (NaN or infinity) at t = {t:.6} s")]
    NonFinite {
        /// Time reached (s).
        t: f64,
    },
    /// [`Options::max_steps`] step attempts were made without reaching `t_end`.
    #[error("integrator exceeded {max_steps} steps at t = {t:.6} s")]
    TooManySteps {
        /// Time reached (s).
        t: f64,
        /// The limit that was hit.
        max_steps: usize,
    },
    /// A setting, the time span or a stop time is unusable; the message says which.
    #[error("invalid integrator options: {0}")]
    InvalidOptions(String),
}
