//! Panel-code results in WAMIT's output format, as WAMIT, Capytaine, HAMS and BEMRosetta
//! write them: the `.1` file (added mass and damping) and the `.3` file (exciting forces;
//! also `.3fk` for Froude–Krylov and `.3sc` for scattering/diffraction).
//!
//! # The format and its conventions (WAMIT User Manual, ch. 4)
//! - `.1`: one line per entry, `PER I J Ā B̄`, whitespace separated, with
//!   Ā = A/(ρ L^k), B̄ = B/(ρ ω L^k), k = 3 (both modes translations), 4 (one rotation),
//!   5 (both rotations), L = ULEN. PER is the period (s); PER = 0 is the infinite-frequency
//!   limit and PER < 0 (−1) the zero-frequency limit, both with Ā only. (Capytaine's exporter
//!   labels these two the other way round; files from it with limit lines should be checked.)
//!   Some tools write frequency instead of period: [`FirstColumn`].
//! - `.3`: `PER β I |X̄| phase Re(X̄) Im(X̄)`, β in degrees, X̄ = X/(ρ g A L^m), m = 2 for
//!   forces, 3 for moments; complex amplitude for the time factor e^{+iωt} with the phase
//!   relative to the incident wave crest at the origin (ζ = A cos ωt there).
//! - Axes: x forward (the panel model must have its bow at +x), y to port, z up; modes 1–6
//!   surge, sway, heave (up), roll, pitch (about +y: bow DOWN), yaw; moments about the origin.
//!   β = 0 waves travel towards +x (following sea), β = 180° head sea: β is our μ.
//!
//! # Conversion to the tool's conventions (module docs of `hydrodynamics`)
//! 1. Dimensional values with ρ, g, ULEN.
//! 2. Excitation to e^{−iωt}: complex conjugate.
//! 3. Phase from the origin O to G: × e^{ik(x_O − x_G) cos μ}.
//! 4. Moments and coupling from O to G with the rigid-body transformation ξ_O = T ξ_G,
//!    T = [[1, 0, dz], [0, 1, −dx], [0, 0, 1]] on (surge, heave up, pitch bow down),
//!    A_G = Tᵀ A_O T, f_G = Tᵀ f_O, with (dx, dz) = O − G (x forward, z up).
//! 5. Heave and pitch signs flipped (ours: heave down, pitch bow up): A35, A53 keep their
//!    sign, f3 and f5 change theirs.
//!
//! Speed: the files are zero-speed results. At U > 0 the radiation coefficients are taken at
//! the encounter frequency with the forward-speed corrections of Salvesen, Tuck & Faltinsen
//! applied to them (A35 −= U/ω_e² B33, A53 += U/ω_e² B33, B35 += U A33, B53 −= U A33,
//! A55 += U²/ω_e² A33, B55 += U²/ω_e² B33), and the exciting forces at the wave frequency
//! without speed correction: an approximation, said in `method`.
//! Depends on: `hydrodynamics::Coefficients`, `error`.

use super::Coefficients;
use crate::{Error, Result};
use nalgebra::{Complex, Matrix3, Vector3};
use std::f64::consts::PI;

type C = Complex<f64>;

/// What the first column of a WAMIT file holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum FirstColumn {
    /// Wave period (s): WAMIT's default.
    #[default]
    Period,
    /// Circular frequency (rad/s).
    Frequency,
}

/// Non-dimensional added mass and damping at one frequency, 6×6, modes 1–6 at [0..6].
#[derive(Clone, Debug, PartialEq)]
pub struct RadiationAt {
    /// ω (rad/s).
    pub omega: f64,
    /// Ā (as in the file).
    pub a: [[f64; 6]; 6],
    /// B̄ (as in the file).
    pub b: [[f64; 6]; 6],
}

/// The contents of a `.1` file.
#[derive(Clone, Debug, PartialEq)]
pub struct WamitRadiation {
    /// File name.
    pub name: String,
    /// Finite frequencies, increasing.
    pub frequencies: Vec<RadiationAt>,
    /// Ā at zero frequency (PER < 0), if given.
    pub zero: Option<[[f64; 6]; 6]>,
    /// Ā at infinite frequency (PER = 0), if given.
    pub infinite: Option<[[f64; 6]; 6]>,
}

/// Non-dimensional exciting forces at one frequency and heading (WAMIT convention, e^{iωt}).
#[derive(Clone, Debug, PartialEq)]
pub struct ExcitationAt {
    /// ω (rad/s).
    pub omega: f64,
    /// β (deg) as in the file.
    pub heading_deg: f64,
    /// X̄ for modes 1–6 (zero where absent).
    pub x: [C; 6],
}

/// The contents of a `.3`-style file.
#[derive(Clone, Debug, PartialEq)]
pub struct WamitExcitation {
    /// File name.
    pub name: String,
    /// Rows, frequencies increasing.
    pub rows: Vec<ExcitationAt>,
}

fn number(name: &str, line: usize, field: &str, what: &str) -> Result<f64> {
    let v: std::result::Result<f64, _> = field.replace(['D', 'd'], "E").parse();
    match v {
        Ok(x) if x.is_finite() => Ok(x),
        _ => Err(Error::HullFormat {
            name: name.to_string(),
            reason: format!("line {line}: {what} `{field}` is not a number"),
        }),
    }
}

fn mode(name: &str, line: usize, field: &str) -> Result<usize> {
    match field.parse::<usize>() {
        Ok(m) if (1..=6).contains(&m) => Ok(m - 1),
        _ => Err(Error::HullFormat {
            name: name.to_string(),
            reason: format!("line {line}: mode index `{field}` is not 1…6"),
        }),
    }
}

fn data_lines(text: &str) -> impl Iterator<Item = (usize, Vec<&str>)> {
    text.lines().enumerate().filter_map(|(i, l)| {
        let t = l.trim();
        if t.is_empty() || t.starts_with('#') || t.starts_with('%') || t.starts_with('!') {
            None
        } else {
            Some((i + 1, t.split_whitespace().collect()))
        }
    })
}

fn to_omega(name: &str, line: usize, v: f64, col: FirstColumn) -> Result<f64> {
    let w = match col {
        FirstColumn::Period => 2.0 * PI / v,
        FirstColumn::Frequency => v,
    };
    if w.is_finite() && w > 0.0 {
        Ok(w)
    } else {
        Err(Error::HullFormat {
            name: name.to_string(),
            reason: format!("line {line}: bad period/frequency {v}"),
        })
    }
}

/// Read a `.1` file whose first column is the period.
pub fn read_wamit_1(name: &str, text: &str) -> Result<WamitRadiation> {
    read_wamit_1_with(name, text, FirstColumn::Period)
}

/// Read a `.1` file.
pub fn read_wamit_1_with(name: &str, text: &str, col: FirstColumn) -> Result<WamitRadiation> {
    let mut freqs: Vec<RadiationAt> = Vec::new();
    let mut zero: Option<[[f64; 6]; 6]> = None;
    let mut inf: Option<[[f64; 6]; 6]> = None;
    for (line, f) in data_lines(text) {
        if f.len() < 4 || f.len() > 5 {
            return Err(Error::HullFormat {
                name: name.to_string(),
                reason: format!(
                    "line {line}: expected `PER I J A B` (or `PER I J A` for PER ≤ 0), found {} fields",
                    f.len()
                ),
            });
        }
        let per = number(name, line, f[0], "period")?;
        let (i, j) = (mode(name, line, f[1])?, mode(name, line, f[2])?);
        let a = number(name, line, f[3], "added mass")?;
        let limit = match col {
            FirstColumn::Period => per <= 0.0,
            FirstColumn::Frequency => false,
        };
        if limit {
            let slot = if per == 0.0 { &mut inf } else { &mut zero };
            slot.get_or_insert([[0.0; 6]; 6])[i][j] = a;
            continue;
        }
        if f.len() != 5 {
            return Err(Error::HullFormat {
                name: name.to_string(),
                reason: format!("line {line}: expected `PER I J A B`: the damping is missing"),
            });
        }
        let b = number(name, line, f[4], "damping")?;
        let w = to_omega(name, line, per, col)?;
        let idx = match freqs.iter().position(|r| (r.omega - w).abs() <= 1e-12 * w) {
            Some(p) => p,
            None => {
                freqs.push(RadiationAt {
                    omega: w,
                    a: [[0.0; 6]; 6],
                    b: [[0.0; 6]; 6],
                });
                freqs.len() - 1
            }
        };
        freqs[idx].a[i][j] = a;
        freqs[idx].b[i][j] = b;
    }
    if freqs.is_empty() {
        return Err(Error::HullFormat {
            name: name.to_string(),
            reason: "no added-mass and damping lines at a finite frequency".into(),
        });
    }
    freqs.sort_by(|a, b| a.omega.total_cmp(&b.omega));
    Ok(WamitRadiation {
        name: name.to_string(),
        frequencies: freqs,
        zero,
        infinite: inf,
    })
}

/// Read a `.3` (or `.3fk`, `.3sc`) file whose first column is the period.
pub fn read_wamit_3(name: &str, text: &str) -> Result<WamitExcitation> {
    read_wamit_3_with(name, text, FirstColumn::Period)
}

/// Read a `.3`-style file.
pub fn read_wamit_3_with(name: &str, text: &str, col: FirstColumn) -> Result<WamitExcitation> {
    let mut rows: Vec<ExcitationAt> = Vec::new();
    for (line, f) in data_lines(text) {
        if f.len() != 7 {
            return Err(Error::HullFormat {
                name: name.to_string(),
                reason: format!(
                    "line {line}: expected `PER BETA I MOD PHASE RE IM`, found {} fields",
                    f.len()
                ),
            });
        }
        let per = number(name, line, f[0], "period")?;
        let w = to_omega(name, line, per, col)?;
        let beta = number(name, line, f[1], "heading")?;
        let i = mode(name, line, f[2])?;
        let md = number(name, line, f[3], "modulus")?;
        let ph = number(name, line, f[4], "phase")?;
        let x = C::new(
            number(name, line, f[5], "real part")?,
            number(name, line, f[6], "imaginary part")?,
        );
        let tol = 1e-3 * md.abs().max(x.norm()) + 1e-9;
        if (x.norm() - md.abs()).abs() > tol
            || (md > 0.0 && (C::from_polar(md, ph.to_radians()) - x).norm() > 2e-3 * md + 1e-9)
        {
            return Err(Error::HullFormat {
                name: name.to_string(),
                reason: format!(
                    "line {line}: modulus {md} and phase {ph}° disagree with Re {} and Im {}",
                    x.re, x.im
                ),
            });
        }
        let idx = match rows
            .iter()
            .position(|r| (r.omega - w).abs() <= 1e-12 * w && (r.heading_deg - beta).abs() <= 1e-9)
        {
            Some(p) => p,
            None => {
                rows.push(ExcitationAt {
                    omega: w,
                    heading_deg: beta,
                    x: [C::new(0.0, 0.0); 6],
                });
                rows.len() - 1
            }
        };
        rows[idx].x[i] = x;
    }
    if rows.is_empty() {
        return Err(Error::HullFormat {
            name: name.to_string(),
            reason: "no exciting-force lines".into(),
        });
    }
    rows.sort_by(|a, b| a.omega.total_cmp(&b.omega));
    Ok(WamitExcitation {
        name: name.to_string(),
        rows,
    })
}

/// Write a `.1` file (period first column), all 36 entries per frequency.
pub fn write_wamit_1(r: &WamitRadiation) -> String {
    let mut s = String::new();
    let lim = |per: f64, a: &[[f64; 6]; 6], s: &mut String| {
        for (i, row) in a.iter().enumerate() {
            for (j, v) in row.iter().enumerate() {
                s.push_str(&format!("{per:14.6E} {:5} {:5} {v:14.6E}\n", i + 1, j + 1));
            }
        }
    };
    if let Some(a) = &r.zero {
        lim(-1.0, a, &mut s);
    }
    if let Some(a) = &r.infinite {
        lim(0.0, a, &mut s);
    }
    for f in &r.frequencies {
        let per = 2.0 * PI / f.omega;
        for i in 0..6 {
            for j in 0..6 {
                s.push_str(&format!(
                    "{per:14.6E} {:5} {:5} {:14.6E} {:14.6E}\n",
                    i + 1,
                    j + 1,
                    f.a[i][j],
                    f.b[i][j]
                ));
            }
        }
    }
    s
}

/// Write a `.3`-style file (period first column).
pub fn write_wamit_3(x: &WamitExcitation) -> String {
    let mut s = String::new();
    for r in &x.rows {
        let per = 2.0 * PI / r.omega;
        for (i, v) in r.x.iter().enumerate() {
            s.push_str(&format!(
                "{per:14.6E} {:10.4} {:5} {:14.6E} {:10.4} {:14.6E} {:14.6E}\n",
                r.heading_deg,
                i + 1,
                v.norm(),
                v.arg().to_degrees(),
                v.re,
                v.im
            ));
        }
    }
    s
}

/// Rigid-body transformation from G to the file origin on (surge, heave up, pitch bow down).
fn transform(origin: [f64; 2]) -> Matrix3<f64> {
    Matrix3::new(1.0, 0.0, origin[1], 0.0, 1.0, -origin[0], 0.0, 0.0, 1.0)
}

/// Our signs from WAMIT's: heave and pitch flip.
const SIGNS: [f64; 3] = [1.0, -1.0, -1.0];
const MODES: [usize; 3] = [0, 2, 4];

fn dim_power(i: usize, j: usize) -> i32 {
    3 + (i >= 3) as i32 + (j >= 3) as i32
}

/// Panel-code results ready to give [`Coefficients`].
#[derive(Clone, Debug, PartialEq)]
pub struct PanelCodeResults {
    /// From the `.1` file.
    pub radiation: WamitRadiation,
    /// Total exciting force (`.3`), if read.
    pub total: Option<WamitExcitation>,
    /// Froude–Krylov part (`.3fk`), if read.
    pub froude_krylov: Option<WamitExcitation>,
    /// Diffraction (scattering) part (`.3sc`), if read.
    pub diffraction: Option<WamitExcitation>,
    /// Position of the files' origin relative to G: [x forward, z up] (m).
    pub origin: [f64; 2],
}

impl PanelCodeResults {
    /// Results from a `.1` file and any two of the total, Froude–Krylov and diffraction
    /// exciting forces (the third is their sum or difference). Origin at G until
    /// [`PanelCodeResults::with_origin`].
    pub fn new(
        radiation: WamitRadiation,
        total: Option<WamitExcitation>,
        froude_krylov: Option<WamitExcitation>,
        diffraction: Option<WamitExcitation>,
    ) -> Result<PanelCodeResults> {
        let n = [&total, &froude_krylov, &diffraction]
            .iter()
            .filter(|x| x.is_some())
            .count();
        if n < 2 {
            return Err(Error::HullFormat {
                name: radiation.name.clone(),
                reason: "the exciting forces need two of: total (.3), Froude–Krylov (.3fk), diffraction (.3sc)".into(),
            });
        }
        Ok(PanelCodeResults {
            radiation,
            total,
            froude_krylov,
            diffraction,
            origin: [0.0, 0.0],
        })
    }

    /// Say where the files' origin is relative to G (m): `dx` forward, `dz` up.
    pub fn with_origin(mut self, dx: f64, dz: f64) -> Self {
        self.origin = [dx, dz];
        self
    }

    /// Coefficients at wave frequency `omega` (rad/s), speed (m/s), heading (rad), for water
    /// density `rho`, gravity `g` and the files' length scale `ulen` (m), interpolated
    /// linearly in frequency, converted to the tool's conventions.
    pub fn coefficients(
        &self,
        omega: f64,
        speed: f64,
        heading: f64,
        rho: f64,
        g: f64,
        ulen: f64,
    ) -> Result<Coefficients> {
        let name = &self.radiation.name;
        let bad = |reason: String| Error::HullFormat {
            name: name.clone(),
            reason,
        };
        if !(omega > 0.0 && rho > 0.0 && g > 0.0 && ulen > 0.0 && speed.is_finite()) {
            return Err(bad(format!(
                "bad arguments: ω {omega}, ρ {rho}, g {g}, ULEN {ulen}, U {speed}"
            )));
        }
        let k = omega * omega / g;
        let we = omega - k * speed * heading.cos();
        let sigma = we.abs();
        let (a, b) = self.radiation_at(sigma, rho, ulen)?;
        let t = transform(self.origin);
        let (ag, bg) = (t.transpose() * a * t, t.transpose() * b * t);
        let s = |m: &Matrix3<f64>, i: usize, j: usize| m[(i, j)] * SIGNS[i] * SIGNS[j];
        let mut c = [[0.0; 3]; 3];
        let mut d = [[0.0; 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                c[i][j] = s(&ag, i, j);
                d[i][j] = s(&bg, i, j);
            }
        }
        let mut note = String::new();
        if speed != 0.0 {
            let (uw2, uu2) = (speed / (sigma * sigma), (speed / sigma).powi(2));
            let (a33, b33) = (c[1][1], d[1][1]);
            c[1][2] -= uw2 * b33;
            c[2][1] += uw2 * b33;
            d[1][2] += speed * a33;
            d[2][1] -= speed * a33;
            c[2][2] += uu2 * a33;
            d[2][2] += uu2 * b33;
            note = format!(
                "; U = {speed} m/s: A and B of the zero-speed files at ω_e = {sigma:.4} rad/s with STF's forward-speed corrections, exciting forces of the zero-speed files at ω (an approximation)"
            );
        }
        let mu_deg = heading.to_degrees();
        let exc = |x: &Option<WamitExcitation>| -> Result<Option<[C; 3]>> {
            match x {
                None => Ok(None),
                Some(x) => Ok(Some(
                    self.excitation_at(x, omega, mu_deg, rho, g, ulen, k, heading)?,
                )),
            }
        };
        let (tot, fk, dif) = (
            exc(&self.total)?,
            exc(&self.froude_krylov)?,
            exc(&self.diffraction)?,
        );
        let sub = |p: [C; 3], q: [C; 3]| [p[0] - q[0], p[1] - q[1], p[2] - q[2]];
        let (fk, dif) = match (tot, fk, dif) {
            (_, Some(f), Some(d)) => (f, d),
            (Some(t), Some(f), None) => (f, sub(t, f)),
            (Some(t), None, Some(d)) => (sub(t, d), d),
            _ => return Err(bad("exciting forces missing".into())),
        };
        Ok(Coefficients {
            omega,
            omega_e: sigma,
            a11: c[0][0],
            a33: c[1][1],
            a35: c[1][2],
            a53: c[2][1],
            a55: c[2][2],
            b11: d[0][0],
            b33: d[1][1],
            b35: d[1][2],
            b53: d[2][1],
            b55: d[2][2],
            f1_fk: fk[0],
            f3_fk: fk[1],
            f5_fk: fk[2],
            f1_diff: dif[0],
            f3_diff: dif[1],
            f5_diff: dif[2],
            method: format!(
                "panel-code results (WAMIT format, {name}), linear interpolation in frequency, reference point moved from the files' origin ({:.3}, {:.3}) m to G, converted to heave down / pitch bow up{note}",
                self.origin[0], self.origin[1]
            ),
        })
    }

    /// Dimensional 3×3 (surge, heave up, pitch bow down) A and B at the origin, at σ.
    fn radiation_at(
        &self,
        sigma: f64,
        rho: f64,
        ulen: f64,
    ) -> Result<(Matrix3<f64>, Matrix3<f64>)> {
        let r = &self.radiation;
        let dim = |abar: &[[f64; 6]; 6], bbar: Option<&[[f64; 6]; 6]>, w: f64| {
            let mut a = Matrix3::zeros();
            let mut b = Matrix3::zeros();
            for (p, &i) in MODES.iter().enumerate() {
                for (q, &j) in MODES.iter().enumerate() {
                    let s = rho * ulen.powi(dim_power(i, j));
                    a[(p, q)] = abar[i][j] * s;
                    if let Some(bb) = bbar {
                        b[(p, q)] = bb[i][j] * s * w;
                    }
                }
            }
            (a, b)
        };
        let f = &r.frequencies;
        let (lo, hi) = (f[0].omega, f[f.len() - 1].omega);
        // Periods are written with 6–7 digits: frequencies within 1e-5 count as in range.
        let sigma = if (sigma - lo).abs() <= 1e-5 * lo {
            lo
        } else if (sigma - hi).abs() <= 1e-5 * hi {
            hi
        } else {
            sigma
        };
        if sigma > hi {
            return Err(Error::HullFormat {
                name: r.name.clone(),
                reason: format!(
                    "encounter frequency {sigma:.4} rad/s above the highest frequency of the file, {hi:.4} rad/s"
                ),
            });
        }
        if sigma < lo {
            let Some(z) = &r.zero else {
                return Err(Error::HullFormat {
                    name: r.name.clone(),
                    reason: format!(
                        "encounter frequency {sigma:.4} rad/s below the lowest frequency of the file, {lo:.4} rad/s, and no zero-frequency (PER < 0) lines"
                    ),
                });
            };
            let (a0, _) = dim(z, None, 0.0);
            let (a1, b1) = dim(&f[0].a, Some(&f[0].b), lo);
            let t = sigma / lo;
            return Ok((a0 * (1.0 - t) + a1 * t, b1 * t));
        }
        let p = f
            .partition_point(|x| x.omega <= sigma)
            .clamp(1, f.len().max(2) - 1);
        let (p0, p1) = if f.len() == 1 { (0, 0) } else { (p - 1, p) };
        let (a0, b0) = dim(&f[p0].a, Some(&f[p0].b), f[p0].omega);
        let (a1, b1) = dim(&f[p1].a, Some(&f[p1].b), f[p1].omega);
        let t = if p1 == p0 {
            0.0
        } else {
            ((sigma - f[p0].omega) / (f[p1].omega - f[p0].omega)).clamp(0.0, 1.0)
        };
        Ok((a0 * (1.0 - t) + a1 * t, b0 * (1.0 - t) + b1 * t))
    }

    /// Dimensional exciting force in our conventions at ω for heading μ (deg).
    #[allow(clippy::too_many_arguments)]
    fn excitation_at(
        &self,
        x: &WamitExcitation,
        omega: f64,
        mu_deg: f64,
        rho: f64,
        g: f64,
        ulen: f64,
        k: f64,
        heading: f64,
    ) -> Result<[C; 3]> {
        let wrap = |d: f64| (d % 360.0 + 360.0) % 360.0;
        let rows: Vec<&ExcitationAt> = x
            .rows
            .iter()
            .filter(|r| {
                let d = (wrap(r.heading_deg) - wrap(mu_deg)).abs();
                d.min(360.0 - d) < 0.5
            })
            .collect();
        if rows.is_empty() {
            return Err(Error::HullFormat {
                name: x.name.clone(),
                reason: format!("no exciting forces for heading {mu_deg:.1}°"),
            });
        }
        let (lo, hi) = (rows[0].omega, rows[rows.len() - 1].omega);
        if omega < lo * (1.0 - 1e-5) || omega > hi * (1.0 + 1e-5) {
            return Err(Error::HullFormat {
                name: x.name.clone(),
                reason: format!(
                    "wave frequency {omega:.4} rad/s outside the file's range {lo:.4}–{hi:.4} rad/s"
                ),
            });
        }
        let p = rows
            .partition_point(|r| r.omega <= omega)
            .clamp(1, rows.len().max(2) - 1);
        let (r0, r1) = if rows.len() == 1 {
            (rows[0], rows[0])
        } else {
            (rows[p - 1], rows[p])
        };
        let t = if r1.omega == r0.omega {
            0.0
        } else {
            ((omega - r0.omega) / (r1.omega - r0.omega)).clamp(0.0, 1.0)
        };
        let mut f = Vector3::<C>::zeros();
        for (q, &i) in MODES.iter().enumerate() {
            let s = rho * g * ulen.powi(if i >= 3 { 3 } else { 2 });
            let v = r0.x[i] * (1.0 - t) + r1.x[i] * t;
            f[q] = v.conj() * s;
        }
        let shift = C::from_polar(1.0, k * self.origin[0] * heading.cos());
        let tt = transform(self.origin).transpose().map(|v| C::new(v, 0.0));
        let fg = tt * f * shift;
        Ok([fg[0] * SIGNS[0], fg[1] * SIGNS[1], fg[2] * SIGNS[2]])
    }
}

/// Files in WAMIT format from coefficients in the tool's conventions (zero speed, one
/// heading), the inverse of [`PanelCodeResults::coefficients`] with the origin at G:
/// (`.1`, `.3` total, `.3fk`).
pub fn from_coefficients(
    name: &str,
    coeffs: &[Coefficients],
    heading: f64,
    rho: f64,
    g: f64,
    ulen: f64,
) -> (WamitRadiation, WamitExcitation, WamitExcitation) {
    let mut freqs = Vec::new();
    let mut tot = Vec::new();
    let mut fk = Vec::new();
    for c in coeffs {
        let am = [[c.a11, 0.0, 0.0], [0.0, c.a33, c.a35], [0.0, c.a53, c.a55]];
        let bm = [[c.b11, 0.0, 0.0], [0.0, c.b33, c.b35], [0.0, c.b53, c.b55]];
        let mut a = [[0.0; 6]; 6];
        let mut b = [[0.0; 6]; 6];
        for (p, &i) in MODES.iter().enumerate() {
            for (q, &j) in MODES.iter().enumerate() {
                let s = rho * ulen.powi(dim_power(i, j));
                a[i][j] = am[p][q] * SIGNS[p] * SIGNS[q] / s;
                b[i][j] = bm[p][q] * SIGNS[p] * SIGNS[q] / (s * c.omega_e);
            }
        }
        freqs.push(RadiationAt {
            omega: c.omega_e,
            a,
            b,
        });
        let e = c.excitation();
        let f = [c.f1_fk, c.f3_fk, c.f5_fk];
        let row = |v: [C; 3]| {
            let mut x = [C::new(0.0, 0.0); 6];
            for (q, &i) in MODES.iter().enumerate() {
                let s = rho * g * ulen.powi(if i >= 3 { 3 } else { 2 });
                x[i] = (v[q] * SIGNS[q] / s).conj();
            }
            ExcitationAt {
                omega: c.omega,
                heading_deg: heading.to_degrees(),
                x,
            }
        };
        tot.push(row(e));
        fk.push(row(f));
    }
    (
        WamitRadiation {
            name: format!("{name}.1"),
            frequencies: freqs,
            zero: None,
            infinite: None,
        },
        WamitExcitation {
            name: format!("{name}.3"),
            rows: tot,
        },
        WamitExcitation {
            name: format!("{name}.3fk"),
            rows: fk,
        },
    )
}
