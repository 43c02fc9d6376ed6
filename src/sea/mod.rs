//! Irregular seas, radiation memory and the statistics of the dynamic angle (issue 16): the
//! physics the time-domain model calls when the sea is a sea state rather than one regular
//! wave.
//!
//! - [`spectrum`]: wave spectra (JONSWAP, ITTC/Bretschneider) given by Hs and Tp or Tz, and
//!   their discretisation into components with seeded random phases ([`WaveComponents`]);
//! - [`irregular`]: the long-crested head or following sea built from the components:
//!   elevation and stretched pressure at points, the fast evaluation by Horner's scheme on
//!   runs of evenly spaced wave numbers, and a [`crate::pressure::FreeSurface`] for the
//!   pressure integral;
//! - [`excitation`]: the sea as the time-domain model meets it: ramp, and the linear
//!   diffraction force of each component at its own encounter frequency;
//! - [`strip`]: the sea at one instant as piecewise Chebyshev series along the hull's strip of
//!   X, the fast evaluation of the pressure integral's many points;
//! - [`loads`]: the pressure integral in the irregular sea arranged for speed (batched);
//! - [`radiation_memory`]: the Cummins form of the radiation forces: A∞ (Ogilvie), the
//!   retardation function K(t) and a fitted stable, passive state-space model of the memory;
//! - [`statistics`]: exceedance probabilities with confidence intervals, empirical
//!   distributions, Rayleigh and Weibull fits of maxima and the most probable largest value.
//!
//! SI units and radians throughout. Depends on: `waves` (the regular-wave conventions these
//! generalise), `pressure` (the free-surface trait), `hydrodynamics` (coefficient types),
//! nalgebra, rand/rand_chacha-style ChaCha8 from `rand`, statrs, levenberg-marquardt.

pub mod excitation;
pub mod irregular;
pub mod loads;
pub mod radiation_memory;
pub mod spectrum;
pub mod statistics;
pub mod strip;

pub use irregular::{IrregularSea, SeaInstant};
pub use radiation_memory::{MemoryFit, MemoryModel};
pub use spectrum::{Discretisation, Layout, Spectrum, WaveComponent, WaveComponents};
