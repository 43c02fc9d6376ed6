//! Regular deep-water (Airy) waves with a heading: elevation, depth of a point below the
//! instantaneous surface, and the stretched pressure of `docs/model.md`. Earth frame: X along
//! the ship's course, Y to starboard, Z down from the still water level; the elevation ζ is
//! positive up. Also the conversions between frequency, period, wave length and encounter
//! frequency that the page shows, and the heading in words. Depends on: `error` (a number's
//! shown form).

use std::f64::consts::PI;

/// A regular wave ζ(X, Y, t) = a·r(t)·cos(k (X cos μ − Y sin μ) − ω t), deep water
/// (k = ω²/g), travelling towards heading μ (0 = along the ship's course: following sea;
/// π = against it: head sea; π/2: towards port, a beam sea from starboard, with Y to
/// starboard). r(t) is the start-up ramp.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RegularWave {
    /// Amplitude a (m), half the crest-to-trough height.
    pub amplitude: f64,
    /// Circular frequency ω (rad/s), in the Earth frame.
    pub omega: f64,
    /// Wave number k = ω²/g (rad/m).
    pub k: f64,
    /// Heading μ (rad): 0 following sea, π head sea.
    pub heading: f64,
    /// The ramp rises smoothly from 0 at t = `ramp_start` to 1 at `ramp_start + ramp_duration` (s).
    pub ramp_start: f64,
    /// Duration of the ramp (s); 0 means no ramp.
    pub ramp_duration: f64,
    /// cos μ and sin μ, cached.
    cos_mu: f64,
    sin_mu: f64,
}

impl RegularWave {
    /// A wave of height `height` (m, crest to trough), frequency `omega` (rad/s) and heading
    /// `heading` (rad), with gravity `g` (m/s²); no ramp.
    pub fn new(height: f64, omega: f64, heading: f64, g: f64) -> Self {
        RegularWave {
            amplitude: 0.5 * height,
            omega,
            k: omega * omega / g,
            heading,
            ramp_start: 0.0,
            ramp_duration: 0.0,
            cos_mu: heading.cos(),
            sin_mu: heading.sin(),
        }
    }

    /// Wave length λ = 2π/k (m).
    pub fn length(&self) -> f64 {
        2.0 * PI / self.k
    }

    /// Set the start-up ramp: from `start` (s) over `duration` (s).
    pub fn with_ramp(mut self, start: f64, duration: f64) -> Self {
        self.ramp_start = start;
        self.ramp_duration = duration.max(0.0);
        self
    }

    /// Ramp factor r(t) ∈ [0, 1]: [`ramp`] over this wave's start and duration.
    #[inline]
    pub fn ramp(&self, t: f64) -> f64 {
        ramp(t, self.ramp_start, self.ramp_duration)
    }

    /// Phase k (X cos μ − Y sin μ) − ω t (rad) at Earth point (X, Y) (m) and time t (s).
    #[inline]
    pub fn phase(&self, x: f64, y: f64, t: f64) -> f64 {
        self.k * (x * self.cos_mu - y * self.sin_mu) - self.omega * t
    }

    /// Elevation ζ (m, positive up) at Earth point (X, Y) (m) and time t (s).
    #[inline]
    pub fn elevation(&self, x: f64, y: f64, t: f64) -> f64 {
        self.amplitude * self.ramp(t) * self.phase(x, y, t).cos()
    }

    /// Encounter frequency (rad/s) for a ship advancing at `speed` (m/s) along +X:
    /// ω_e = |ω − k V cos μ|.
    pub fn encounter_frequency(&self, speed: f64) -> f64 {
        (self.omega - self.k * speed * self.cos_mu).abs()
    }
}

/// Deep-water wave length λ = 2π g/ω² (m) of the frequency `omega` (rad/s) under gravity `g`
/// (m/s²).
pub fn wavelength(omega: f64, g: f64) -> f64 {
    2.0 * PI * g / (omega * omega)
}

/// Deep-water frequency ω = √(2π g/λ) (rad/s) of the wave length `length` (m) under gravity
/// `g` (m/s²): the inverse of [`wavelength`].
pub fn omega_of_wavelength(length: f64, g: f64) -> f64 {
    (2.0 * PI * g / length).sqrt()
}

/// Period T = 2π/ω (s) of the circular frequency `omega` (rad/s); also ω = 2π/T.
pub fn period(omega: f64) -> f64 {
    2.0 * PI / omega
}

/// Encounter frequency ω_e = |ω − k V cos μ| (rad/s), k = ω²/g, of a wave of frequency
/// `omega` (rad/s) and heading `heading` (rad: π head sea, 0 following sea) for a ship at
/// `speed` (m/s) under gravity `g` (m/s²); as [`RegularWave::encounter_frequency`].
pub fn encounter_frequency(omega: f64, speed: f64, heading: f64, g: f64) -> f64 {
    RegularWave::new(0.0, omega, heading, g).encounter_frequency(speed)
}

/// Whether the heading `heading` (rad) is oblique: neither a head nor a following sea, i.e.
/// cos μ is not exactly ±1. At 0 and π (and their multiples) the model is the 2-heading one of
/// every earlier result, bit for bit.
#[inline]
pub fn is_oblique(heading: f64) -> bool {
    heading.cos().abs() != 1.0
}

/// sin μ of the heading `heading` (rad) for the transverse phase −k Y sin μ of the strip and
/// frequency-domain terms: exactly 0 in a head or following sea ([`is_oblique`] false; sin π
/// is 1.2e-16, not 0), sin μ otherwise.
#[inline]
pub fn transverse_sin(heading: f64) -> f64 {
    if is_oblique(heading) {
        heading.sin()
    } else {
        0.0
    }
}

/// The heading `heading` (rad) in words: "head sea", "following sea", or for an oblique
/// heading "beam sea from starboard", "bow quartering sea from port", … with the angle in
/// degrees folded to (−180°, 180°].
pub fn heading_words(heading: f64) -> String {
    if !is_oblique(heading) {
        return if heading.cos() < 0.0 {
            "head sea"
        } else {
            "following sea"
        }
        .into();
    }
    let deg = heading_deg_folded(heading);
    // μ > 0: the waves travel towards port, so they come from starboard.
    let side = if deg > 0.0 { "starboard" } else { "port" };
    let a = deg.abs();
    let kind = if (a - 90.0).abs() < 1e-9 {
        "beam sea"
    } else if a > 90.0 {
        "bow quartering sea"
    } else {
        "stern quartering sea"
    };
    format!(
        "{kind} from {side} (heading {}°)",
        crate::error::shown_number(deg)
    )
}

/// The heading `heading` (rad) in degrees folded to (−180°, 180°].
pub fn heading_deg_folded(heading: f64) -> f64 {
    let d = heading.to_degrees().rem_euclid(360.0);
    if d > 180.0 {
        d - 360.0
    } else {
        d
    }
}

/// The stretched pressure head p/(ρg) (m) at depth `z` (m, positive down from the still water
/// level) under a surface of elevation `zeta` (m) with wave number `k` (rad/m):
/// ζ e^{−k(z+ζ)} + z, zero on the surface z = −ζ (Wheeler-type stretching of the linear
/// dynamic pressure, `docs/model.md`). Only meaningful where the point is wet (z + ζ > 0).
#[inline]
pub fn stretched_pressure_head(z: f64, zeta: f64, k: f64) -> f64 {
    zeta * (-k * (z + zeta)).exp() + z
}

/// The start-up ramp of every sea (the regular wave's and the irregular sea's): 0 before
/// `start` (s), 1 after `start + duration` (s), the C¹ smoothstep 3s² − 2s³ of
/// s = (t − start)/duration between; 1 at all times when `duration` ≤ 0 (no ramp).
#[inline]
pub fn ramp(t: f64, start: f64, duration: f64) -> f64 {
    if duration <= 0.0 {
        return 1.0;
    }
    let s = ((t - start) / duration).clamp(0.0, 1.0);
    s * s * (3.0 - 2.0 * s)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn conversions_invert_each_other() {
        let g = 9.81;
        for w in [0.3, 0.6283, 1.3] {
            let l = wavelength(w, g);
            assert!((omega_of_wavelength(l, g) - w).abs() < 1e-12 * w);
            assert!((period(period(w)) - w).abs() < 1e-12 * w);
        }
        // λ = Lpp for DTMB 5415 (142 m): ω = 0.659 rad/s, T = 9.54 s.
        assert!((omega_of_wavelength(142.0, g) - 0.6589).abs() < 1e-4);
        // Head sea adds k V, following sea takes it off; zero speed is ω.
        let (w, v) = (0.6283, 7.8);
        let k = w * w / g;
        assert!((encounter_frequency(w, v, PI, g) - (w + k * v)).abs() < 1e-12);
        assert!((encounter_frequency(w, v, 0.0, g) - (w - k * v).abs()).abs() < 1e-12);
        assert_eq!(encounter_frequency(w, 0.0, 0.0, g), w);
    }
}
