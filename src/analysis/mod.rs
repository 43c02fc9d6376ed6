//! Analyses of the paper beyond the dynamic angle: GM in waves (Fig. 9), and (in later
//! modules) roll-decay fitting, spectra and the Ince–Strutt chart.
//! Depends on: `hydrostatics`, `pressure`, `simulation`.

pub mod gm_wave;
