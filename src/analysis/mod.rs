//! Analyses of the paper beyond the dynamic angle: quasi-static GM in waves (Fig. 9),
//! roll-decay fitting of α and β (Fig. 6), amplitude spectra of the transient roll (Fig. 11)
//! and the Ince–Strutt (Mathieu) stability chart with the ship's operating point (Fig. 18).
//! Depends on: `hydrostatics`, `pressure`, `integrate`, `simulation`, rustfft.

pub mod gm_wave;
pub mod mathieu;
pub mod roll_decay;
pub mod spectrum;
