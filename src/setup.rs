//! The set-up a time-domain case needs before it integrates anything, and a cache of it shared
//! between the cases of a campaign: the still-water statics (upright equilibrium, GZ curve,
//! vanishing angle: [`hydrostatics::stability`]), the source of the radiation and diffraction
//! coefficients (strip theory's sections with their per-frequency cache, or the panel-code
//! files read once), the constant coefficients at the case's encounter frequency
//! ([`hydro_source::time_domain_from`]) and, for `radiation: memory`, the fit of the
//! heave–pitch memory to the zero-speed coefficients ([`ZeroSpeedMemory`]). The same source
//! serves the constant coefficients, an irregular sea's diffraction at its components'
//! frequencies and the memory's table.
//!
//! [`Setup`] is what [`Case::with_setup`](crate::simulation::Case::with_setup) asks for them:
//! [`Fresh`] computes them every time (a single command), [`Keyed`] takes them from a
//! [`SharedSetup`] under a key made from the resolved inputs they are computed from, so that
//! cases with the same ship compute them once. Every cached value is the value a fresh
//! computation gives (the computations are deterministic), so the cache changes the speed of
//! a campaign and never its numbers; errors are cached like values.
//!
//! Keys: the statics under the resolved ship's [`ShipKey`] (canonical bytes of every field of
//! the [`Ship`]: the hull as built with its mesh and perpendiculars, the mesh in body axes,
//! the loading, the water; never the scenario's text, which misses what a field such as
//! `hull_spec` or `mesh_stations` builds); the coefficient source under the ship's key and
//! the `hydrodynamics` choice; the time-domain coefficients besides under the wave frequency
//! and heading (bit patterns of the resolved radians) and the speed; the memory fit under the
//! source's key alone: it is of zero-speed coefficients on a table fixed by the ship and the
//! source, so the speed, the heading, the wave or sea and the moment do not enter it. What
//! does depend on the case (the speed parts of the damping at its encounter frequency, the
//! scaling of the memory states:
//! [`HeavePitchMemory::from_fit`](crate::radiation::HeavePitchMemory::from_fit)) is made per
//! case from the cached fit. Files named by a scenario (a hull file, panel-code results) are
//! read once per [`SharedSetup`]: a campaign sees one snapshot of them. At most
//! [`SharedSetup::CAPACITY`] entries of each kind are kept; beyond that the oldest are
//! dropped (they are recomputed if needed again).
//! Depends on: `hydrostatics`, `hydro_source`, `hydrodynamics` (the coefficient types),
//! `radiation` (the memory fit), `hull` and `ship` (the key), `waves`, `error`.

use crate::hydro_source::{self, Hydrodynamics, Source};
use crate::hydrodynamics::{Coefficients, Stiffness};
use crate::hydrostatics::{self, Stability};
use crate::radiation::ZeroSpeedMemory;
use crate::ship::Ship;
use crate::waves::RegularWave;
use crate::Result;
use std::collections::{HashMap, VecDeque};
use std::hash::Hash;
use std::sync::{Arc, Mutex, OnceLock};

/// Where a case gets its set-up from.
pub trait Setup {
    /// Still-water stability of the case's ship.
    fn stability(&self, ship: &Ship) -> Result<Stability>;
    /// The time-domain coefficients of `choice` for `ship` in `wave` (None: still water) at
    /// `speed` (m/s), with the forward-speed restoring terms ([`hydro_source::time_domain`]).
    fn time_domain(
        &self,
        ship: &Ship,
        choice: &Hydrodynamics,
        wave: Option<&RegularWave>,
        speed: f64,
    ) -> Result<(Coefficients, Stiffness)>;
    /// The coefficient source of `choice` for `ship` (`None` for `hydrodynamics: none`), the
    /// one [`Setup::time_domain`] takes its coefficients from.
    fn source(&self, ship: &Ship, choice: &Hydrodynamics) -> Result<Option<Arc<Source>>>;
    /// The radiation memory's fit to the zero-speed coefficients of `source`, the source
    /// [`Setup::source`] gave for `ship` and `choice`.
    fn memory_fit(
        &self,
        ship: &Ship,
        choice: &Hydrodynamics,
        source: &Source,
    ) -> Result<Arc<ZeroSpeedMemory>>;
}

/// The set-up computed for the one case that asks (what every single command does).
pub struct Fresh;

impl Setup for Fresh {
    fn stability(&self, ship: &Ship) -> Result<Stability> {
        hydrostatics::stability(ship)
    }

    fn time_domain(
        &self,
        ship: &Ship,
        choice: &Hydrodynamics,
        wave: Option<&RegularWave>,
        speed: f64,
    ) -> Result<(Coefficients, Stiffness)> {
        hydro_source::time_domain(ship, choice, wave, speed)
    }

    fn source(&self, ship: &Ship, choice: &Hydrodynamics) -> Result<Option<Arc<Source>>> {
        Ok(Source::new(ship, choice)?.map(Arc::new))
    }

    fn memory_fit(
        &self,
        ship: &Ship,
        _choice: &Hydrodynamics,
        source: &Source,
    ) -> Result<Arc<ZeroSpeedMemory>> {
        ZeroSpeedMemory::new(ship, source).map(Arc::new)
    }
}

/// A map of values computed once per key, by whichever thread asks first (the others wait
/// for it rather than compute the same thing), holding at most `capacity` keys.
struct OnceMap<K, V> {
    inner: Mutex<Slots<K, V>>,
    capacity: usize,
}

/// The cells of a [`OnceMap`] by key, and the keys in the order they came.
type Slots<K, V> = (HashMap<K, Arc<OnceLock<V>>>, VecDeque<K>);

/// The time-domain coefficients with their forward-speed restoring terms.
type TimeDomain = (Coefficients, Stiffness);

impl<K: Hash + Eq + Clone, V: Clone> OnceMap<K, V> {
    fn new(capacity: usize) -> Self {
        OnceMap {
            inner: Mutex::new((HashMap::new(), VecDeque::new())),
            capacity,
        }
    }

    /// The value of `key`, computed by `make` if nobody has yet.
    fn get_or(&self, key: &K, make: impl FnOnce() -> V) -> V {
        let cell = {
            // A poisoned lock means a computation panicked elsewhere; the map itself is
            // still consistent (it is only changed under the lock, without panicking code).
            let mut guard = self.inner.lock().unwrap_or_else(|p| p.into_inner());
            let (map, order) = &mut *guard;
            match map.get(key) {
                Some(cell) => cell.clone(),
                None => {
                    while map.len() >= self.capacity {
                        match order.pop_front() {
                            Some(old) => {
                                map.remove(&old);
                            }
                            None => break,
                        }
                    }
                    let cell = Arc::new(OnceLock::new());
                    map.insert(key.clone(), cell.clone());
                    order.push_back(key.clone());
                    cell
                }
            }
        };
        cell.get_or_init(make).clone()
    }

    fn len(&self) -> usize {
        self.inner.lock().map(|g| g.0.len()).unwrap_or(0)
    }
}

/// The set-up shared by the cases of a campaign (a `heelwave batch` run, a Python session, a
/// Dask worker), safe to use from many threads at once.
pub struct SharedSetup {
    files: OnceMap<String, Result<Arc<Vec<u8>>>>,
    statics: OnceMap<ShipKey, Result<Stability>>,
    sources: OnceMap<SourceKey, Result<Option<Arc<Source>>>>,
    coefficients: OnceMap<CoefficientKey, Result<TimeDomain>>,
    memory_fits: OnceMap<SourceKey, Result<Arc<ZeroSpeedMemory>>>,
}

/// How many entries a [`SharedSetup`] holds of each kind.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
pub struct SetupCounts {
    /// Files read (hull files).
    pub files: usize,
    /// Still-water statics (one per ship).
    pub statics: usize,
    /// Coefficient sources (one per ship and `hydrodynamics`).
    pub sources: usize,
    /// Time-domain coefficient sets (one per ship, source, wave frequency, heading, speed).
    pub coefficients: usize,
    /// Radiation-memory fits (one per ship and source: `radiation: memory`).
    pub memory_fits: usize,
}

impl Default for SharedSetup {
    fn default() -> Self {
        Self::new()
    }
}

impl SharedSetup {
    /// Most entries kept of each kind (ships, sources, coefficient sets, memory fits, files).
    /// A statics entry is a few hundred kB at most (the GZ spline and 180 poses), a strip
    /// source the 25 sections with their per-frequency 2D solutions, a memory fit a few
    /// kB.
    pub const CAPACITY: usize = 256;

    /// An empty cache.
    pub fn new() -> Self {
        SharedSetup {
            files: OnceMap::new(Self::CAPACITY),
            statics: OnceMap::new(Self::CAPACITY),
            sources: OnceMap::new(Self::CAPACITY),
            coefficients: OnceMap::new(Self::CAPACITY),
            memory_fits: OnceMap::new(Self::CAPACITY),
        }
    }

    /// The set-up of every case from this cache, each value under the key of the ship it
    /// is asked for ([`ShipKey::of`]).
    pub fn keyed(&self) -> Keyed<'_> {
        Keyed { cache: self }
    }

    /// A file's bytes through `read`, read once per cache (a campaign sees one snapshot).
    pub fn read_file(&self, path: &str, read: &dyn Fn(&str) -> Result<Vec<u8>>) -> Result<Vec<u8>> {
        let bytes = self
            .files
            .get_or(&path.to_string(), || read(path).map(Arc::new))?;
        Ok(bytes.as_ref().clone())
    }

    /// How many entries are held now.
    pub fn counts(&self) -> SetupCounts {
        SetupCounts {
            files: self.files.len(),
            statics: self.statics.len(),
            sources: self.sources.len(),
            coefficients: self.coefficients.len(),
            memory_fits: self.memory_fits.len(),
        }
    }
}

/// The set-up of a case from a [`SharedSetup`]: each value under the key of the resolved
/// ship it is asked for, so it is the value a [`Fresh`] set-up gives for that ship.
pub struct Keyed<'a> {
    cache: &'a SharedSetup,
}

/// The key of a coefficient source: the ship's and the `hydrodynamics` choice (its text: a
/// panel-code path is read once per cache, like every file of a campaign).
type SourceKey = (ShipKey, String);

/// The key of a set of time-domain coefficients: the source's, and the wave's frequency and
/// heading (bit patterns of the radians; `None`: still water) and the speed (bits of m/s),
/// all that [`hydro_source::time_domain_from`] reads besides the ship and the source.
type CoefficientKey = (SourceKey, Option<[u64; 2]>, u64);

fn source_key(ship: &Ship, choice: &Hydrodynamics) -> SourceKey {
    (ShipKey::of(ship), choice.as_str().to_string())
}

impl Setup for Keyed<'_> {
    fn stability(&self, ship: &Ship) -> Result<Stability> {
        self.cache
            .statics
            .get_or(&ShipKey::of(ship), || hydrostatics::stability(ship))
    }

    fn time_domain(
        &self,
        ship: &Ship,
        choice: &Hydrodynamics,
        wave: Option<&RegularWave>,
        speed: f64,
    ) -> Result<(Coefficients, Stiffness)> {
        // Still water: the coefficients are taken at the natural roll frequency at zero
        // speed whatever the speed (`hydro_source::time_domain`), but the speed is kept in
        // the key so the restoring terms' key is complete.
        let key: CoefficientKey = (
            source_key(ship, choice),
            wave.map(|w| [w.omega.to_bits(), w.heading.to_bits()]),
            speed.to_bits(),
        );
        self.cache.coefficients.get_or(&key, || {
            let source = self.source(ship, choice)?;
            hydro_source::time_domain_from(ship, source.as_deref(), wave, speed)
        })
    }

    fn source(&self, ship: &Ship, choice: &Hydrodynamics) -> Result<Option<Arc<Source>>> {
        self.cache
            .sources
            .get_or(&source_key(ship, choice), || Fresh.source(ship, choice))
    }

    fn memory_fit(
        &self,
        ship: &Ship,
        choice: &Hydrodynamics,
        source: &Source,
    ) -> Result<Arc<ZeroSpeedMemory>> {
        self.cache
            .memory_fits
            .get_or(&source_key(ship, choice), || {
                Fresh.memory_fit(ship, choice, source)
            })
    }
}

/// The key of a resolved ship: canonical bytes of every field of the [`Ship`] the set-up's
/// computations read (the hull as built: name, mesh, perpendiculars, depth, deck edge, the
/// file's particulars and notes; the mesh in body axes; the loading; the water), so two ships
/// share a value exactly when every number the core would compute them from has the same
/// bits, however the scenarios spelled them. The bytes themselves are the key (no hash of
/// them: two ships never collide), shared by the entries of one ship through an `Arc`.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct ShipKey(Arc<[u8]>);

impl ShipKey {
    /// The key of `ship`.
    ///
    /// Every struct is destructured without `..`, so a field added to [`Ship`], `Hull`,
    /// `Mesh`, `BodyMesh`, `EdgeWeights` or `Particulars` does not compile here until it is
    /// written into the key: a new field stays covered. Each variable-length part is
    /// preceded by its length, so the bytes read back one way only.
    pub fn of(ship: &Ship) -> ShipKey {
        use crate::hull::{BodyMesh, EdgeWeights, Hull, Mesh, Particulars};
        let Ship {
            hull,
            body,
            mass,
            kg,
            lcg,
            kxx,
            kyy,
            rho,
            g,
        } = ship;
        let Hull {
            name,
            mesh,
            lpp_m,
            ap_x_m,
            depth_m,
            deck_edge,
            particulars,
            notes,
            from_mesh,
        } = hull;
        let Mesh {
            vertices,
            triangles,
        } = mesh;
        let BodyMesh {
            vertices: body_vertices,
            triangles: body_triangles,
            edges,
            edge_weights,
        } = body;
        let Particulars {
            displacement_t,
            kg_m,
            lcg_m,
            kxx_m,
            kyy_m,
            alpha_per_s,
            beta_per_rad,
            density_kg_m3,
        } = particulars;
        let mut b = KeyBytes(Vec::with_capacity(
            8 * (3 * (vertices.len() + body_vertices.len()) + 6 * edge_weights.len())
                + 4 * 3 * (triangles.len() + body_triangles.len())
                + 256,
        ));
        b.text(name);
        b.points(vertices);
        b.triangles(triangles);
        b.numbers(&[*lpp_m, *ap_x_m, *depth_m]);
        b.points(deck_edge);
        for p in [
            displacement_t,
            kg_m,
            lcg_m,
            kxx_m,
            kyy_m,
            alpha_per_s,
            beta_per_rad,
            density_kg_m3,
        ] {
            match p {
                Some(v) => b.numbers(&[1.0, *v]),
                None => b.numbers(&[0.0]),
            }
        }
        b.len(notes.len());
        notes.iter().for_each(|n| b.text(n));
        b.len(usize::from(*from_mesh));
        b.points(body_vertices);
        b.triangles(body_triangles);
        b.len(edges.len());
        for e in edges {
            e.iter().for_each(|&i| b.u32(i));
        }
        b.len(edge_weights.len());
        for EdgeWeights {
            area_vector,
            moment_vector,
        } in edge_weights
        {
            b.numbers(area_vector.as_slice());
            b.numbers(moment_vector.as_slice());
        }
        b.numbers(&[*mass, *kg, *lcg, *kxx, *kyy, *rho, *g]);
        ShipKey(b.0.into())
    }
}

/// The writer of a [`ShipKey`]'s bytes: numbers as their bit patterns (little-endian), so
/// −0 and 0 or two NaNs are told apart rather than mixed up.
struct KeyBytes(Vec<u8>);

impl KeyBytes {
    fn u32(&mut self, v: u32) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }

    fn len(&mut self, n: usize) {
        self.0.extend_from_slice(&(n as u64).to_le_bytes());
    }

    fn numbers(&mut self, v: &[f64]) {
        for x in v {
            self.0.extend_from_slice(&x.to_bits().to_le_bytes());
        }
    }

    fn points(&mut self, points: &[nalgebra::Vector3<f64>]) {
        self.len(points.len());
        for p in points {
            self.numbers(p.as_slice());
        }
    }

    fn triangles(&mut self, triangles: &[[u32; 3]]) {
        self.len(triangles.len());
        for t in triangles {
            t.iter().for_each(|&i| self.u32(i));
        }
    }

    fn text(&mut self, t: &str) {
        self.len(t.len());
        self.0.extend_from_slice(t.as_bytes());
    }
}
