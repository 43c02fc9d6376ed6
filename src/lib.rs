//! heelwave: how far a ship rolls when a sudden heeling moment hits it in head or following
//! waves.
//!
//! The physics core of the tool (Acanfora & Cirillo 2017, restated in `docs/model.md`):
//! hull panels, the pressure integral on the instantaneous wetted surface, hydrostatics and
//! the GZ curve, the heeling moment sized on it, the 4-DoF time-domain model and its
//! integrator. This crate root holds no WebAssembly types: `wasm` (built only for
//! `wasm32`) and `src/bin/heelwave.rs` are thin doors onto the same functions.
//!
//! Data flow: scenario (`scenario`, its fields described in `schema`) → `resolve`, once →
//! the plain core `inputs` (ship, hydrodynamics choice, wave, moment, solver) → equilibrium
//! (`hydrostatics`) → coefficients (`hydro_source`) → model (`dynamics`) → integrator
//! (`integrate`, run by `simulation`) → `analysis` → `outputs` → `plot`. The command layer
//! (`api`, with `reproduce`) and the doors (`src/bin/heelwave.rs`, `wasm`) sit on top; no
//! module below `api` imports it. `setup` keeps the set-up a time-domain case needs (statics,
//! coefficients), fresh or shared between the cases of a campaign; `batch` (native) runs
//! JSON Lines campaigns through the `api` commands on all cores.
//! Units: SI and radians inside; degrees and tonnes only at the edges (scenario, outputs).
//! Depends on: nalgebra, serde, serde_json, thiserror, rustfft, plotters; rayon and clap
//! natively; wasm-bindgen, js-sys and serde-wasm-bindgen in WebAssembly.
#![warn(missing_docs)]

pub mod analysis;
pub mod api;
/// `heelwave batch`: JSON Lines campaigns on all cores; native only.
#[cfg(not(target_arch = "wasm32"))]
pub mod batch;
pub mod budget;
pub mod command_seas;
pub mod commands;
pub mod criteria;
pub mod dynamics;
pub mod error;
pub mod fast_math;
pub mod heeling_causes;
pub mod hull;
pub mod hydro_source;
pub mod hydrodynamics;
pub mod hydrostatics;
pub mod input;
pub mod inputs;
pub mod integrate;
pub mod outputs;
pub mod plot;
pub mod pressure;
pub mod radiation;
/// `heelwave reproduce` writes files: native only, kept out of the WebAssembly module.
#[cfg(not(target_arch = "wasm32"))]
pub mod reproduce;
pub mod requests;
pub mod resolve;
pub mod scenario;
pub mod schema;
pub mod sea;
pub mod sea_state;
pub mod setup;
pub mod ship;
pub mod simulation;
pub mod waves;

#[cfg(target_arch = "wasm32")]
pub mod wasm;

pub use error::{Error, Result};
