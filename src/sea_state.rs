//! The scenario's irregular sea, `sea_state`: the third wave kind beside still water and the
//! regular `wave` (`docs/interface.md`). A long-crested head or following sea given by a
//! spectrum (JONSWAP, or ITTC/Bretschneider, by Hs and Tp or Tz) discretised into components
//! with random phases from a seed, or by an explicit list of components. This module is the
//! serde schema of the group and its checks (each message names the field:
//! `sea_state.tp_s`, `sea_state.components[2].omega_rad_s`) and its one resolve step into
//! the core's [`SeaInput`], with the sea's waves held to the regular wave's breaking limit;
//! the physics is in `sea`.
//!
//! Discretisation (`sea::spectrum`): `component_count` components (default 200) over the band
//! from the spectrum's 0.1 % to its 99 % energy point (or `omega_min_rad_s` …
//! `omega_max_rad_s`), laid out in octaves of wave number evenly spaced within each octave,
//! so that the record does not repeat itself (an even Δω spacing would repeat after 2π/Δω)
//! and the fast Horner evaluation applies; deterministic amplitudes scaled so that the
//! discretised sea has exactly the Hs asked for.
//! Depends on: serde, `schema` (the ranges), `sea` (spectra, components, the sea), `error`.

use crate::schema;
use crate::sea::spectrum::{Discretisation, Spectrum, WaveComponents};
use crate::sea::IrregularSea;
use crate::{Error, Result};
use serde::{Deserialize, Serialize};

/// Which spectrum, or explicit components.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum SpectrumName {
    /// JONSWAP (Hasselmann et al. 1973) with peak enhancement γ and widths σa, σb.
    #[default]
    Jonswap,
    /// ITTC / Bretschneider (two-parameter Pierson–Moskowitz).
    Ittc,
    /// The explicit `components` list.
    Components,
}

/// One explicit regular component ζ = a cos(k X cos μ − ω t + ε).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Component {
    /// Amplitude a (m), half the crest-to-trough height.
    pub amplitude_m: f64,
    /// Circular frequency ω (rad/s), Earth frame.
    pub omega_rad_s: f64,
    /// Phase ε (deg); 0: a crest at X = 0 at t = 0.
    #[serde(default)]
    pub phase_deg: f64,
}

/// The scenario's `sea_state` group.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SeaState {
    /// `jonswap`, `ittc` or `components`.
    pub spectrum: SpectrumName,
    /// Significant wave height Hs = 4√m0 (m).
    pub hs_m: f64,
    /// Peak period Tp (s); wins over `tz_s`.
    pub tp_s: Option<f64>,
    /// Mean zero-upcrossing period Tz (s), when `tp_s` is null.
    pub tz_s: Option<f64>,
    /// JONSWAP peak enhancement γ.
    pub gamma: f64,
    /// JONSWAP width below the peak σa.
    pub sigma_a: f64,
    /// JONSWAP width above the peak σb.
    pub sigma_b: f64,
    /// The explicit components (`spectrum: components`).
    pub components: Vec<Component>,
    /// Number of components of a spectrum's discretisation.
    pub component_count: u32,
    /// Lowest frequency of the band (rad/s); null: the spectrum's 0.1 % energy point.
    pub omega_min_rad_s: Option<f64>,
    /// Highest frequency of the band (rad/s); null: the spectrum's 99 % energy point.
    pub omega_max_rad_s: Option<f64>,
    /// Seed of the random phases.
    pub seed: u64,
    /// Heading (deg): 180 head sea, 0 following sea.
    pub heading_deg: f64,
}

impl Default for SeaState {
    fn default() -> Self {
        SeaState {
            spectrum: SpectrumName::Jonswap,
            hs_m: 4.0,
            tp_s: Some(10.0),
            tz_s: None,
            gamma: crate::sea::spectrum::JONSWAP_GAMMA,
            sigma_a: crate::sea::spectrum::JONSWAP_SIGMA_A,
            sigma_b: crate::sea::spectrum::JONSWAP_SIGMA_B,
            components: Vec::new(),
            component_count: 200,
            omega_min_rad_s: None,
            omega_max_rad_s: None,
            seed: 1,
            heading_deg: 180.0,
        }
    }
}

/// The irregular sea a scenario resolves to: the sea (no ramp; the time domain adds it) and
/// what it was made from.
#[derive(Clone, Debug, PartialEq)]
pub struct SeaInput {
    /// Components, heading.
    pub sea: IrregularSea,
    /// The spectrum (None for explicit components).
    pub spectrum: Option<Spectrum>,
    /// The frequency (rad/s) the constant radiation coefficients are taken at: the
    /// spectrum's peak, or the largest explicit component's frequency.
    pub representative_omega: f64,
}

impl SeaInput {
    /// Significant wave height of the discretised sea 4√m0 (m).
    pub fn hs(&self) -> f64 {
        self.sea.components.hs()
    }

    /// The regular wave standing for the sea where one frequency is needed (the constant
    /// coefficients, the start-up's length): height Hs (crest to trough), the
    /// representative frequency, the sea's heading; for one explicit component, exactly
    /// that component (height 2a).
    pub fn representative_wave(&self, g: f64) -> crate::waves::RegularWave {
        let c = &self.sea.components.components;
        let height = if c.len() == 1 && self.spectrum.is_none() {
            2.0 * c[0].amplitude
        } else {
            self.hs()
        };
        crate::waves::RegularWave::new(height, self.representative_omega, self.sea.heading, g)
    }
}

/// Prefix a field error of the `sea` module (`hs_m`) with the group (`sea_state.hs_m`).
fn in_group(e: Error) -> Error {
    match e {
        Error::InvalidField {
            field,
            value,
            reason,
        } => {
            let field = match field.as_str() {
                "components" => "sea_state.component_count".to_string(),
                f if f.starts_with("sea_state.") => field,
                f => format!("sea_state.{f}"),
            };
            Error::InvalidField {
                field,
                value,
                reason,
            }
        }
        other => other,
    }
}

impl SeaState {
    /// Check the group's fields against their `schema` ranges (only those the chosen
    /// spectrum uses) and the heading (head or following sea only).
    pub fn validate(&self) -> Result<()> {
        schema::SEA_HEADING.check(self.heading_deg)?;
        let c = self.heading_deg.to_radians().cos();
        if (c.abs() - 1.0).abs() > 1e-9 {
            return Err(Error::field(
                "sea_state.heading_deg",
                self.heading_deg,
                "must be 180 (head sea) or 0 (following sea): irregular seas are not oblique yet (a regular wave, wave.heading_deg, may come from any heading)",
            ));
        }
        match self.spectrum {
            SpectrumName::Components => {
                if self.components.is_empty() {
                    return Err(Error::field(
                        "sea_state.components",
                        "[]",
                        "spectrum `components` needs at least one {amplitude_m, omega_rad_s, phase_deg}",
                    ));
                }
                let most = crate::sea::spectrum::MAX_COMPONENTS;
                if self.components.len() > most {
                    return Err(Error::field(
                        "sea_state.components",
                        self.components.len(),
                        format!("at most {most} components"),
                    ));
                }
                for (i, c) in self.components.iter().enumerate() {
                    for (spec, name, v) in [
                        (&schema::SEA_AMPLITUDE, "amplitude_m", c.amplitude_m),
                        (&schema::SEA_OMEGA, "omega_rad_s", c.omega_rad_s),
                        (&schema::SEA_PHASE, "phase_deg", c.phase_deg),
                    ] {
                        spec.check(v).map_err(|e| match e {
                            Error::InvalidField { value, reason, .. } => Error::InvalidField {
                                field: format!("sea_state.components[{i}].{name}"),
                                value,
                                reason,
                            },
                            other => other,
                        })?;
                    }
                }
            }
            kind => {
                if !self.components.is_empty() {
                    return Err(Error::field(
                        "sea_state.components",
                        self.components.len(),
                        "explicit components need spectrum `components`; a spectrum is given by hs_m and tp_s or tz_s",
                    ));
                }
                schema::HS.check(self.hs_m)?;
                if let Some(tz) = self.tz_s {
                    schema::TZ.check(tz)?;
                }
                match (self.tp_s, self.tz_s) {
                    (Some(tp), _) => schema::TP.check(tp)?,
                    (None, Some(_)) => {}
                    (None, None) => {
                        return Err(Error::field(
                            "sea_state.tp_s",
                            "null",
                            "give the peak period tp_s or the zero-upcrossing period tz_s",
                        ))
                    }
                }
                if kind == SpectrumName::Jonswap {
                    schema::GAMMA.check(self.gamma)?;
                    schema::SIGMA_A.check(self.sigma_a)?;
                    schema::SIGMA_B.check(self.sigma_b)?;
                }
                schema::COMPONENT_COUNT.check(self.component_count as f64)?;
                for (spec, v) in [
                    (&schema::OMEGA_MIN, self.omega_min_rad_s),
                    (&schema::OMEGA_MAX, self.omega_max_rad_s),
                ] {
                    v.map_or(Ok(()), |v| spec.check(v))?;
                }
                if let (Some(lo), Some(hi)) = (self.omega_min_rad_s, self.omega_max_rad_s) {
                    if hi <= lo * 1.01 {
                        return Err(Error::field(
                            "sea_state.omega_max_rad_s",
                            hi,
                            format!("must be above sea_state.omega_min_rad_s ({lo} rad/s) by at least 1 %"),
                        ));
                    }
                }
            }
        }
        schema::SEED.check(self.seed as f64)?;
        Ok(())
    }

    /// The spectrum of the group (None for explicit components).
    pub fn spectrum(&self) -> Result<Option<Spectrum>> {
        let s = match (self.spectrum, self.tp_s, self.tz_s) {
            (SpectrumName::Components, _, _) => return Ok(None),
            (SpectrumName::Jonswap, Some(tp), _) => {
                Spectrum::jonswap_with_widths(self.hs_m, tp, self.gamma, self.sigma_a, self.sigma_b)
            }
            (SpectrumName::Jonswap, None, Some(tz)) => {
                // Tp from the exact moment ratio of the shape with these widths.
                let unit = Spectrum::jonswap_with_widths(
                    1.0,
                    10.0,
                    self.gamma,
                    self.sigma_a,
                    self.sigma_b,
                )
                .map_err(in_group)?;
                let ratio = unit.zero_upcrossing_period() / 10.0;
                Spectrum::jonswap_with_widths(
                    self.hs_m,
                    tz / ratio,
                    self.gamma,
                    self.sigma_a,
                    self.sigma_b,
                )
                .map_err(|e| match e {
                    Error::InvalidField { field, .. } if field == "tp_s" => Error::field(
                        "sea_state.tz_s",
                        tz,
                        format!(
                            "gives a peak period of {} s, outside [1, 40] s",
                            crate::error::shown_number(tz / ratio)
                        ),
                    ),
                    other => other,
                })
            }
            (SpectrumName::Ittc, Some(tp), _) => Spectrum::bretschneider(self.hs_m, tp),
            (SpectrumName::Ittc, None, Some(tz)) => Spectrum::bretschneider_tz(self.hs_m, tz),
            (_, None, None) => {
                return Err(Error::field(
                    "sea_state.tp_s",
                    "null",
                    "give the peak period tp_s or the zero-upcrossing period tz_s",
                ))
            }
        };
        s.map(Some).map_err(in_group)
    }

    /// The sea's waves against the breaking limit the regular wave is held to
    /// ([`BREAKING_STEEPNESS`](crate::scenario::BREAKING_STEEPNESS), H/λ = 1/7, in the same
    /// words as `wave.height_m`): a spectrum's significant wave (Hs against the peak
    /// wavelength λp = g Tp²/2π), then every component (height 2a against its wavelength
    /// 2πg/ω²; for a spectrum, named by `sea_state.hs_m` and the band that set it).
    fn check_breaking(
        &self,
        components: &WaveComponents,
        spectrum: Option<&Spectrum>,
        g: f64,
    ) -> Result<()> {
        use crate::error::shown_number as n;
        let limit = crate::scenario::BREAKING_STEEPNESS;
        if let Some(sp) = spectrum {
            let tp = sp.tp();
            let lambda_p = g * tp * tp / (2.0 * std::f64::consts::PI);
            let steep = self.hs_m / lambda_p;
            if steep > limit {
                return Err(Error::field(
                    "sea_state.hs_m",
                    self.hs_m,
                    format!(
                        "gives a significant steepness Hs/λp = {steep:.3} at the peak period {} s (λp = {} m), above the breaking limit 1/7 ≈ 0.143",
                        n(tp),
                        n(lambda_p)
                    ),
                ));
            }
        }
        for (i, c) in components.components.iter().enumerate() {
            let lambda = 2.0 * std::f64::consts::PI / c.k;
            let steep = 2.0 * c.amplitude / lambda;
            if steep <= limit {
                continue;
            }
            return Err(match spectrum {
                None => Error::field(
                    &format!("sea_state.components[{i}].amplitude_m"),
                    self.components.get(i).map_or(c.amplitude, |c| c.amplitude_m),
                    format!(
                        "gives steepness H/λ = {steep:.3} at {} rad/s (λ = {} m), above the breaking limit 1/7 ≈ 0.143",
                        n(c.omega),
                        n(lambda)
                    ),
                ),
                Some(_) => Error::field(
                    "sea_state.hs_m",
                    self.hs_m,
                    format!(
                        "puts a component of height {} m at {} rad/s (λ = {} m) into the band, steepness H/λ = {steep:.3}, above the breaking limit 1/7 ≈ 0.143: lower hs_m or widen sea_state.omega_min_rad_s … omega_max_rad_s",
                        n(2.0 * c.amplitude),
                        n(c.omega),
                        n(lambda)
                    ),
                ),
            });
        }
        Ok(())
    }

    /// The fields of the group that do not apply to its `spectrum` and were changed from
    /// their defaults: with explicit components, the spectrum's fields (`hs_m`, `tp_s`, …),
    /// which the sea ignores; for the notes.
    pub fn unused_fields(&self) -> Vec<&'static str> {
        if self.spectrum != SpectrumName::Components {
            return Vec::new();
        }
        let d = SeaState::default();
        [
            ("sea_state.hs_m", self.hs_m != d.hs_m),
            ("sea_state.tp_s", self.tp_s != d.tp_s),
            ("sea_state.tz_s", self.tz_s != d.tz_s),
            ("sea_state.gamma", self.gamma != d.gamma),
            ("sea_state.sigma_a", self.sigma_a != d.sigma_a),
            ("sea_state.sigma_b", self.sigma_b != d.sigma_b),
            (
                "sea_state.component_count",
                self.component_count != d.component_count,
            ),
            (
                "sea_state.omega_min_rad_s",
                self.omega_min_rad_s != d.omega_min_rad_s,
            ),
            (
                "sea_state.omega_max_rad_s",
                self.omega_max_rad_s != d.omega_max_rad_s,
            ),
        ]
        .into_iter()
        .filter_map(|(f, changed)| changed.then_some(f))
        .collect()
    }

    /// Resolve the group under gravity `g` (m/s²): the spectrum discretised with the seed, or
    /// the explicit components (degrees → radians), and the heading.
    pub fn resolve(&self, g: f64) -> Result<SeaInput> {
        self.validate()?;
        let spectrum = self.spectrum()?;
        let components = match &spectrum {
            Some(s) => {
                let d = Discretisation {
                    components: self.component_count as usize,
                    omega_min: self.omega_min_rad_s,
                    omega_max: self.omega_max_rad_s,
                    ..Discretisation::default()
                };
                WaveComponents::from_spectrum(s, &d, self.seed, g).map_err(in_group)?
            }
            None => {
                let list: Vec<(f64, f64, f64)> = self
                    .components
                    .iter()
                    .map(|c| (c.amplitude_m, c.omega_rad_s, c.phase_deg.to_radians()))
                    .collect();
                WaveComponents::explicit(&list, g).map_err(in_group)?
            }
        };
        let representative_omega = match &spectrum {
            Some(s) => s.peak_frequency(),
            None => {
                let mut best = &components.components[0];
                for c in &components.components {
                    if c.amplitude > best.amplitude {
                        best = c;
                    }
                }
                best.omega
            }
        };
        self.check_breaking(&components, spectrum.as_ref(), g)?;
        let sea = IrregularSea::new(components, self.heading_deg.to_radians()).map_err(in_group)?;
        Ok(SeaInput {
            sea,
            spectrum,
            representative_omega,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(json: &str) -> SeaState {
        serde_json::from_str(json).unwrap()
    }

    #[test]
    fn errors_name_the_field() {
        for (json, field) in [
            (r#"{"hs_m": 0}"#, "sea_state.hs_m"),
            (r#"{"tp_s": 0.5}"#, "sea_state.tp_s"),
            (r#"{"tp_s": null, "tz_s": 99}"#, "sea_state.tz_s"),
            (r#"{"tp_s": null}"#, "sea_state.tp_s"),
            (r#"{"gamma": 30}"#, "sea_state.gamma"),
            (r#"{"sigma_b": 0}"#, "sea_state.sigma_b"),
            (r#"{"component_count": 0}"#, "sea_state.component_count"),
            (r#"{"heading_deg": 90}"#, "sea_state.heading_deg"),
            (
                r#"{"omega_min_rad_s": 1.0, "omega_max_rad_s": 0.9}"#,
                "sea_state.omega_max_rad_s",
            ),
            (r#"{"spectrum": "components"}"#, "sea_state.components"),
            (
                r#"{"spectrum": "components", "components": [{"amplitude_m": 1, "omega_rad_s": 0.5}, {"amplitude_m": 1, "omega_rad_s": -1}]}"#,
                "sea_state.components[1].omega_rad_s",
            ),
            (
                r#"{"components": [{"amplitude_m": 1, "omega_rad_s": 0.5}]}"#,
                "sea_state.components",
            ),
        ] {
            let e = parse(json).resolve(9.81).unwrap_err().to_string();
            assert!(e.contains(&format!("`{field}`")), "{json}: {e}");
        }
    }

    #[test]
    fn a_spectrum_resolves_to_its_hs_and_tz_gives_tp() {
        let s = parse(r#"{"hs_m": 5, "tp_s": 11}"#).resolve(9.81).unwrap();
        assert!((s.hs() - 5.0).abs() < 1e-12);
        assert!((s.representative_omega - 2.0 * std::f64::consts::PI / 11.0).abs() < 1e-9);
        // ITTC by Tz: Tp = 1.4077 Tz.
        let s = parse(r#"{"spectrum": "ittc", "tp_s": null, "tz_s": 8}"#)
            .resolve(9.81)
            .unwrap();
        let tp = s.spectrum.unwrap().tp();
        assert!((tp / 8.0 - 1.4077).abs() < 1e-3, "{tp}");
        // JONSWAP by Tz: the resolved spectrum has that Tz.
        let s = parse(r#"{"tp_s": null, "tz_s": 8}"#).resolve(9.81).unwrap();
        let tz = s.spectrum.unwrap().zero_upcrossing_period();
        assert!((tz - 8.0).abs() < 1e-6, "{tz}");
    }
}
