//! The Dormand–Prince step loop: [`integrate`], the accepted [`Step`] with its dense output,
//! and [`find_crossing`] for events inside a step.
//!
//! Per step: 6 new right-hand-side evaluations (the 7th stage of a step is the 1st of the
//! next, FSAL), the 5th-order solution is kept, the 4th-order embedded one gives the error
//! estimate, and the PI controller of `controller` picks the next step. All work arrays are
//! `[f64; N]` on the stack: nothing is allocated per step.
//!
//! Boundaries (`t0`, every stop time inside `(t0, t_end)`, `t_end`) are handled so that no
//! step straddles one and the right-hand side is never evaluated exactly on one:
//! - a step that would pass the next boundary, or end within 1 % of it, is set to end exactly
//!   on it (`Step::t1 == boundary`, bit for bit), and its stages at `c = 1` are evaluated one
//!   ulp before the boundary;
//! - the first stage after a boundary (and at `t0`) is evaluated one ulp after it, so the
//!   FSAL derivative is re-evaluated once per stop passed;
//! - a step shortened only to land on a boundary does not shrink the next one: the controller
//!   resumes from the step it had proposed, unless the short step's own error asks for less.
//!
//! A one-ulp shift in time changes a smooth right-hand side by far less than any attainable
//! tolerance; for a jump at `t_s` it selects the side of the interval being integrated.
//! Depends on: `integrate::controller`, `integrate::tableau`, `integrate` (`System`,
//! `Options`, `Stats`, `IntegrateError`).

use super::controller::{initial_step, scaled_rms, Controller, Verdict};
use super::tableau::{A, C, D, E};
use super::{IntegrateError, Options, Stats, System};

/// What the observer wants after an accepted step.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Control {
    /// Go on integrating.
    Continue,
    /// End the integration at the end of this step ([`Outcome::stopped_by_observer`]).
    Stop,
}

/// One accepted step, handed to the observer: it can evaluate the dense output anywhere in
/// `[t0, t1]`.
#[derive(Clone, Copy, Debug)]
pub struct Step<'a, const N: usize> {
    /// Start of the step (s).
    pub t0: f64,
    /// End of the step (s); exactly the stop time or `t_end` when the step lands on one.
    pub t1: f64,
    /// State at `t0`.
    pub y0: &'a [f64; N],
    /// State at `t1` (the 5th-order solution).
    pub y1: &'a [f64; N],
    /// Step size used in the formulas (s).
    h: f64,
    /// Dense-output coefficient vectors `r0..r4` (see `tableau::D`).
    cont: &'a [[f64; N]; 5],
}

impl<const N: usize> Step<'_, N> {
    /// Step size (s): `t1 - t0` (bit for bit).
    pub fn h(&self) -> f64 {
        self.h
    }

    /// State at time `t` (s) from the 4th-order continuous extension (Hairer's `CONTD5`).
    ///
    /// Meant for `t` in `[t0, t1]`: it returns `y0` and `y1` exactly at the ends and is
    /// accurate to about the integration tolerance in between. Outside the step it
    /// extrapolates the polynomial (no panic, but no accuracy either).
    pub fn interpolate(&self, t: f64) -> [f64; N] {
        if t == self.t1 {
            return *self.y1;
        }
        if t == self.t0 {
            return *self.y0;
        }
        let (th, th1) = self.theta(t);
        let r = self.cont;
        let mut y = [0.0; N];
        for (i, yi) in y.iter_mut().enumerate() {
            *yi = r[0][i] + th * (r[1][i] + th1 * (r[2][i] + th * (r[3][i] + th1 * r[4][i])));
        }
        y
    }

    /// Component `i` of [`Step::interpolate`] at time `t` (s), without computing the others.
    ///
    /// # Panics
    /// If `i >= N`.
    pub fn interpolate_component(&self, t: f64, i: usize) -> f64 {
        if t == self.t1 {
            return self.y1[i];
        }
        if t == self.t0 {
            return self.y0[i];
        }
        let (th, th1) = self.theta(t);
        let r = self.cont;
        r[0][i] + th * (r[1][i] + th1 * (r[2][i] + th * (r[3][i] + th1 * r[4][i])))
    }

    fn theta(&self, t: f64) -> (f64, f64) {
        let th = (t - self.t0) / self.h;
        (th, 1.0 - th)
    }

    /// The dense-output coefficients `r0..r4` of component `i` (to keep a few components'
    /// continuous extension, [`interpolate_coefficients`]).
    ///
    /// # Panics
    /// If `i >= N`.
    pub fn coefficients(&self, i: usize) -> [f64; 5] {
        let r = self.cont;
        [r[0][i], r[1][i], r[2][i], r[3][i], r[4][i]]
    }

    /// The first `M` components of this step as an owned segment (`M <= N`): the physical
    /// states of a system with appended auxiliary states (the radiation memory).
    ///
    /// # Panics
    /// If `M > N`.
    pub fn leading<const M: usize>(&self) -> DenseSegment<M> {
        assert!(M <= N, "leading::<{M}> of a state of {N}");
        let first = |v: &[f64; N]| -> [f64; M] { std::array::from_fn(|i| v[i]) };
        DenseSegment {
            t0: self.t0,
            t1: self.t1,
            h: self.h,
            y0: first(self.y0),
            y1: first(self.y1),
            cont: std::array::from_fn(|j| first(&self.cont[j])),
        }
    }

    /// An owned copy of this step's dense output, to keep after the integration moves on
    /// (a sweep branches every crest position from the stored segments of one shared run).
    pub fn to_segment(&self) -> DenseSegment<N> {
        DenseSegment {
            t0: self.t0,
            t1: self.t1,
            h: self.h,
            y0: *self.y0,
            y1: *self.y1,
            cont: *self.cont,
        }
    }
}

/// The value at time `t` (s) of one component with dense-output coefficients `r`
/// ([`Step::coefficients`]) of a step from `t0` of size `h` (s): what
/// [`Step::interpolate_component`] computes.
pub fn interpolate_coefficients(r: &[f64; 5], t0: f64, h: f64, t: f64) -> f64 {
    let th = (t - t0) / h;
    let th1 = 1.0 - th;
    r[0] + th * (r[1] + th1 * (r[2] + th * (r[3] + th1 * r[4])))
}

/// An owned accepted step: the same dense output as [`Step`], without the borrows.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DenseSegment<const N: usize> {
    /// Start of the step (s).
    pub t0: f64,
    /// End of the step (s).
    pub t1: f64,
    h: f64,
    /// State at `t0`.
    pub y0: [f64; N],
    /// State at `t1`.
    pub y1: [f64; N],
    cont: [[f64; N]; 5],
}

impl<const N: usize> DenseSegment<N> {
    /// The borrowed view, to use [`Step::interpolate`] and [`find_crossing`] on it.
    pub fn as_step(&self) -> Step<'_, N> {
        Step {
            t0: self.t0,
            t1: self.t1,
            y0: &self.y0,
            y1: &self.y1,
            h: self.h,
            cont: &self.cont,
        }
    }
}

/// Result of a call to [`integrate`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Outcome<const N: usize> {
    /// Time reached (s): `t_end`, or the end of the step at which the observer stopped.
    pub t: f64,
    /// State at `t`.
    pub y: [f64; N],
    /// Step size (s) the controller proposes for the next step — pass it as
    /// [`Options::h_initial`] to resume from `(t, y)`. If the last step was shortened to land
    /// on `t_end` or a stop, this is the unshortened proposal, not the short step.
    pub h_last: f64,
    /// Work done in this call.
    pub stats: Stats,
    /// `true` if the observer returned [`Control::Stop`].
    pub stopped_by_observer: bool,
}

/// Integrate from `(t0, y0)` to `t_end` (s), stopping exactly at every time in `stops` that
/// lies in `(t0, t_end)`.
///
/// The step is shortened to land on each stop, so discontinuities in the right-hand side at
/// those times are never straddled, and the observer sees a step ending there (`t1 == stop`).
/// `stops` may be unsorted and contain duplicates; times outside `(t0, t_end)` are ignored.
/// The observer is called after every accepted step; returning [`Control::Stop`] ends the
/// integration early. Returns the final `(t, y)`, the step size to resume with, and the
/// [`Stats`].
///
/// # Errors
/// - [`IntegrateError::InvalidOptions`]: bad [`Options`], `t0`/`t_end` not finite,
///   `t_end <= t0` (only forward integration), or a NaN stop time;
/// - [`IntegrateError::NonFinite`]: `y0` or `f(t0, y0)` not finite, the derivative after a
///   stop not finite, or trial steps kept meeting NaN/infinity until the step underflowed
///   (a trial step that meets a non-finite value is first retried 5× shorter, since the step
///   may just have been too long);
/// - [`IntegrateError::StepSizeUnderflow`]: the controller asked for a step below the floor
///   of [`Options::h_min`] (a singularity, e.g. finite-time blow-up, or extreme stiffness);
/// - [`IntegrateError::TooManySteps`]: [`Options::max_steps`] attempts were used up.
///
/// Every loop iteration makes one step attempt, so the call always ends.
pub fn integrate<const N: usize, S: System<N>, F: FnMut(&Step<N>) -> Control>(
    system: &mut S,
    t0: f64,
    y0: [f64; N],
    t_end: f64,
    stops: &[f64],
    options: &Options,
    mut observer: F,
) -> Result<Outcome<N>, IntegrateError> {
    check_arguments(t0, &y0, t_end, stops, options)?;
    let mut run = Run::start(system, t0, y0, t_end, stops, options)?;
    let mut y_new = [0.0; N];
    let mut dense = [[0.0; N]; 5];
    loop {
        if run.fresh_k1 {
            run.refresh_derivative(system)?;
        }
        let plan = run.plan()?;
        let Some(err) = try_step(
            system,
            run.t,
            &run.y,
            plan.h,
            plan.t_stage_max,
            &mut run.k,
            &mut y_new,
            options.rtol,
            options.atol,
            &mut run.stats,
        ) else {
            run.stats.rejected_steps += 1;
            run.h = run.controller.reject_non_finite(plan.h);
            run.last_failure_non_finite = true;
            continue;
        };
        run.last_failure_non_finite = false;
        match run.controller.judge(err, plan.h) {
            Verdict::Reject { h_retry } => {
                run.stats.rejected_steps += 1;
                run.h = h_retry;
            }
            Verdict::Accept { h_next } => {
                run.stats.accepted_steps += 1;
                dense_coefficients(plan.h, &run.y, &y_new, &run.k, &mut dense);
                let control = observer(&Step {
                    t0: run.t,
                    t1: plan.t_new,
                    y0: &run.y,
                    y1: &y_new,
                    h: plan.h,
                    cont: &dense,
                });
                if let Some(outcome) = run.accept(&plan, y_new, h_next, control) {
                    return Ok(outcome);
                }
            }
        }
    }
}

/// The checks of [`integrate`]'s arguments before any work.
fn check_arguments<const N: usize>(
    t0: f64,
    y0: &[f64; N],
    t_end: f64,
    stops: &[f64],
    options: &Options,
) -> Result<(), IntegrateError> {
    options.validate()?;
    if !(t0.is_finite() && t_end.is_finite()) {
        return Err(IntegrateError::InvalidOptions(format!(
            "t0 = {t0} s and t_end = {t_end} s must be finite"
        )));
    }
    if t_end <= t0 {
        return Err(IntegrateError::InvalidOptions(format!(
            "t_end = {t_end} s must be greater than t0 = {t0} s (only forward integration)"
        )));
    }
    if stops.iter().any(|s| s.is_nan()) {
        return Err(IntegrateError::InvalidOptions(
            "a stop time is NaN".to_string(),
        ));
    }
    if !all_finite(y0) {
        return Err(IntegrateError::NonFinite { t: t0 });
    }
    Ok(())
}

/// The state of the step loop of [`integrate`] between attempts.
struct Run<'o, const N: usize> {
    /// Time (s) and state reached.
    t: f64,
    y: [f64; N],
    /// Stage derivatives; `k[0]` is f(t, y) (FSAL) unless `fresh_k1` asks for it again.
    k: [[f64; N]; 7],
    /// The step to try next (s).
    h: f64,
    /// The next stop or `t_end`.
    boundary: f64,
    /// `k[0]` must be evaluated again (just after a boundary, one ulp inside).
    fresh_k1: bool,
    /// The last rejection met a non-finite value (an underflow then reports that).
    last_failure_non_finite: bool,
    controller: Controller,
    stats: Stats,
    span: f64,
    t_end: f64,
    stops: &'o [f64],
    options: &'o Options,
}

/// One step attempt: its size (s), its end (s), the latest stage time (s) and whether it
/// lands on the boundary.
struct Plan {
    h: f64,
    t_new: f64,
    t_stage_max: f64,
    lands: bool,
}

impl<'o, const N: usize> Run<'o, N> {
    /// f(t0, y0) one ulp after t0 and the first step size (the options' or the guess).
    fn start<S: System<N>>(
        system: &mut S,
        t0: f64,
        y0: [f64; N],
        t_end: f64,
        stops: &'o [f64],
        options: &'o Options,
    ) -> Result<Self, IntegrateError> {
        let span = t_end - t0;
        let mut stats = Stats::default();
        let mut k = [[0.0; N]; 7];
        let boundary = next_boundary(stops, t0, t_end);
        system.rhs(next_up(t0), &y0, &mut k[0]);
        stats.rhs_evaluations += 1;
        if !all_finite(&k[0]) {
            return Err(IntegrateError::NonFinite { t: t0 });
        }
        let h = match options.h_initial {
            Some(h) => h,
            None => initial_step(
                system,
                next_up(t0),
                &y0,
                &k[0],
                span,
                options.h_max.min(boundary - t0),
                next_down(boundary),
                options,
                &mut stats,
            ),
        }
        .min(options.h_max);
        Ok(Run {
            t: t0,
            y: y0,
            k,
            h,
            boundary,
            fresh_k1: false,
            last_failure_non_finite: false,
            controller: Controller::new(),
            stats,
            span,
            t_end,
            stops,
            options,
        })
    }

    /// f(t, y) again, one ulp after the boundary just passed.
    fn refresh_derivative<S: System<N>>(&mut self, system: &mut S) -> Result<(), IntegrateError> {
        system.rhs(next_up(self.t), &self.y, &mut self.k[0]);
        self.stats.rhs_evaluations += 1;
        if !all_finite(&self.k[0]) {
            return Err(IntegrateError::NonFinite { t: self.t });
        }
        self.fresh_k1 = false;
        Ok(())
    }

    /// The next attempt: landing exactly on the boundary when it is within reach, else a
    /// step of `h` rounded so that it never exceeds `h`; an error when the step has fallen
    /// below its floor or the attempts are used up.
    fn plan(&self) -> Result<Plan, IntegrateError> {
        let (t, h, options) = (self.t, self.h, self.options);
        let remaining = self.boundary - t;
        let lands = remaining <= 1.01 * h && remaining <= options.h_max;
        if !lands {
            let floor = (options.h_min * t.abs().max(self.span)).max(4.0 * ulp(t));
            if h.is_nan() || h < floor {
                return Err(if self.last_failure_non_finite {
                    IntegrateError::NonFinite { t }
                } else {
                    IntegrateError::StepSizeUnderflow { t, h }
                });
            }
        }
        if self.stats.accepted_steps + self.stats.rejected_steps >= options.max_steps {
            return Err(IntegrateError::TooManySteps {
                t,
                max_steps: options.max_steps,
            });
        }
        // The step actually taken is `(t + h) - t` (exact), rounded down so it never exceeds
        // `h`; then the last stages and the FSAL derivative sit exactly at the step's end.
        Ok(if lands {
            Plan {
                h: remaining,
                t_new: self.boundary,
                t_stage_max: next_down(self.boundary),
                lands,
            }
        } else {
            let mut t_new = t + h;
            if t_new - t > h {
                t_new = next_down(t_new);
            }
            Plan {
                h: t_new - t,
                t_new,
                t_stage_max: f64::INFINITY,
                lands,
            }
        })
    }

    /// Move on after an accepted step to `y_new`, with the controller's proposal `h_next`
    /// and the observer's `control`; the outcome when the run ends here.
    fn accept(
        &mut self,
        plan: &Plan,
        y_new: [f64; N],
        h_next: f64,
        control: Control,
    ) -> Option<Outcome<N>> {
        let mut h_next = h_next;
        if plan.lands && h_next >= plan.h {
            // Shortened only to land: go on from the step proposed before.
            h_next = h_next.max(self.h);
        }
        h_next = h_next.min(self.options.h_max);
        self.t = plan.t_new;
        self.y = y_new;
        self.k[0] = self.k[6];
        let finished = plan.lands && self.boundary == self.t_end;
        if control == Control::Stop || finished {
            return Some(Outcome {
                t: self.t,
                y: self.y,
                h_last: h_next,
                stats: self.stats,
                stopped_by_observer: control == Control::Stop,
            });
        }
        if plan.lands {
            self.boundary = next_boundary(self.stops, self.t, self.t_end);
            self.fresh_k1 = true;
        }
        self.h = h_next;
        None
    }
}

/// One trial step of size `h` (s) from `(t, y)` with `k[0] = f(t, y)` already set: fills
/// `k[1..7]` and `y_new`, and returns the scaled error norm, or `None` at the first stage
/// whose state or derivative is not finite. Stage times are capped at `t_stage_max` (s).
#[allow(clippy::too_many_arguments)]
fn try_step<const N: usize, S: System<N>>(
    system: &mut S,
    t: f64,
    y: &[f64; N],
    h: f64,
    t_stage_max: f64,
    k: &mut [[f64; N]; 7],
    y_new: &mut [f64; N],
    rtol: f64,
    atol: f64,
    stats: &mut Stats,
) -> Option<f64> {
    for s in 1..7 {
        let mut ys = [0.0; N];
        for (i, ysi) in ys.iter_mut().enumerate() {
            let mut acc = 0.0;
            for j in 0..s {
                acc += A[s][j] * k[j][i];
            }
            *ysi = y[i] + h * acc;
        }
        if !all_finite(&ys) {
            return None;
        }
        let ts = (t + C[s] * h).min(t_stage_max);
        system.rhs(ts, &ys, &mut k[s]);
        stats.rhs_evaluations += 1;
        if !all_finite(&k[s]) {
            return None;
        }
        if s == 6 {
            // The last row of A is the 5th-order weights: this stage's state is y1.
            *y_new = ys;
        }
    }
    let mut e = [0.0; N];
    for (i, ei) in e.iter_mut().enumerate() {
        let mut acc = 0.0;
        for j in 0..7 {
            acc += E[j] * k[j][i];
        }
        *ei = h * acc;
    }
    Some(scaled_rms(&e, y, y_new, rtol, atol))
}

/// Hairer's dense-output vectors `r0..r4` for an accepted step (see `tableau::D`).
fn dense_coefficients<const N: usize>(
    h: f64,
    y: &[f64; N],
    y_new: &[f64; N],
    k: &[[f64; N]; 7],
    r: &mut [[f64; N]; 5],
) {
    for i in 0..N {
        let dy = y_new[i] - y[i];
        let bspl = h * k[0][i] - dy;
        let mut acc = 0.0;
        for j in 0..7 {
            acc += D[j] * k[j][i];
        }
        r[0][i] = y[i];
        r[1][i] = dy;
        r[2][i] = bspl;
        r[3][i] = dy - h * k[6][i] - bspl;
        r[4][i] = h * acc;
    }
}

/// The earliest stop in `(t, t_end)`, else `t_end`.
fn next_boundary(stops: &[f64], t: f64, t_end: f64) -> f64 {
    stops
        .iter()
        .copied()
        .filter(|&s| s > t && s < t_end)
        .fold(t_end, f64::min)
}

fn all_finite<const N: usize>(v: &[f64; N]) -> bool {
    v.iter().all(|x| x.is_finite())
}

/// The next `f64` above `x` (`f64::next_up` needs Rust 1.86; the crate supports 1.80).
fn next_up(x: f64) -> f64 {
    if x.is_nan() || x == f64::INFINITY {
        return x;
    }
    if x == 0.0 {
        return f64::from_bits(1);
    }
    let bits = x.to_bits();
    f64::from_bits(if x > 0.0 { bits + 1 } else { bits - 1 })
}

/// The next `f64` below `x`.
fn next_down(x: f64) -> f64 {
    -next_up(-x)
}

/// Distance from `|x|` to the next `f64` above it.
fn ulp(x: f64) -> f64 {
    let a = x.abs();
    next_up(a) - a
}

/// Number of equal sub-intervals of a step that [`find_crossing`] samples.
pub const CROSSING_SAMPLES: usize = 8;
/// Bracket width (s) to which [`find_crossing`] refines a crossing (or one ulp of `t`,
/// whichever is larger).
pub const CROSSING_TOL: f64 = 1e-10;

/// First time in `(t0, t1]` of `step` where `g(t, y(t))` changes sign (or becomes exactly
/// zero), located on the dense output; `None` if there is none.
///
/// `g` is sampled at `t0`, at the [`CROSSING_SAMPLES`] − 1 interior points of equal
/// sub-intervals and at `t1` (using `y0`/`y1` exactly at the ends); the first bracketing
/// sub-interval is then refined by the Illinois variant of regula falsi to a bracket of
/// [`CROSSING_TOL`] (1e-10 s). It assumes at most one crossing between consecutive samples:
/// two crossings inside one sub-interval cancel and are missed, and a touch without a sign
/// change is found only if `g` is exactly 0 at a sample. A zero exactly at `t0` is not
/// reported (it belongs to the previous step, whose `t1` it is, or to the initial state);
/// the sign change after it is. NaN samples are skipped. The accuracy of the time found is
/// that of the dense output divided by `|dg/dt|`, usually far coarser than the bracket.
///
/// Used by the simulator for roll-rate zero crossings (the roll peak) and capsize angles.
pub fn find_crossing<const N: usize>(
    step: &Step<N>,
    g: impl Fn(f64, &[f64; N]) -> f64,
) -> Option<f64> {
    let (t0, t1) = (step.t0, step.t1);
    let mut ta = t0;
    let mut ga = g(t0, step.y0);
    for j in 1..=CROSSING_SAMPLES {
        let (tb, gb) = if j == CROSSING_SAMPLES {
            (t1, g(t1, step.y1))
        } else {
            let tb = t0 + (t1 - t0) * (j as f64 / CROSSING_SAMPLES as f64);
            (tb, g(tb, &step.interpolate(tb)))
        };
        if gb.is_nan() {
            continue;
        }
        if ga.is_nan() || ga == 0.0 {
            // No sign to compare with yet (g is 0 or NaN at t0): start from this sample.
            ta = tb;
            ga = gb;
            continue;
        }
        if gb == 0.0 {
            return Some(tb);
        }
        if (ga < 0.0) != (gb < 0.0) {
            let f = |t: f64| g(t, &step.interpolate(t));
            return Some(illinois(ta, ga, tb, gb, f));
        }
        ta = tb;
        ga = gb;
    }
    None
}

/// Illinois regula falsi on `[a, b]` with `fa`, `fb` nonzero and of opposite signs.
fn illinois(mut a: f64, mut fa: f64, mut b: f64, mut fb: f64, f: impl Fn(f64) -> f64) -> f64 {
    // Which end was kept last: -1 = a moved, +1 = b moved (Illinois halves the stale end).
    let mut side = 0;
    for _ in 0..200 {
        let tol = CROSSING_TOL.max(ulp(b));
        if b - a <= tol {
            break;
        }
        let mut c = b - fb * (b - a) / (fb - fa);
        if !(c > a && c < b) {
            c = 0.5 * (a + b);
            if !(c > a && c < b) {
                break;
            }
        }
        let fc = f(c);
        if fc == 0.0 || fc.is_nan() {
            return c;
        }
        if (fc < 0.0) == (fb < 0.0) {
            b = c;
            fb = fc;
            if side == 1 {
                fa *= 0.5;
            }
            side = 1;
        } else {
            a = c;
            fa = fc;
            if side == -1 {
                fb *= 0.5;
            }
            side = -1;
        }
    }
    let c = b - fb * (b - a) / (fb - fa);
    if c > a && c < b {
        c
    } else {
        0.5 * (a + b)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn neighbours_in_f64() {
        assert!(next_up(1.0) > 1.0 && next_up(1.0) - 1.0 == f64::EPSILON);
        assert!(next_down(1.0) < 1.0);
        assert_eq!(next_up(-1.0), -next_down(1.0));
        assert!(next_up(0.0) > 0.0 && next_down(0.0) < 0.0);
        assert_eq!(next_down(next_up(5.0)), 5.0);
        assert_eq!(ulp(1.0), f64::EPSILON);
    }

    #[test]
    fn boundaries_ignore_outside_stops() {
        let stops = [5.0, -1.0, 2.0, 10.0, 2.0, 11.0];
        assert_eq!(next_boundary(&stops, 0.0, 10.0), 2.0);
        assert_eq!(next_boundary(&stops, 2.0, 10.0), 5.0);
        assert_eq!(next_boundary(&stops, 5.0, 10.0), 10.0);
    }

    #[test]
    fn illinois_converges_on_a_cubic() {
        // Plain regula falsi keeps the end at 2 for ever here and needs ~100 evaluations;
        // Illinois converges superlinearly.
        let calls = std::cell::Cell::new(0);
        let root = illinois(0.0, -2.0, 2.0, 6.0, |x: f64| {
            calls.set(calls.get() + 1);
            x * x * x - 2.0
        });
        assert!((root - 2f64.cbrt()).abs() < 1e-10);
        assert!(calls.get() < 20, "{} evaluations", calls.get());
    }
}
