//! WAMIT low-order geometric data files (GDF): reading them into a welded triangle [`Mesh`],
//! with the half- and quarter-body symmetry flags expanded, and writing a mesh as GDF.
//!
//! Layout (WAMIT User Manual, chapter 6):
//!
//! ```text
//! line 1   free-text header
//! line 2   ULEN GRAV       characteristic length (m) and gravity (m/s²); read, not used
//! line 3   ISX ISY         1 = the body is symmetric about x = 0 / y = 0 and only the
//!                          x ≥ 0 / y ≥ 0 part is in the file
//! line 4   NPAN [IGDEF]    number of panels; anything after NPAN is ignored
//! then     NPAN panels of 4 vertices × (x y z), 12 numbers each, free format: the numbers
//!          are read in sequence whatever the line breaks (usually 3 per line).
//! ```
//!
//! Vertex order: WAMIT numbers the vertices of a panel counter-clockwise when the panel is
//! seen from the fluid, i.e. from outside the body, so the right-hand normal points into
//! the fluid, out of the body. That is the [`Mesh`] convention (counter-clockwise seen from
//! outside), so panels are kept in file order. A triangular panel is given as a quad with a
//! repeated vertex; the collapsed half of such a quad is dropped.
//!
//! Frame: WAMIT has z up with z = 0 at the free surface; coordinates are kept as given (m)
//! and the caller moves the mesh into the hull frame. Note that a GDF made for WAMIT often
//! describes only the wetted surface, open at the waterline: heelwave needs the hull closed
//! up to the deck, which [`crate::hull::check_mesh`] enforces.
//!
//! Depends on: `hull::mesh` ([`Mesh`]), `hull::stl` (the common triangle limit), `error`
//! ([`Error::HullFormat`]), nalgebra.

use super::mesh::Mesh;
use super::stl::MAX_TRIANGLES;
use crate::error::{user_text, Error, Result};
use crate::input::SizeCap;
use nalgebra::Vector3;

/// Most bytes of a GDF file: the panel limit (quadrilaterals become two triangles, so
/// [`MAX_TRIANGLES`]/2 = 250 000 panels) × 512 bytes a panel (4 vertex lines of 3 numbers,
/// each at most 24 characters in full f64 precision, with room for wide Fortran columns),
/// plus 64 KiB for the header and what may follow the panels.
pub const CAP: SizeCap = SizeCap {
    bytes: (512 * (MAX_TRIANGLES / 2) + 65_536) as u64,
    why: "250 000 panels (the 500 000-triangle limit) × 512 bytes a panel + 64 KiB",
};

fn format_err(name: &str, reason: impl Into<String>) -> Error {
    Error::HullFormat {
        name: user_text(name),
        reason: reason.into(),
    }
}

/// Parse one Fortran-style real: also accepts a `D` exponent (`1.5D+01`).
fn parse_real(tok: &str) -> Option<f64> {
    tok.parse::<f64>()
        .ok()
        .or_else(|| tok.replace(['D', 'd'], "e").parse::<f64>().ok())
}

/// A line of the file for an error message: shortened, control characters replaced.
fn shown(line: &str) -> String {
    let t = line.trim();
    if t.is_empty() {
        return "an empty line".to_string();
    }
    format!("`{}`", user_text(t))
}

/// Line 2 as [`shown`] gives it, unless it is words, not numbers: line 2 is the first a GDF
/// is known by, and a file whose line 2 is text is not a GDF at all (a path to the wrong
/// file), so its text, which may be anything the user pointed at, is not echoed.
fn shown_line_2(line: &str) -> String {
    if line
        .split(|c: char| c.is_whitespace() || c == ',')
        .filter(|w| !w.is_empty())
        .any(|w| parse_real(w).is_none())
    {
        return "text that is not numbers: this is not a WAMIT GDF file (a hull file is an STL, a GDF or a .hull.json)".to_string();
    }
    shown(line)
}

/// Read a WAMIT low-order GDF file into a welded triangle mesh (m, coordinates as given).
///
/// Quadrilateral panels are split into two triangles along their first diagonal (vertex 1
/// to vertex 3); a triangle that collapses because two of its corners coincide is dropped.
/// ISY = 1 mirrors the panels about y = 0 and ISX = 1 about x = 0, with the winding of
/// each mirror image reversed so its normals stay outward. Coincident vertices (within
/// 10⁻⁶ × the bounding-box diagonal) are merged. Errors ([`Error::HullFormat`]): a header
/// line that is not what it should be (naming the line), NPAN not a positive integer, fewer
/// than 12·NPAN numbers, a non-numeric or non-finite token (with its line), a vertex on the
/// wrong side of a declared symmetry plane, more than [`MAX_TRIANGLES`] triangles, or more
/// bytes than [`CAP`] (checked first). A UTF-8 byte-order mark at the start is skipped.
pub fn read_gdf(name: &str, text: &str) -> Result<Mesh> {
    CAP.check(name, text.len())?;
    let text = crate::input::strip_bom(text);
    let mut lines = text.lines().enumerate().map(|(i, l)| (i + 1, l));
    let mut header_line = |n: usize, what: &str| -> Result<Vec<String>> {
        match lines.next() {
            Some((_, l)) => Ok(l
                .split(|c: char| c.is_whitespace() || c == ',')
                .filter(|t| !t.is_empty())
                .map(str::to_string)
                .collect()),
            None => Err(format_err(
                name,
                format!("line {n}: expected {what}, but the file ends before it (a GDF has 4 header lines)"),
            )),
        }
    };
    if text.trim().is_empty() {
        return Err(format_err(name, "empty GDF file"));
    }
    header_line(1, "a header line")?;

    let toks = header_line(2, "`ULEN GRAV`")?;
    let bad2 = || {
        format_err(
            name,
            format!(
                "line 2: expected `ULEN GRAV` (two positive numbers: length scale in m, gravity in m/s²), found {}",
                shown_line_2(&toks.join(" "))
            ),
        )
    };
    match (
        toks.first().and_then(|t| parse_real(t)),
        toks.get(1).and_then(|t| parse_real(t)),
    ) {
        (Some(ulen), Some(grav))
            if ulen.is_finite() && grav.is_finite() && ulen > 0.0 && grav > 0.0 => {}
        _ => return Err(bad2()),
    }

    let toks = header_line(3, "`ISX ISY`")?;
    let flag = |t: Option<&String>| {
        let v = t.and_then(|t| parse_real(t))?;
        if v == 0.0 {
            Some(false)
        } else if v == 1.0 {
            Some(true)
        } else {
            None
        }
    };
    let (isx, isy) = match (flag(toks.first()), flag(toks.get(1))) {
        (Some(x), Some(y)) => (x, y),
        _ => {
            return Err(format_err(
                name,
                format!(
                    "line 3: expected `ISX ISY` (two symmetry flags, each 0 or 1), found {}",
                    shown(&toks.join(" "))
                ),
            ))
        }
    };

    let toks = header_line(4, "`NPAN`")?;
    let npan = match toks.first().map(|t| t.parse::<i64>()) {
        Some(Ok(n)) if n > 0 => n as usize,
        _ => {
            return Err(format_err(
                name,
                format!(
                    "line 4: NPAN (the number of panels) must be a positive integer, found {}",
                    shown(&toks.join(" "))
                ),
            ))
        }
    };
    let copies = if isx { 2 } else { 1 } * if isy { 2 } else { 1 };
    if npan.saturating_mul(2 * copies) > MAX_TRIANGLES {
        return Err(format_err(
            name,
            format!(
                "NPAN = {npan} panels make up to {} triangles once split{}, more than the limit of {MAX_TRIANGLES} (memory of a browser tab and the cost of clipping every panel at every time step): use a coarser mesh",
                npan.saturating_mul(2 * copies),
                if copies > 1 { " and mirrored" } else { "" }
            ),
        ));
    }

    // Panel data: 12·NPAN numbers in sequence; whatever follows them is ignored.
    let needed = 12 * npan;
    let mut numbers: Vec<f64> = Vec::with_capacity(needed);
    'lines: for (lineno, line) in lines {
        for tok in line
            .split(|c: char| c.is_whitespace() || c == ',')
            .filter(|t| !t.is_empty())
        {
            if numbers.len() == needed {
                break 'lines;
            }
            match parse_real(tok) {
                Some(v) if v.is_finite() => numbers.push(v),
                Some(_) => {
                    return Err(format_err(
                        name,
                        format!("line {lineno}: non-finite coordinate `{}`", user_text(tok)),
                    ))
                }
                None => {
                    return Err(format_err(
                        name,
                        format!(
                        "line {lineno}: expected a number (panel {} vertex coordinate), found `{}`",
                        numbers.len() / 12 + 1,
                        user_text(tok)
                    ),
                    ))
                }
            }
        }
    }
    if numbers.len() < needed {
        return Err(format_err(
            name,
            format!(
                "expected 12·NPAN = {needed} numbers (NPAN = {npan} panels × 4 vertices × x y z), found {}: the file is truncated or NPAN is wrong",
                numbers.len()
            ),
        ));
    }

    // Size for the snapping / welding tolerance.
    let (mut lo, mut hi) = (
        Vector3::repeat(f64::INFINITY),
        Vector3::repeat(f64::NEG_INFINITY),
    );
    for p in numbers.chunks_exact(3) {
        let v = Vector3::new(p[0], p[1], p[2]);
        lo = lo.inf(&v);
        hi = hi.sup(&v);
    }
    let tol = 1e-6 * (hi - lo).norm();

    let mut tris: Vec<[Vector3<f64>; 3]> = Vec::with_capacity(2 * npan * copies);
    for (k, panel) in numbers.chunks_exact(12).enumerate() {
        let mut q = [Vector3::zeros(); 4];
        for (j, v) in q.iter_mut().enumerate() {
            *v = Vector3::new(panel[3 * j], panel[3 * j + 1], panel[3 * j + 2]);
            for (axis, on, label) in [(0usize, isx, "ISX"), (1, isy, "ISY")] {
                if !on {
                    continue;
                }
                if v[axis] < -tol {
                    return Err(format_err(
                        name,
                        format!(
                            "{label} = 1 says the file holds only the {c} ≥ 0 part, but panel {} vertex {} has {c} = {}",
                            k + 1,
                            j + 1,
                            crate::error::shown_number(v[axis]),
                            c = if axis == 0 { "x" } else { "y" }
                        ),
                    ));
                }
                // Put vertices on the symmetry plane exactly on it, so that they and their
                // mirror images coincide and weld.
                if v[axis].abs() <= tol {
                    v[axis] = 0.0;
                }
            }
        }
        for t in [[q[0], q[1], q[2]], [q[0], q[2], q[3]]] {
            if t[0] != t[1] && t[1] != t[2] && t[2] != t[0] {
                tris.push(t);
            }
        }
    }
    for (axis, on) in [(1usize, isy), (0, isx)] {
        if on {
            let n = tris.len();
            for i in 0..n {
                let [a, b, c] = tris[i];
                let m = |mut v: Vector3<f64>| {
                    v[axis] = -v[axis];
                    v
                };
                // Mirroring reverses handedness: swap two corners to keep normals outward.
                tris.push([m(a), m(c), m(b)]);
            }
        }
    }

    let mut mesh = Mesh {
        vertices: Vec::with_capacity(3 * tris.len()),
        triangles: Vec::with_capacity(tris.len()),
    };
    for t in &tris {
        let b = mesh.vertices.len() as u32;
        mesh.vertices.extend_from_slice(t);
        mesh.triangles.push([b, b + 1, b + 2]);
    }
    mesh.weld(tol);
    if mesh.triangles.is_empty() {
        return Err(format_err(
            name,
            "no panels with area: every panel has coincident vertices",
        ));
    }
    Ok(mesh)
}

/// Write the mesh as a WAMIT low-order GDF: the header (line breaks replaced by spaces),
/// ULEN = 1 m, GRAV = 9.80665 m/s², ISX = ISY = 0 (no symmetry used), NPAN = the number of
/// triangles, then each triangle as a quad with its third vertex repeated, one vertex
/// (x y z, m, shortest round-trip form) per line. Vertex order is kept (counter-clockwise
/// seen from outside, as WAMIT wants).
pub fn write_gdf(mesh: &Mesh, header: &str) -> String {
    use std::fmt::Write;
    let header: String = header
        .chars()
        .map(|c| if c.is_control() { ' ' } else { c })
        .collect();
    let header = if header.trim().is_empty() {
        "heelwave mesh"
    } else {
        header.trim()
    };
    let mut s = String::with_capacity(64 + 120 * mesh.triangles.len());
    let _ = writeln!(s, "{header}");
    s.push_str("1.0 9.80665\n");
    s.push_str("0 0\n");
    let _ = writeln!(s, "{}", mesh.triangles.len());
    for i in 0..mesh.triangles.len() {
        let [a, b, c] = mesh.corners(i);
        for v in [a, b, c, c] {
            let _ = writeln!(s, "{:e} {:e} {:e}", v.x, v.y, v.z);
        }
    }
    s
}
