//! Analyses built on the core: the dynamic angle against the crest position from one shared
//! start-up (Figs. 12–16, `crest_sweep`), quasi-static GM in waves (Fig. 9), roll-decay
//! fitting of α and β (Fig. 6), amplitude spectra of the transient roll (Fig. 11), the
//! Ince–Strutt (Mathieu) stability chart with the ship's operating point (Fig. 18), and the
//! heave and pitch RAOs read off simulations (`rao_time_domain`, with `harmonic`).
//! Depends on: `inputs`, `simulation`, `ship`, `hydrostatics`, `hydrodynamics`, `pressure`,
//! `integrate`, `waves`, rustfft, rayon (native).

pub mod crest_sweep;
pub mod dynamic_probability;
pub mod gm_wave;
pub mod harmonic;
pub mod mathieu;
pub mod rao_time_domain;
pub mod roll_decay;
pub mod spectrum;
