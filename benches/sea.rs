//! Criterion benchmarks of the irregular sea (issue 16): the field (elevation and
//! stretched pressure head) at every vertex of the coarse DTMB 5415 mesh for 200
//! components, by the Horner sum, by the Chebyshev series of `sea::strip` and by the naive
//! per-component sum; the per-instant
//! set-up; the whole pressure integral in that sea (batched and plain); and, for scale, one
//! regular-wave lean pressure integral on the same mesh.
//! Run: `cargo bench --bench sea`.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use heelwave::hull::{builtin_hull, MeshDensity};
use heelwave::pressure::{pressure_loads, wave_loads, Pose, Workspace};
use heelwave::sea::irregular::IrregularAt;
use heelwave::sea::loads::{irregular_loads, IrregularWorkspace};
use heelwave::sea::spectrum::{Discretisation, Layout, Spectrum, WaveComponents};
use heelwave::sea::strip::StripExpansion;
use heelwave::sea::IrregularSea;
use heelwave::ship::Ship;
use heelwave::waves::RegularWave;
use std::f64::consts::PI;

fn field(c: &mut Criterion) {
    let hull = builtin_hull("dtmb5415", MeshDensity::Coarse).unwrap();
    let ship = Ship::new(hull, 8635e3, 7.555, 70.137, 6.932, 36.802, 1025.0, 9.81);
    let pose = Pose {
        x_g: 12.0,
        z_g: -1.39,
        heel: 0.3,
        trim: 0.01,
    };
    let r = pose.rotation();
    let g = pose.g_earth();
    let pts: Vec<_> = ship.body.vertices.iter().map(|v| g + r * v).collect();
    let xs: Vec<f64> = pts.iter().map(|p| p.x).collect();
    let zs: Vec<f64> = pts.iter().map(|p| p.z).collect();
    let nv = xs.len();
    let spectrum = Spectrum::jonswap(4.0, 10.0, 3.3).unwrap();
    let t = 3.0;
    let mut group = c.benchmark_group(format!("sea_field_{nv}_vertices_200_components"));
    for layout in [Layout::Octaves, Layout::EvenWavenumber] {
        let d = Discretisation {
            layout,
            ..Discretisation::default()
        };
        let sea = IrregularSea::new(
            WaveComponents::from_spectrum(&spectrum, &d, 1, 9.81).unwrap(),
            PI,
        )
        .unwrap();
        let inst = sea.at(t, pose.x_g);
        let (mut heads, mut zetas) = (vec![0.0; nv], vec![0.0; nv]);
        let name = format!("{layout:?}").to_lowercase();
        group.bench_function(format!("horner_elevation_and_head/{name}"), |b| {
            b.iter(|| inst.heads(black_box(&xs), black_box(&zs), &mut heads, &mut zetas))
        });
        group.bench_function(format!("horner_elevation_only/{name}"), |b| {
            b.iter(|| inst.elevations(black_box(&xs), &mut zetas))
        });
        // The Chebyshev series of `sea::strip`, built for the instant inside the timing.
        let (lo, hi) = xs
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
                (a.min(x), b.max(x))
            });
        let mut ex = StripExpansion::default();
        // Wet points only for the heads (the series are built for the depths met).
        let (mut wx, mut wz) = (Vec::new(), Vec::new());
        inst.elevations(&xs, &mut zetas);
        for i in 0..nv {
            if zs[i] + zetas[i] > 0.0 {
                wx.push(xs[i]);
                wz.push(zs[i]);
            }
        }
        let (mut wh, mut wzeta) = (vec![0.0; wx.len()], vec![0.0; wx.len()]);
        group.bench_function(format!("series_elevation_and_head_wet/{name}"), |b| {
            b.iter(|| {
                ex.prepare(&inst, lo, hi);
                ex.elevations(&inst, black_box(&wx), &mut wzeta);
                ex.heads(&inst, &wx, &wz, &wzeta, &mut wh)
            })
        });
        group.bench_function(format!("horner_elevation_and_head_wet/{name}"), |b| {
            b.iter(|| inst.heads(black_box(&wx), black_box(&wz), &mut wh, &mut wzeta))
        });
        group.bench_function(format!("series_elevation_only/{name}"), |b| {
            b.iter(|| {
                ex.prepare(&inst, lo, hi);
                ex.elevations(&inst, black_box(&xs), &mut zetas)
            })
        });
        if layout == Layout::Octaves {
            group.bench_function("naive_elevation_and_head", |b| {
                b.iter(|| {
                    let mut s = 0.0;
                    for (x, z) in xs.iter().zip(&zs) {
                        s += sea.head_naive(*x, *z, t);
                    }
                    s
                })
            });
            group.bench_function("instant_setup", |b| {
                b.iter(|| sea.at(black_box(t), pose.x_g))
            });
            let mut iw = IrregularWorkspace::default();
            group.bench_function("batched_pressure_integral_irregular", |b| {
                b.iter(|| irregular_loads(&ship.body, &pose, &inst, 1025.0 * 9.81, &mut iw))
            });
            let mut ws = Workspace::default();
            group.bench_function("plain_pressure_integral_irregular", |b| {
                b.iter(|| {
                    pressure_loads(
                        &ship.body,
                        &pose,
                        &IrregularAt { sea: &inst },
                        1025.0 * 9.81,
                        &mut ws,
                    )
                })
            });
        }
    }
    let wave = RegularWave::new(0.025 * 156.1, 0.6283, 0.0, 9.81);
    let mut ws = Workspace::default();
    group.bench_function("regular_wave_lean_integral_for_scale", |b| {
        b.iter(|| wave_loads(&ship.body, &pose, &wave, t, 1025.0 * 9.81, &mut ws))
    });
    group.finish();
}

criterion_group!(benches, field);
criterion_main!(benches);
