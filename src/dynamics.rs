//! The 4-DoF equations of motion of `docs/model.md` (surge, heave, roll, pitch) as an
//! integrator [`System`]: nonlinear hydrostatic + Froude–Krylov loads from the pressure
//! integral on the instantaneous wetted surface, linear + quadratic roll damping that always
//! opposes the roll rate, constant radiation added mass and damping acting on the motions
//! relative to the steady advance, harmonic linear diffraction forces, a proportional surge
//! controller that holds the speed (with a slow position term that keeps the mean advance at
//! V t), and the heeling moment. Forward-speed radiation terms may add restoring terms C
//! (`hydro_source::time_domain`). With radiation memory (`radiation`) the heave–pitch
//! added mass is A∞ and the memory force is added to the loads before [`Model::accelerate`].
//!
//! State (SI, Earth frame of `docs/conventions.md`): `[X_G, Z_G, φ, θ, Ẋ_G, Ż_G, φ̇, θ̇]`.
//! The translational equations are written in the Earth frame, m Ẍ = ΣF_X and
//! m Z̈ = m g + ΣF_Z (the paper's body-frame Eq. 1 with its transport terms q w, q u is the
//! same law in body axes; with sway restrained, the Earth form needs no transport terms);
//! the rotations use φ̇ = p, θ̇ = q, the paper's 4-DoF simplification (the gyroscopic
//! coupling of restrained sway and yaw is neglected). Roll: I'x φ̈ = K − 2α I'x φ̇ −
//! β I'x |φ̇| φ̇ + K_heel(t) with I'x = m kxx² (kxx in water); pitch: (Iy + A55) θ̈ + A53 Z̈ =
//! M − B53 Ż − B55 θ̇ + M_diff with Iy = m kyy² (kyy in air).
//! [`RadiationFrame`] switches the radiation terms to the paper's printed body-frame form
//! (Eq. 5), for the experiments of `examples/paper_hypotheses.rs` only.
//! Depends on: `pressure`, `waves`, `ship`, `integrate`, `hydrodynamics` (the coefficient
//! and stiffness types), nalgebra.

use crate::hydrodynamics::{Coefficients, Stiffness};
use crate::integrate::System;
use crate::pressure::{pressure_loads, wave_loads, Pose, StillWater, WaveAt, Workspace};
use crate::sea::excitation::SeaExcitation;
use crate::sea::loads::{irregular_loads, IrregularWorkspace};
use crate::sea::SeaInstant;
use crate::ship::Ship;
use crate::waves::RegularWave;
use nalgebra::{Complex, Matrix2, Vector2};

/// Number of state variables.
pub const N: usize = 8;
/// Index of X_G (m) in the state.
pub const X: usize = 0;
/// Index of Z_G (m, depth of G, positive down).
pub const Z: usize = 1;
/// Index of the heel φ (rad).
pub const PHI: usize = 2;
/// Index of the pitch θ (rad, bow up).
pub const THETA: usize = 3;
/// Index of Ẋ_G (m/s).
pub const VX: usize = 4;
/// Index of Ż_G (m/s).
pub const VZ: usize = 5;
/// Index of the roll rate φ̇ (rad/s).
pub const P: usize = 6;
/// Index of the pitch rate θ̇ (rad/s).
pub const Q: usize = 7;

/// The heeling moment in time: `moment` + `cos_moment` cos φ + `sin_moment` sin φ (N·m,
/// positive heels to starboard) from `t_on` to `t_off` (s; infinity for a step). The heel
/// terms carry the causes whose lever varies with heel (a weight moved across: cos φ; a
/// rise of G: sin φ); they are zero for a constant lever.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HeelingSchedule {
    /// Moment independent of heel (N·m).
    pub moment: f64,
    /// Onset (s).
    pub t_on: f64,
    /// End (s).
    pub t_off: f64,
    /// Coefficient of cos φ (N·m).
    pub cos_moment: f64,
    /// Coefficient of sin φ (N·m).
    pub sin_moment: f64,
}

impl HeelingSchedule {
    /// No moment at all.
    pub fn none() -> Self {
        HeelingSchedule {
            moment: 0.0,
            t_on: f64::INFINITY,
            t_off: f64::INFINITY,
            cos_moment: 0.0,
            sin_moment: 0.0,
        }
    }

    /// A moment (N·m) independent of heel from `t_on` to `t_off` (s).
    pub fn constant(moment: f64, t_on: f64, t_off: f64) -> Self {
        HeelingSchedule {
            moment,
            t_on,
            t_off,
            cos_moment: 0.0,
            sin_moment: 0.0,
        }
    }

    /// Moment at time t (s) and heel `phi` (rad) (N·m). At the switching instants
    /// themselves the integrator never evaluates (it stops exactly there and evaluates just
    /// inside each side).
    #[inline]
    pub fn at(&self, t: f64, phi: f64) -> f64 {
        if t >= self.t_on && t < self.t_off {
            let mut k = self.moment;
            if self.cos_moment != 0.0 || self.sin_moment != 0.0 {
                let (s, c) = phi.sin_cos();
                k += self.cos_moment * c + self.sin_moment * s;
            }
            k
        } else {
            0.0
        }
    }
}

/// Time constant of the surge speed controller (s): the speed error Ẋ − V decays with it.
pub const SURGE_CONTROL_TIME_S: f64 = 2.0;
/// Period (s) of the controller's position term, which keeps the ship on its steady advance
/// X = V t on average (a pure speed controller leaves a mean speed error under the mean wave
/// surge force, and the drift detunes the encounter phase). Long against every encounter
/// period, so the wave-frequency surge motion is left free.
pub const SURGE_CONTROL_PERIOD_S: f64 = 60.0;

/// Which velocities the radiation damping and added mass act on.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum RadiationFrame {
    /// heelwave's form (`docs/model.md`, correction 3): damping on Ẋ_G − V, Ż_G, θ̇ in the
    /// frame that advances with the ship, added mass on Ẍ_G, Z̈_G, θ̈; forces in Earth axes.
    #[default]
    Advancing,
    /// The paper's Eq. 5 read literally, damping only: B11, B33, B35, B53, B55 act on the
    /// body-axes velocities u − V, w, q (w = Ẋ cos φ sin θ + Ż cos φ cos θ holds about V θ of
    /// the forward speed), and the forces act along the body axes (projected on Earth X, Z
    /// and, for the moment, on Earth Y). Added mass as in `Advancing`.
    BodyVelocities,
    /// `BodyVelocities` and the added mass on the body-axes accelerations too: A33 ẇ and A53 ẇ
    /// with ẇ = a·z_b + v·ż_b, whose rotating-axes part v·ż_b = q cos φ u − p sin φ (Ẋ sin θ
    /// + Ż cos θ) (about V q) enters as a force; the a·z_b part stays in the mass matrix.
    BodyVelocitiesAndAccelerations,
}

/// The loads acting at one instant, split by origin (for export and checks). Forces in
/// N, Earth axes (Z down); moments in N·m: roll about the body x axis, pitch about Earth Y.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LoadBreakdown {
    /// Hydrostatic + Froude–Krylov (pressure integral): surge, heave, roll, pitch.
    pub pressure: [f64; 4],
    /// Radiation terms −B·v − C·Δx (surge, heave, pitch); added-mass terms act through
    /// the mass matrix.
    pub radiation_damping: [f64; 3],
    /// Diffraction (surge, heave, pitch).
    pub diffraction: [f64; 3],
    /// Roll damping moment.
    pub roll_damping: f64,
    /// Heeling moment.
    pub heeling: f64,
    /// Surge control force.
    pub control: f64,
}

/// The equations of motion of one ship in one sea.
#[derive(Clone, Debug)]
pub struct Model<'a> {
    /// The ship.
    pub ship: &'a Ship,
    /// The wave (None: still water).
    pub wave: Option<RegularWave>,
    /// Speed held by the controller (m/s).
    pub speed: f64,
    /// Linear roll damping α (1/s).
    pub alpha: f64,
    /// Quadratic roll damping β (1/rad).
    pub beta: f64,
    /// Radiation (added mass and damping at one frequency) and linear diffraction
    /// (`f*_diff`; the Froude–Krylov parts are not read: the pressure integral gives them).
    pub hydro: &'a Coefficients,
    /// Forward-speed radiation terms applied as restoring (zero at zero speed): they stand
    /// for −ω_e² ΔA acting on the oscillation, so they act on the displacements from
    /// [`Model::equilibrium`], the still-water equilibrium the ship oscillates about.
    pub restoring: Stiffness,
    /// Depth of G (m) and trim (rad) of the equilibrium the restoring terms act about.
    pub equilibrium: (f64, f64),
    /// Heeling moment in time.
    pub heeling: HeelingSchedule,
    /// Use the plain pressure integral ([`pressure_loads`] with [`WaveAt`]) in waves instead
    /// of the lean [`wave_loads`]: the reference path that checks the fast one (issue 7).
    pub plain_integral: bool,
    /// Which velocities the radiation terms act on ([`RadiationFrame::Advancing`] for every
    /// user-facing run).
    pub radiation_frame: RadiationFrame,
    /// The irregular sea (instead of `wave`): pressure integral in the summed field,
    /// diffraction summed over the components.
    pub sea: Option<&'a SeaExcitation>,
    sea_ws: IrregularWorkspace,
    sea_now: SeaInstant,
    ixx: f64,
    surge_mass: f64,
    hp_inverse: Matrix2<f64>,
    rho_g: f64,
    ws: Workspace,
}

impl<'a> Model<'a> {
    /// Set up the equations: `restoring` acts about `equilibrium` (depth of G m, trim rad).
    /// Panics never; a singular heave–pitch mass matrix cannot occur with positive mass and
    /// inertia and a symmetric-dominant added mass (checked by the caller's validation of the
    /// coefficients).
    pub fn new(
        ship: &'a Ship,
        wave: Option<RegularWave>,
        speed: f64,
        (alpha, beta): (f64, f64),
        (hydro, restoring): (&'a Coefficients, Stiffness),
        equilibrium: (f64, f64),
        heeling: HeelingSchedule,
    ) -> Self {
        let m = ship.mass;
        let iy = m * ship.kyy * ship.kyy;
        let mass = Matrix2::new(m + hydro.a33, hydro.a35, hydro.a53, iy + hydro.a55);
        let hp_inverse = mass
            .try_inverse()
            .unwrap_or_else(|| Matrix2::new(1.0 / m, 0.0, 0.0, 1.0 / iy));
        Model {
            ship,
            wave,
            speed,
            alpha,
            beta,
            hydro,
            restoring,
            equilibrium,
            heeling,
            plain_integral: false,
            radiation_frame: RadiationFrame::Advancing,
            sea: None,
            sea_ws: IrregularWorkspace::default(),
            sea_now: SeaInstant::default(),
            ixx: m * ship.kxx * ship.kxx,
            surge_mass: m + hydro.a11,
            hp_inverse,
            rho_g: ship.rho * ship.g,
            ws: Workspace::default(),
        }
    }

    /// All loads at time `t` (s) and state `y`.
    pub fn loads(&mut self, t: f64, y: &[f64; N]) -> LoadBreakdown {
        let pose = Pose {
            x_g: y[X],
            z_g: y[Z],
            heel: y[PHI],
            trim: y[THETA],
        };
        let sea = self.sea;
        if let Some(sea) = sea {
            sea.sea.at_into(t, y[X], &mut self.sea_now);
        }
        let l = match &self.wave {
            _ if sea.is_some() => irregular_loads(
                &self.ship.body,
                &pose,
                &self.sea_now,
                self.rho_g,
                &mut self.sea_ws,
            ),
            Some(w) if self.plain_integral => pressure_loads(
                &self.ship.body,
                &pose,
                &WaveAt { wave: w, t },
                self.rho_g,
                &mut self.ws,
            ),
            Some(w) => wave_loads(&self.ship.body, &pose, w, t, self.rho_g, &mut self.ws),
            None => pressure_loads(
                &self.ship.body,
                &pose,
                &StillWater,
                self.rho_g,
                &mut self.ws,
            ),
        };
        let k = pose.roll_moment(&l.moment);
        let h = self.hydro;
        let r = &self.restoring;
        let du = y[VX] - self.speed;
        let (vz, q) = (y[VZ], y[Q]);
        let (dz, dth) = (y[Z] - self.equilibrium.0, y[THETA] - self.equilibrium.1);
        let restoring = [0.0, -r.c33 * dz - r.c35 * dth, -r.c53 * dz - r.c55 * dth];
        let radiation_damping = match self.radiation_frame {
            RadiationFrame::Advancing => [
                -h.b11 * du,
                -h.b33 * vz - h.b35 * q + restoring[1],
                -h.b53 * vz - h.b55 * q + restoring[2],
            ],
            frame => {
                let (sp, cp) = y[PHI].sin_cos();
                let (st, ct) = y[THETA].sin_cos();
                // Body-axes velocities of G: u along x_b = (cos θ, 0, −sin θ), w along
                // z_b = (cos φ sin θ, −sin φ, cos φ cos θ) (Earth axes, Z down).
                let u = y[VX] * ct - vz * st;
                let w = (y[VX] * st + vz * ct) * cp;
                // The rotating-axes part of ẇ, v·ż_b, for the added-mass variant.
                let w_turn = match frame {
                    RadiationFrame::BodyVelocitiesAndAccelerations => {
                        q * cp * u - y[P] * sp * (y[VX] * st + vz * ct)
                    }
                    _ => 0.0,
                };
                let xb = -h.b11 * (u - self.speed);
                let zb = -h.b33 * w - h.b35 * q - h.a33 * w_turn;
                let mb = -h.b53 * w - h.b55 * q - h.a53 * w_turn;
                [
                    xb * ct + zb * cp * st,
                    -xb * st + zb * cp * ct + restoring[1],
                    mb * cp + restoring[2],
                ]
            }
        };
        let zero = Complex::new(0.0, 0.0);
        let diffraction = match &self.wave {
            _ if sea.is_some() => sea.map_or([0.0; 3], |s| s.diffraction_at(&self.sea_now)),
            Some(w) if h.f1_diff != zero || h.f3_diff != zero || h.f5_diff != zero => {
                let amp = w.amplitude * w.ramp(t);
                let (s, c) = w.phase(y[X], 0.0, t).sin_cos();
                let re = |f: Complex<f64>| amp * (f.re * c - f.im * s);
                [re(h.f1_diff), re(h.f3_diff), re(h.f5_diff)]
            }
            _ => [0.0; 3],
        };
        let p = y[P];
        LoadBreakdown {
            pressure: [l.force.x, l.force.z, k, l.moment.y],
            radiation_damping,
            diffraction,
            roll_damping: -self.ixx * (2.0 * self.alpha * p + self.beta * p.abs() * p),
            heeling: self.heeling.at(t, y[PHI]),
            control: {
                // X_ctrl = −(m + A11)[(Ẋ − V)/τ + ω_x² (X − V t)], ω_x = 2π/T_x.
                let wx = 2.0 * std::f64::consts::PI / SURGE_CONTROL_PERIOD_S;
                -self.surge_mass * (du / SURGE_CONTROL_TIME_S + wx * wx * (y[X] - self.speed * t))
            },
        }
    }
}

impl Model<'_> {
    /// dy/dt from the state `y` and the loads `f` acting on it: the kinematics, and the
    /// accelerations from the mass matrices (the heave–pitch one with the added mass of
    /// `hydro`). The radiation memory (`radiation`) adds its force to `f` first.
    #[inline]
    pub fn accelerate(&self, y: &[f64; N], f: &LoadBreakdown, dy: &mut [f64; N]) {
        let m = self.ship.mass;
        dy[X] = y[VX];
        dy[Z] = y[VZ];
        dy[PHI] = y[P];
        dy[THETA] = y[Q];
        dy[VX] = (f.pressure[0] + f.radiation_damping[0] + f.diffraction[0] + f.control)
            / self.surge_mass;
        let rhs = Vector2::new(
            m * self.ship.g + f.pressure[1] + f.radiation_damping[1] + f.diffraction[1],
            f.pressure[3] + f.radiation_damping[2] + f.diffraction[2],
        );
        let acc = self.hp_inverse * rhs;
        dy[VZ] = acc[0];
        dy[Q] = acc[1];
        dy[P] = (f.pressure[2] + f.roll_damping + f.heeling) / self.ixx;
    }
}

impl System<N> for Model<'_> {
    fn rhs(&mut self, t: f64, y: &[f64; N], dy: &mut [f64; N]) {
        let f = self.loads(t, y);
        self.accelerate(y, &f, dy);
    }
}
