//! Hull file readers and the mesh check: boxes built in code are written as binary STL,
//! ASCII STL and WAMIT GDF, read back and checked (volume exact), and every refusal and
//! repair of `check_mesh` and of the parsers is exercised with a meaningful part of its
//! message. Depends on: `heelwave::hull::{stl, gdf, check_mesh, Mesh}`, nalgebra.

// The same tests run compiled to WebAssembly in Node (`scripts/test-wasm.sh node`).
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use heelwave::hull::{check_mesh, gdf, stl, Mesh};
use nalgebra::Vector3;

/// Box with corners `lo`, `hi` (m) as 8 vertices (index = x bit + 2·y bit + 4·z bit) and 12
/// triangles counter-clockwise seen from outside.
fn box_mesh(lo: [f64; 3], hi: [f64; 3]) -> Mesh {
    let vertices = (0..8)
        .map(|i| {
            Vector3::new(
                if i & 1 == 0 { lo[0] } else { hi[0] },
                if i & 2 == 0 { lo[1] } else { hi[1] },
                if i & 4 == 0 { lo[2] } else { hi[2] },
            )
        })
        .collect();
    let triangles = BOX_QUADS
        .iter()
        .flat_map(|&[a, b, c, d]| [[a, b, c], [a, c, d]])
        .collect();
    Mesh {
        vertices,
        triangles,
    }
}

/// The six faces of [`box_mesh`], counter-clockwise seen from outside: −x, +x, −y, +y, −z, +z.
const BOX_QUADS: [[u32; 4]; 6] = [
    [0, 4, 6, 2],
    [1, 3, 7, 5],
    [0, 1, 5, 4],
    [2, 6, 7, 3],
    [0, 2, 3, 1],
    [4, 5, 7, 6],
];

/// A ship-sized box, 100 × 16 × 12 m, coordinates exact in f32.
fn ship_box() -> Mesh {
    box_mesh([0.0, -8.0, 0.0], [100.0, 8.0, 12.0])
}
const SHIP_VOLUME: f64 = 100.0 * 16.0 * 12.0;
const SHIP_AREA: f64 = 2.0 * (100.0 * 16.0 + 100.0 * 12.0 + 16.0 * 12.0);

fn assert_rel(a: f64, b: f64, rel: f64) {
    assert!(
        (a - b).abs() <= rel * b.abs(),
        "{a} differs from {b} by more than {rel} relative"
    );
}

/// The error message of a failed result (panics if it succeeded).
fn err_msg<T: std::fmt::Debug>(r: heelwave::Result<T>) -> String {
    r.expect_err("expected an error").to_string()
}

fn assert_contains(msg: &str, parts: &[&str]) {
    for p in parts {
        assert!(msg.contains(p), "message `{msg}` lacks `{p}`");
    }
}

fn check_ship(name: &str, mut mesh: Mesh) {
    let report = check_mesh(name, &mut mesh).expect("valid box");
    assert_eq!(report.panels, 12);
    assert_eq!(report.vertices, 8);
    assert_rel(report.volume_m3, SHIP_VOLUME, 1e-12);
    assert_rel(report.area_m2, SHIP_AREA, 1e-12);
    assert!(report.repairs.is_empty(), "{:?}", report.repairs);
    assert!(report.notes.is_empty(), "{:?}", report.notes);
}

// ---------------------------------------------------------------- round trips

#[test]
fn box_in_code_is_valid() {
    check_ship("box", ship_box());
    let mut cube = box_mesh([0.0; 3], [1.0; 3]);
    let r = check_mesh("cube", &mut cube).unwrap();
    assert_rel(r.volume_m3, 1.0, 1e-12);
    assert_rel(r.area_m2, 6.0, 1e-12);
    assert!(r.repairs.is_empty());
    // A 1 m cube is accepted, as a model-scale hull.
    assert_eq!(r.notes.len(), 1);
    assert_contains(&r.notes[0], &["model-scale"]);
}

#[test]
fn binary_stl_round_trip() {
    let bytes = stl::write_stl_binary(&ship_box());
    assert_eq!(bytes.len(), 84 + 50 * 12);
    assert!(!bytes.starts_with(b"solid"));
    let mesh = stl::read_stl("box.stl", &bytes).unwrap();
    assert_eq!(mesh.triangles.len(), 12);
    assert_eq!(mesh.vertices.len(), 8, "corners are welded");
    check_ship("box.stl", mesh);
}

#[test]
fn binary_stl_with_solid_header_is_read_as_binary() {
    let mut bytes = stl::write_stl_binary(&ship_box());
    let header = b"solid exported by some CAD tool";
    bytes[..header.len()].copy_from_slice(header);
    let mesh = stl::read_stl("cad.stl", &bytes).unwrap();
    check_ship("cad.stl", mesh);
}

#[test]
fn ascii_stl_round_trip() {
    let text = stl::write_stl_ascii(&ship_box(), "ship box");
    assert!(text.starts_with("solid ship box\n"));
    assert!(text.trim_end().ends_with("endsolid ship box"));
    let mesh = stl::read_stl("box.stl", text.as_bytes()).unwrap();
    assert_eq!(mesh.vertices.len(), 8);
    check_ship("box.stl", mesh);
}

#[test]
fn ascii_stl_keeps_f64_coordinates_and_ignores_normals() {
    // Coordinates not representable in f32 survive the ASCII round trip exactly.
    let lo = [0.1, -3.3, 0.7];
    let hi = [87.3, 3.3, 9.1];
    let text = stl::write_stl_ascii(&box_mesh(lo, hi), "odd");
    // Spoil every stored normal: the reader must not care.
    let spoiled: String = text
        .lines()
        .map(|l| {
            if l.trim_start().starts_with("facet normal") {
                "facet normal 0 0 0\n".to_string()
            } else {
                format!("{l}\n")
            }
        })
        .collect();
    let mut mesh = stl::read_stl("odd.stl", spoiled.as_bytes()).unwrap();
    let r = check_mesh("odd.stl", &mut mesh).unwrap();
    let v = (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]);
    assert_rel(r.volume_m3, v, 1e-12);
}

#[test]
fn ascii_stl_accepts_upper_case_and_blank_lines() {
    let text = stl::write_stl_ascii(&ship_box(), "b")
        .to_uppercase()
        .replace("\n", "\n\n");
    let mesh = stl::read_stl("upper.stl", text.as_bytes()).unwrap();
    check_ship("upper.stl", mesh);
}

#[test]
fn gdf_round_trip() {
    let text = gdf::write_gdf(&ship_box(), "ship box\nsecond line");
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("ship box second line"));
    assert_eq!(lines.nth(2), Some("12"));
    let mesh = gdf::read_gdf("box.gdf", &text).unwrap();
    // Each triangle was written as a quad with a repeated vertex: the collapsed half is gone.
    assert_eq!(mesh.triangles.len(), 12);
    assert_eq!(mesh.vertices.len(), 8);
    check_ship("box.gdf", mesh);
}

// ---------------------------------------------------------------- STL errors

#[test]
fn stl_empty_bytes() {
    let m = err_msg(stl::read_stl("e.stl", b""));
    assert_contains(&m, &["e.stl", "empty STL: no triangles"]);
}

#[test]
fn stl_ascii_without_facets() {
    let m = err_msg(stl::read_stl("e.stl", b"solid nothing\nendsolid nothing\n"));
    assert_contains(&m, &["empty STL: no triangles"]);
}

#[test]
fn stl_binary_with_zero_triangles() {
    let mut bytes = vec![b' '; 80];
    bytes.extend_from_slice(&0u32.to_le_bytes());
    let m = err_msg(stl::read_stl("zero.stl", &bytes));
    assert_contains(&m, &["empty STL: no triangles"]);
}

#[test]
fn stl_truncated_binary() {
    let mut bytes = stl::write_stl_binary(&ship_box());
    bytes.truncate(84 + 50 * 11);
    let m = err_msg(stl::read_stl("cut.stl", &bytes));
    assert_contains(
        &m,
        &[
            "cut.stl",
            "12 triangles",
            "684 bytes",
            "634 bytes",
            "11 triangles",
        ],
    );
    // Same when the header starts with `solid`: the float data is not text.
    bytes[..5].copy_from_slice(b"solid");
    let m = err_msg(stl::read_stl("cut.stl", &bytes));
    assert_contains(&m, &["12 triangles", "634 bytes"]);
}

#[test]
fn stl_too_short_and_not_text() {
    let m = err_msg(stl::read_stl("x.stl", &[1, 2, 3, 0, 5]));
    assert_contains(&m, &["not an STL"]);
}

#[test]
fn stl_too_many_triangles() {
    let count = stl::MAX_TRIANGLES + 1;
    let mut bytes = vec![0u8; 84 + 50 * count];
    bytes[80..84].copy_from_slice(&(count as u32).to_le_bytes());
    let m = err_msg(stl::read_stl("big.stl", &bytes));
    assert_contains(&m, &["500001 triangles", "limit of 500000"]);
}

#[test]
fn stl_ascii_garbage_line() {
    let text = stl::write_stl_ascii(&ship_box(), "b");
    let mut lines: Vec<&str> = text.lines().collect();
    lines[4] = "hello world"; // line 5: the second vertex of the first facet
    let m = err_msg(stl::read_stl("g.stl", lines.join("\n").as_bytes()));
    assert_contains(
        &m,
        &[
            "g.stl",
            "line 5: expected `vertex x y z`, found `hello world`",
        ],
    );
}

#[test]
fn stl_ascii_bad_number_and_quad_facet() {
    let text = stl::write_stl_ascii(&ship_box(), "b");
    let mut lines: Vec<String> = text.lines().map(String::from).collect();
    lines[3] = "vertex 1.0 2.0 x".to_string();
    let m = err_msg(stl::read_stl("n.stl", lines.join("\n").as_bytes()));
    assert_contains(
        &m,
        &["line 4: expected `vertex x y z`, found `vertex 1.0 2.0 x`"],
    );

    let mut lines: Vec<String> = text.lines().map(String::from).collect();
    lines.insert(6, "vertex 0 0 0".to_string()); // a fourth vertex
    let m = err_msg(stl::read_stl("q.stl", lines.join("\n").as_bytes()));
    assert_contains(&m, &["line 7: expected `endloop`"]);
}

#[test]
fn stl_ascii_nan_coordinate() {
    let text = stl::write_stl_ascii(&ship_box(), "b");
    let mut lines: Vec<&str> = text.lines().collect();
    lines[3] = "      vertex nan 0 0";
    let m = err_msg(stl::read_stl("nan.stl", lines.join("\n").as_bytes()));
    assert_contains(&m, &["line 4", "non-finite"]);
    lines[3] = "      vertex 1 inf 0";
    let m = err_msg(stl::read_stl("inf.stl", lines.join("\n").as_bytes()));
    assert_contains(&m, &["line 4", "non-finite"]);
}

#[test]
fn stl_binary_nan_coordinate() {
    let mut bytes = stl::write_stl_binary(&ship_box());
    // Triangle 2, corner 1, y.
    let off = 84 + 50 * 2 + 12 + 4;
    bytes[off..off + 4].copy_from_slice(&f32::NAN.to_le_bytes());
    let m = err_msg(stl::read_stl("nan.stl", &bytes));
    assert_contains(&m, &["triangle 2", "non-finite"]);
}

#[test]
fn stl_ascii_truncated() {
    let text = stl::write_stl_ascii(&ship_box(), "b");
    let lines: Vec<&str> = text.lines().collect();
    // Inside the second facet.
    let m = err_msg(stl::read_stl("t.stl", lines[..11].join("\n").as_bytes()));
    assert_contains(&m, &["truncated", "line 11", "inside a facet"]);
    // After a whole facet but without `endsolid`.
    let m = err_msg(stl::read_stl("t.stl", lines[..15].join("\n").as_bytes()));
    assert_contains(&m, &["truncated", "without `endsolid`"]);
}

// ---------------------------------------------------------------- mesh check

#[test]
fn open_mesh_is_refused() {
    let mut mesh = ship_box();
    mesh.triangles.remove(5);
    let m = err_msg(check_mesh("open.stl", &mut mesh));
    assert_contains(
        &m,
        &[
            "open.stl",
            "open mesh: 3 boundary edges, e.g. between (",
            "closed up to the deck",
        ],
    );
}

#[test]
fn inverted_mesh_is_flipped() {
    let mut mesh = ship_box();
    mesh.flip();
    let r = check_mesh("inv.stl", &mut mesh).unwrap();
    assert_eq!(
        r.repairs,
        vec!["normals pointed inward: flipped all 12 panels"]
    );
    assert_rel(r.volume_m3, SHIP_VOLUME, 1e-12);
    assert_rel(mesh.volume_and_centroid().0, SHIP_VOLUME, 1e-12);
    // Checking again finds nothing to repair.
    let r = check_mesh("inv.stl", &mut mesh).unwrap();
    assert!(r.repairs.is_empty());
}

#[test]
fn one_flipped_triangle_is_reoriented() {
    let mut mesh = ship_box();
    mesh.triangles[7].swap(1, 2);
    let r = check_mesh("one.stl", &mut mesh).unwrap();
    assert_eq!(
        r.repairs,
        vec!["re-oriented 1 panel to a consistent winding"]
    );
    assert_rel(r.volume_m3, SHIP_VOLUME, 1e-12);
    assert_eq!(mesh, ship_box(), "the flipped panel is restored exactly");
}

#[test]
fn majority_flipped_is_reoriented_then_flipped() {
    let mut mesh = ship_box();
    for t in 0..7 {
        mesh.triangles[t].swap(1, 2);
    }
    let r = check_mesh("mixed.stl", &mut mesh).unwrap();
    assert_eq!(
        r.repairs,
        vec![
            "re-oriented 5 panels to a consistent winding",
            "normals pointed inward: flipped all 12 panels"
        ]
    );
    assert_rel(r.volume_m3, SHIP_VOLUME, 1e-12);
}

#[test]
fn degenerate_triangle_is_refused() {
    let mut mesh = ship_box();
    // A sliver: three collinear points on the bottom edge.
    mesh.vertices.push(Vector3::new(50.0, -8.0, 0.0));
    mesh.triangles.push([0, 1, 8]);
    let m = err_msg(check_mesh("deg.stl", &mut mesh));
    assert_contains(
        &m,
        &[
            "deg.stl",
            "1 degenerate panel",
            "panel 12",
            "(50.000000, -8.000000, 0.000000)",
        ],
    );
}

#[test]
fn duplicate_triangle_is_refused() {
    let mut mesh = ship_box();
    let [a, b, c] = mesh.triangles[3];
    mesh.triangles.push([c, b, a]);
    let m = err_msg(check_mesh("dup.stl", &mut mesh));
    assert_contains(&m, &["dup.stl", "1 duplicate panel", "panels 3 and 12"]);
}

#[test]
fn non_manifold_edge_is_refused() {
    // Two boxes touching along one edge: that edge is used by four panels.
    let mut mesh = box_mesh([0.0; 3], [10.0; 3]);
    let other = box_mesh([10.0, 10.0, 0.0], [20.0, 20.0, 10.0]);
    let base = mesh.vertices.len() as u32;
    mesh.vertices.extend(other.vertices);
    mesh.triangles
        .extend(other.triangles.iter().map(|t| t.map(|k| k + base)));
    mesh.weld(1e-9);
    let m = err_msg(check_mesh("touch.stl", &mut mesh));
    assert_contains(&m, &["non-manifold: 1 edge", "used by 4 panels"]);
}

#[test]
fn two_separate_bodies_are_noted_and_each_oriented() {
    let mut mesh = box_mesh([0.0, -6.0, 0.0], [40.0, -2.0, 5.0]);
    let mut other = box_mesh([0.0, 2.0, 0.0], [40.0, 6.0, 5.0]);
    other.flip();
    let base = mesh.vertices.len() as u32;
    mesh.vertices.extend(other.vertices);
    mesh.triangles
        .extend(other.triangles.iter().map(|t| t.map(|k| k + base)));
    let r = check_mesh("cat.stl", &mut mesh).unwrap();
    assert_rel(r.volume_m3, 2.0 * 40.0 * 4.0 * 5.0, 1e-12);
    assert_eq!(
        r.repairs,
        vec!["normals of 1 of 2 parts pointed inward: flipped their 12 panels"]
    );
    assert!(r
        .notes
        .iter()
        .any(|n| n.contains("2 separate closed parts")));
}

#[test]
fn millimetre_mesh_is_refused() {
    let mut mesh = box_mesh([0.0, -250.0, 0.0], [3000.0, 250.0, 400.0]);
    let m = err_msg(check_mesh("mm.stl", &mut mesh));
    assert_contains(&m, &["mm.stl", "millimetres", "scale it to metres"]);
}

#[test]
fn tiny_mesh_is_refused_but_model_scale_is_noted() {
    let mut tiny = box_mesh([0.0; 3], [0.2, 0.05, 0.05]);
    let m = err_msg(check_mesh("tiny.stl", &mut tiny));
    assert_contains(&m, &["0.200 m long", "full-scale metres"]);

    let mut model = box_mesh([0.0, -0.4, 0.0], [5.0, 0.4, 0.5]);
    let r = check_mesh("model.stl", &mut model).unwrap();
    assert_rel(r.volume_m3, 5.0 * 0.8 * 0.5, 1e-12);
    assert!(r.notes.iter().any(|n| n.contains("5.000 m long")));
}

#[test]
fn nan_coordinate_is_refused() {
    let mut mesh = ship_box();
    mesh.vertices[3].y = f64::NAN;
    let m = err_msg(check_mesh("nan.stl", &mut mesh));
    assert_contains(&m, &["nan.stl", "vertex 3", "non-finite"]);
}

#[test]
fn empty_and_bad_index_meshes_are_refused() {
    let m = err_msg(check_mesh("none", &mut Mesh::default()));
    assert_contains(&m, &["no panels"]);
    let mut mesh = ship_box();
    mesh.triangles[2][1] = 99;
    let m = err_msg(check_mesh("idx", &mut mesh));
    assert_contains(&m, &["panel 2", "only 8 vertices"]);
}

// ---------------------------------------------------------------- GDF

/// A GDF text of the given quads (4 vertices each), three numbers per line.
fn gdf_text(isx: u8, isy: u8, quads: &[[Vector3<f64>; 4]]) -> String {
    let mut s = format!(
        "test body\n 1.0 9.80665 ULEN GRAV\n {isx} {isy}\n {} 0\n",
        quads.len()
    );
    for q in quads {
        for v in q {
            s.push_str(&format!("{} {} {}\n", v.x, v.y, v.z));
        }
    }
    s
}

/// The faces of the box `lo`–`hi` as quads, leaving out the faces whose index (into
/// [`BOX_QUADS`]) is in `skip`.
fn box_quads(lo: [f64; 3], hi: [f64; 3], skip: &[usize]) -> Vec<[Vector3<f64>; 4]> {
    let m = box_mesh(lo, hi);
    BOX_QUADS
        .iter()
        .enumerate()
        .filter(|(i, _)| !skip.contains(i))
        .map(|(_, q)| q.map(|k| m.vertices[k as usize]))
        .collect()
}

#[test]
fn gdf_half_box_is_mirrored_about_y() {
    // Full box x 0..60, y −5..5, z −4..3; the file holds y ≥ 0 without the y = 0 face.
    let text = gdf_text(0, 1, &box_quads([0.0, 0.0, -4.0], [60.0, 5.0, 3.0], &[2]));
    let mut mesh = gdf::read_gdf("half.gdf", &text).unwrap();
    assert_eq!(mesh.triangles.len(), 20);
    let (lo, hi) = mesh.bounds();
    assert_eq!((lo.y, hi.y), (-5.0, 5.0));
    assert_eq!(
        (lo.z, hi.z),
        (-4.0, 3.0),
        "GDF coordinates are kept as given"
    );
    let r = check_mesh("half.gdf", &mut mesh).unwrap();
    assert!(r.repairs.is_empty(), "{:?}", r.repairs);
    assert_rel(r.volume_m3, 60.0 * 10.0 * 7.0, 1e-12);
    assert_rel(
        r.area_m2,
        2.0 * (60.0 * 10.0 + 60.0 * 7.0 + 10.0 * 7.0),
        1e-12,
    );
}

#[test]
fn gdf_quarter_box_is_mirrored_about_x_and_y() {
    // Full box x −30..30, y −5..5, z −4..0; the file holds x ≥ 0, y ≥ 0 without the x = 0
    // and y = 0 faces.
    let text = gdf_text(
        1,
        1,
        &box_quads([0.0, 0.0, -4.0], [30.0, 5.0, 0.0], &[0, 2]),
    );
    let mut mesh = gdf::read_gdf("quarter.gdf", &text).unwrap();
    assert_eq!(mesh.triangles.len(), 32);
    let r = check_mesh("quarter.gdf", &mut mesh).unwrap();
    assert!(r.repairs.is_empty(), "{:?}", r.repairs);
    assert_rel(r.volume_m3, 60.0 * 10.0 * 4.0, 1e-12);
}

#[test]
fn gdf_free_format_and_fortran_exponents() {
    // All 72 numbers of a box on few lines, with D exponents and commas, NPAN alone.
    let quads = box_quads([0.0, -8.0, 0.0], [100.0, 8.0, 12.0], &[]);
    let numbers: Vec<String> = quads
        .iter()
        .flat_map(|q| q.iter().flat_map(|v| [v.x, v.y, v.z]))
        .map(|x| format!("{x:.4E}").replace('E', "D"))
        .collect();
    let mut text = String::from("header\n1 9.81\n0 0\n6\n");
    for chunk in numbers.chunks(8) {
        text.push_str(&chunk.join(", "));
        text.push('\n');
    }
    text.push_str("trailing text after the panels is ignored\n");
    let mesh = gdf::read_gdf("free.gdf", &text).unwrap();
    check_ship("free.gdf", mesh);
}

#[test]
fn gdf_bad_header() {
    let good = gdf::write_gdf(&ship_box(), "box");
    let with_line = |n: usize, s: &str| {
        let mut l: Vec<&str> = good.lines().collect();
        l[n - 1] = s;
        l.join("\n")
    };
    let m = err_msg(gdf::read_gdf("h.gdf", &with_line(2, "ULEN GRAV")));
    assert_contains(
        &m,
        &[
            "h.gdf",
            "line 2: expected `ULEN GRAV`",
            "found text that is not numbers: this is not a WAMIT GDF file",
        ],
    );
    // Issue 28: a file that is not a GDF (a path to the wrong file) has its lines not echoed.
    let m = err_msg(gdf::read_gdf(
        "notes.txt",
        "root:x:0:0:root
secret line two
three
four
",
    ));
    assert!(!m.contains("secret"), "{m}");
    assert_contains(&m, &["notes.txt", "line 2", "not a WAMIT GDF file"]);
    let m = err_msg(gdf::read_gdf("h.gdf", &with_line(3, "2 0")));
    assert_contains(&m, &["line 3: expected `ISX ISY`", "found `2 0`"]);
    let m = err_msg(gdf::read_gdf("h.gdf", &with_line(4, "twelve")));
    assert_contains(&m, &["line 4: NPAN", "positive integer", "`twelve`"]);
    let m = err_msg(gdf::read_gdf("h.gdf", &with_line(4, "0")));
    assert_contains(&m, &["NPAN", "positive integer"]);
    let m = err_msg(gdf::read_gdf("h.gdf", "only a header\n1 9.81\n"));
    assert_contains(&m, &["line 3", "file ends"]);
    // NPAN followed by IGDEF (or anything) is fine.
    let ok = gdf::read_gdf("h.gdf", &with_line(4, "12 0 IGDEF")).unwrap();
    assert_eq!(ok.triangles.len(), 12);
}

#[test]
fn gdf_too_few_numbers() {
    let text = gdf_text(0, 0, &box_quads([0.0; 3], [10.0; 3], &[5]));
    let text = text.replacen("\n 5 0\n", "\n 6 0\n", 1);
    let m = err_msg(gdf::read_gdf("few.gdf", &text));
    assert_contains(
        &m,
        &["few.gdf", "expected 12·NPAN = 72 numbers", "found 60"],
    );
}

#[test]
fn gdf_non_numeric_token() {
    let mut text = gdf_text(0, 0, &box_quads([0.0; 3], [10.0; 3], &[]));
    text = text.replacen("10 0 0\n", "10 zero 0\n", 1);
    let line = text
        .lines()
        .position(|l| l.contains("zero"))
        .map(|i| i + 1)
        .unwrap();
    let m = err_msg(gdf::read_gdf("tok.gdf", &text));
    assert_contains(&m, &[&format!("line {line}: expected a number"), "`zero`"]);
}

#[test]
fn gdf_vertex_on_wrong_side_of_symmetry_plane() {
    let text = gdf_text(0, 1, &box_quads([0.0, -1.0, -4.0], [60.0, 5.0, 3.0], &[2]));
    let m = err_msg(gdf::read_gdf("side.gdf", &text));
    assert_contains(&m, &["ISY = 1", "y = -1"]);
}

#[test]
fn gdf_open_wetted_surface_is_refused_by_the_check() {
    // A WAMIT-style body open at the waterline z = 0 (no lid).
    let text = gdf_text(0, 0, &box_quads([0.0, -5.0, -4.0], [60.0, 5.0, 0.0], &[5]));
    let mut mesh = gdf::read_gdf("wet.gdf", &text).unwrap();
    let m = err_msg(check_mesh("wet.gdf", &mut mesh));
    assert_contains(
        &m,
        &["open mesh: 4 boundary edges", "closed up to the deck"],
    );
}

// ---------------------------------------------------------------- issue 18: closed but wrong

/// Two meshes as one (the second's vertex indices shifted).
fn union(a: Mesh, b: Mesh) -> Mesh {
    let n = a.vertices.len() as u32;
    let mut m = a;
    m.vertices.extend(b.vertices);
    m.triangles
        .extend(b.triangles.iter().map(|t| [t[0] + n, t[1] + n, t[2] + n]));
    m
}

#[test]
fn intersecting_boxes_are_refused() {
    // Two closed boxes running into each other: each is a valid closed surface, but their
    // common volume would count twice (the issue's CB 1.30).
    let two = union(ship_box(), box_mesh([50.0, -4.0, 2.0], [150.0, 4.0, 10.0]));
    let msg = err_msg(check_mesh("two.stl", &mut two.clone()));
    assert_contains(&msg, &["two.stl", "crosses itself", "panel"]);
    // A box inside another: no panels cross, but the volume is more than the bounding box.
    let nested = union(ship_box(), box_mesh([10.0, -6.0, 1.0], [90.0, 6.0, 11.0]));
    let msg = err_msg(check_mesh("nested.stl", &mut nested.clone()));
    assert_contains(&msg, &["nested.stl", "more than its bounding box"]);
}

#[test]
fn self_intersecting_surface_is_refused() {
    // The box's upper corner (100, 8, 12) pushed below the bottom: the mesh stays closed,
    // manifold and consistently wound, but its top panels pass through the bottom.
    let mut m = ship_box();
    m.vertices[7] = Vector3::new(100.0, 8.0, -6.0);
    let msg = err_msg(check_mesh("folded.stl", &mut m));
    assert_contains(&msg, &["folded.stl", "crosses itself"]);
}

#[test]
fn valid_meshes_pass_the_self_intersection_check() {
    // The shipped hulls at every density, and a box with every face split into a fan of
    // coplanar triangles (exactly coplanar neighbours, the hard case of the predicates).
    for name in heelwave::hull::builtin_names() {
        for density in [
            heelwave::hull::MeshDensity::Coarse,
            heelwave::hull::MeshDensity::Fine,
        ] {
            heelwave::hull::builtin_hull(name, density).expect("shipped hull is valid");
        }
    }
    let mut fan = Mesh::default();
    let b = ship_box();
    for q in BOX_QUADS {
        let c = q
            .iter()
            .map(|&k| b.vertices[k as usize])
            .sum::<Vector3<f64>>()
            / 4.0;
        let base = fan.vertices.len() as u32;
        fan.vertices
            .extend(q.iter().map(|&k| b.vertices[k as usize]));
        fan.vertices.push(c);
        for k in 0..4u32 {
            fan.triangles.push([base + 4, base + k, base + (k + 1) % 4]);
        }
    }
    fan.weld(1e-9);
    let r = check_mesh("fan box", &mut fan).expect("a box of fans is valid");
    assert_rel(r.volume_m3, SHIP_VOLUME, 1e-12);
}

/// A hull file of a box barge (L 100, B 20, D 10 m) with the given changes to its JSON.
fn barge_json(edit: impl Fn(&mut serde_json::Value)) -> String {
    let f = heelwave::hull::box_barge_default();
    let mut v: serde_json::Value =
        serde_json::from_str(&heelwave::hull::sections::to_json(&f)).unwrap();
    edit(&mut v);
    v.to_string()
}

fn hull_json_err(text: &str) -> String {
    err_msg(heelwave::hull::HullFile::from_json("barge.hull.json", text))
}

#[test]
fn self_crossing_section_is_refused() {
    let text = barge_json(|v| {
        v["sections"][0]["points"] = serde_json::json!([[0, 0], [5, 0], [5, 6], [1, 2], [6, 3]]);
    });
    let msg = hull_json_err(&text);
    assert_contains(
        &msg,
        &["barge.hull.json", "section 0", "crosses itself", "segment"],
    );
    // Folding straight back along itself counts too.
    let text = barge_json(|v| {
        v["sections"][1]["points"] = serde_json::json!([[0, 0], [10, 0], [4, 0], [10, 10]]);
    });
    assert_contains(&hull_json_err(&text), &["section 1", "crosses itself"]);
}

#[test]
fn hull_file_keel_far_from_the_baseline_is_refused() {
    // Heights are above the baseline (the keel at midships): a keel at z = 100 m would put
    // the file's own KG below the keel and report a 104 m draft.
    let text = barge_json(|v| {
        for s in v["sections"].as_array_mut().unwrap() {
            for p in s["points"].as_array_mut().unwrap() {
                p[1] = serde_json::json!(p[1].as_f64().unwrap() + 100.0);
            }
        }
    });
    assert_contains(&hull_json_err(&text), &["keel at midships", "z = 100"]);
}

#[test]
fn bare_mesh_keel_far_from_the_baseline_is_moved_to_it_with_a_note() {
    // A bare mesh has no baseline: it is taken through the keel at midships, so KG and the
    // drafts mean what they say (the issue's keel at z = 100 reported a 103.9 m draft).
    let mut m = ship_box();
    m.translate(Vector3::new(0.0, 0.0, 100.0));
    let bytes = stl::write_stl_binary(&m);
    let hull =
        heelwave::hull::load_hull("high.stl", &bytes, heelwave::hull::MeshDensity::Coarse).unwrap();
    let (lo, hi) = hull.mesh.bounds();
    assert_eq!((lo.z, hi.z), (0.0, 12.0));
    assert!(
        hull.notes
            .iter()
            .any(|n| n.contains("moved down by 100.000 m")),
        "{:?}",
        hull.notes
    );
    // A mesh with its keel on z = 0 is left as it is, without a note.
    let hull = heelwave::hull::load_hull(
        "box.stl",
        &stl::write_stl_binary(&ship_box()),
        heelwave::hull::MeshDensity::Coarse,
    )
    .unwrap();
    assert!(!hull.notes.iter().any(|n| n.contains("moved")));
}

#[test]
fn hull_file_particulars_out_of_range_are_refused() {
    for (field, value, range) in [
        ("alpha_per_s", -0.1, "between 0 and 10"),
        ("kyy_m", 0.0, "positive"),
        ("density_kg_m3", -1.0, "between 500 and 2000"),
        ("kxx_m", 1e300, "positive"),
        ("displacement_t", -5.0, "positive"),
    ] {
        let text = barge_json(|v| v["particulars"][field] = serde_json::json!(value));
        let msg = hull_json_err(&text);
        assert_contains(
            &msg,
            &["barge.hull.json", &format!("particulars.{field}"), range],
        );
        assert!(msg.len() < 200, "{msg}");
    }
}

#[test]
fn hull_file_objects_given_as_arrays_are_refused() {
    // serde would take a positional array for a struct: [8635] as the displacement.
    let text = barge_json(|v| v["particulars"] = serde_json::json!([8635.0, 7.555]));
    assert_contains(
        &hull_json_err(&text),
        &["`particulars`", "object", "not a list"],
    );
    let text = barge_json(|v| {
        v["sections"][0] = serde_json::json!([0.0, [[0, 0], [10, 0], [10, 10]]]);
    });
    assert_contains(&hull_json_err(&text), &["`sections`", "object"]);
    let whole = r#"["heelwave-hull/1", "x", "", 10, {}, []]"#;
    assert_contains(&hull_json_err(whole), &["the hull file", "object"]);
}

#[test]
fn hull_file_numbers_out_of_range_are_refused() {
    // JSON has no NaN; a number beyond f64 is refused by the parser with its position, an
    // Lpp the sections cannot hold by the check (printed short, not with 301 digits).
    let text = barge_json(|v| v["lpp_m"] = serde_json::json!(1e300));
    let msg = hull_json_err(&text);
    assert_contains(&msg, &["lpp_m = 1e300", "does not fit the sections"]);
    let text = barge_json(|_| {}).replace("\"lpp_m\":100,", "\"lpp_m\":1e400,");
    assert_contains(&hull_json_err(&text), &["out of range", "column"]);
}

#[test]
fn sections_csv_nan_is_refused_with_its_line() {
    // Used to panic in the sort (`make-hulls` exit 101).
    let csv = "station,x_fromAP,part,k,y,z\n0,0,0,0,0,0\n0,0,0,1,NaN,1\n1,10,0,0,0,0\n";
    let msg = err_msg(heelwave::hull::HullFile::from_sections_csv(
        "s.csv", csv, 10.0,
    ));
    assert_contains(&msg, &["s.csv", "line 3", "y `NaN` is not a finite number"]);
    let csv = "0,inf,0,0,0,0\n";
    assert_contains(
        &err_msg(heelwave::hull::HullFile::from_sections_csv(
            "s.csv", csv, 10.0,
        )),
        &["line 1", "x_fromAP `inf`"],
    );
    let csv = "0,0,0.5,0,0,0\n";
    assert_contains(
        &err_msg(heelwave::hull::HullFile::from_sections_csv(
            "s.csv", csv, 10.0,
        )),
        &["part `0.5` is not a whole number"],
    );
}

#[test]
fn byte_order_mark_at_the_start_is_accepted() {
    let bom = "\u{feff}";
    let json = format!("{bom}{}", barge_json(|_| {}));
    heelwave::hull::HullFile::from_json("b.hull.json", &json).expect("hull JSON with a BOM");
    heelwave::hull::load_hull(
        "b.hull.json",
        json.as_bytes(),
        heelwave::hull::MeshDensity::Coarse,
    )
    .expect("hull file with a BOM");
    let ascii = format!("{bom}{}", stl::write_stl_ascii(&ship_box(), "box"));
    check_ship(
        "bom.stl",
        stl::read_stl("bom.stl", ascii.as_bytes()).unwrap(),
    );
    let g = format!("{bom}{}", gdf::write_gdf(&ship_box(), "box"));
    check_ship("bom.gdf", gdf::read_gdf("bom.gdf", &g).unwrap());
    let csv = format!("{bom}station,x_fromAP,part,k,y,z\n0,0,0,0,0,0\n0,0,0,1,5,0\n0,0,0,2,5,5\n1,10,0,0,0,0\n1,10,0,1,5,0\n1,10,0,2,5,5\n");
    heelwave::hull::HullFile::from_sections_csv("b.csv", &csv, 10.0).expect("CSV with a BOM");
    let one = format!("{bom}6.283185 1 1 1.0 0.1\n6.283185 3 3 1.0 0.1\n6.283185 5 5 1.0 0.1\n");
    heelwave::hydrodynamics::wamit::read_wamit_1("b.1", &one).expect("WAMIT file with a BOM");
}

#[test]
fn contents_above_the_format_cap_are_refused_before_parsing() {
    // The page passes file contents: the same caps as the command line's reads.
    let cap = heelwave::hull::sections::JSON_CAP.bytes as usize;
    let big = vec![b' '; cap + 1];
    let msg = err_msg(heelwave::hull::load_hull(
        "big.hull.json",
        &big,
        heelwave::hull::MeshDensity::Coarse,
    ));
    assert_contains(
        &msg,
        &[
            "big.hull.json",
            "more than the cap",
            "500 000 section points",
        ],
    );
}

#[test]
fn echoed_user_text_is_sanitised_and_short() {
    use heelwave::error::{shown_number, user_text};
    let evil = "\u{1b}[31mred\nsecond line\u{202e}\t";
    let t = user_text(evil);
    assert!(
        !t.chars().any(|c| c.is_control() || c == '\u{202e}'),
        "{t:?}"
    );
    let long = "x".repeat(5_000_000);
    assert_eq!(user_text(&long).chars().count(), 81);
    assert_eq!(shown_number(1e300), "1e300");
    assert_eq!(shown_number(-2.5e-7), "-2.5e-7");
    assert_eq!(shown_number(7.555), "7.555");
    assert_eq!(shown_number(142.0), "142");
    // A hull name with escapes and line breaks reaches the message cleaned.
    let text = barge_json(|v| {
        v["name"] = serde_json::json!(evil);
        v["particulars"]["kyy_m"] = serde_json::json!(0.0);
    });
    let msg = err_msg(heelwave::hull::HullFile::from_json(evil, &text));
    assert!(!msg.chars().any(|c| c.is_control()), "{msg:?}");
}

// Reads the reference STL from disk: native only (no file system in the wasm tests).
#[cfg(not(target_arch = "wasm32"))]
#[test]
fn a_lent_hull_is_resolved_without_reading_its_file_again() {
    // The page's registry parses a hull file once and lends the hull to every resolve
    // (issue 18: a 200k-facet STL was re-parsed on every change of the form).
    use heelwave::resolve::{with_loaded_hull, LoadedHull};
    use heelwave::scenario::Scenario;
    use std::cell::Cell;
    use std::sync::Arc;
    let bytes = std::fs::read(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/hulls/source/dtmb5415/dtmb5415_iges_fullscale_L142.0.stl"
    ))
    .unwrap();
    let reads = Cell::new(0);
    let read = |_: &str| {
        reads.set(reads.get() + 1);
        Ok(bytes.clone())
    };
    let s = Scenario::from_json(r#"{"hull": "ship.stl", "hydrodynamics": "none"}"#).unwrap();
    let hull = Arc::new(s.load_hull(Some(&read)).unwrap());
    assert_eq!(reads.get(), 1);
    let direct = heelwave::api::hydrostatics(&s, Some(&read)).unwrap();
    assert_eq!(reads.get(), 2);
    let loaded = LoadedHull {
        name: "ship.stl".into(),
        key: s.hull_load_key(),
        hull,
    };
    let lent = with_loaded_hull(loaded.clone(), || {
        heelwave::api::hydrostatics(&s, Some(&read)).unwrap()
    });
    assert_eq!(reads.get(), 2, "the lent hull is used, the file not read");
    // The same numbers as from the file.
    assert_eq!(
        serde_json::to_value(&lent).unwrap(),
        serde_json::to_value(&direct).unwrap()
    );
    // Another name or another panel density is not that hull: the file is read.
    let other = Scenario::from_json(r#"{"hull": "other.stl", "hydrodynamics": "none"}"#).unwrap();
    with_loaded_hull(loaded.clone(), || other.load_hull(Some(&read)).unwrap());
    assert_eq!(reads.get(), 3);
    let fine = Scenario::from_json(r#"{"hull": "ship.stl", "mesh": "fine"}"#).unwrap();
    with_loaded_hull(loaded, || fine.load_hull(Some(&read)).unwrap());
    assert_eq!(reads.get(), 4);
    // Lent only inside: afterwards the file is read again.
    s.load_hull(Some(&read)).unwrap();
    assert_eq!(reads.get(), 5);
}

// Reads the reference STL from disk: native only (no file system in the wasm tests).
#[cfg(not(target_arch = "wasm32"))]
#[test]
fn an_imported_mesh_cut_into_sections_floats_like_the_full_mesh() {
    // Issue 15 item 7: the 49 776-facet reference STL of DTMB 5415 cut into 41 sections and
    // panelled coarse floats like the full mesh at the same loading: the ruled hull between
    // stations and the end insets cost under 1 % of volume, of GMt and of GZ at 30° (0.43 %,
    // 0.09 % and 0.22 % on 1 914 panels).
    use heelwave::scenario::Scenario;
    let bytes = std::fs::read(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/hulls/source/dtmb5415/dtmb5415_iges_fullscale_L142.0.stl"
    ))
    .unwrap();
    let read = |_: &str| Ok(bytes.clone());
    let full_case = Scenario::from_json(
        r#"{"hull": "ship.stl", "hydrodynamics": "none", "loading": {"displacement_t": 8635, "kg_m": 7.555}}"#,
    )
    .unwrap();
    let full = heelwave::api::mesh_figures(&full_case, Some(&read)).unwrap();
    let mut cut_case = full_case.clone();
    cut_case.mesh_stations = Some(41);
    cut_case.loading = full.loading.clone();
    let cut = heelwave::api::mesh_figures(&cut_case, Some(&read)).unwrap();
    let rel = |a: f64, b: f64| (a - b).abs() / b.abs();
    eprintln!("full {full:?}\ncut {cut:?}");
    assert_eq!(full.panels, 49_776);
    assert!(cut.panels < 3_000, "{} panels", cut.panels);
    assert!(rel(cut.enclosed_volume_m3, full.enclosed_volume_m3) < 0.01);
    assert!(
        (cut.draft_m - full.draft_m).abs() < 0.05,
        "{} vs {}",
        cut.draft_m,
        full.draft_m
    );
    assert!(
        rel(cut.gmt_m, full.gmt_m) < 0.01,
        "{} vs {}",
        cut.gmt_m,
        full.gmt_m
    );
    assert!(
        rel(cut.gz_30_m, full.gz_30_m) < 0.01,
        "{} vs {}",
        cut.gz_30_m,
        full.gz_30_m
    );
    // More stations and a finer density come closer.
    let mut fine_case = cut_case.clone();
    fine_case.mesh_stations = Some(161);
    fine_case.mesh = heelwave::hull::MeshDensity::Fine;
    let fine = heelwave::api::mesh_figures(&fine_case, Some(&read)).unwrap();
    eprintln!("fine {fine:?}");
    assert!(
        rel(fine.enclosed_volume_m3, full.enclosed_volume_m3)
            < rel(cut.enclosed_volume_m3, full.enclosed_volume_m3)
    );
    // The notes say what was done.
    let hull = cut_case.load_hull(Some(&read)).unwrap();
    assert!(
        hull.notes
            .iter()
            .any(|n| n.contains("cut into 41 sections")),
        "{:?}",
        hull.notes
    );
    // Out of range: a message naming the field.
    let mut bad = cut_case.clone();
    bad.mesh_stations = Some(2);
    let e = heelwave::api::mesh_figures(&bad, Some(&read))
        .unwrap_err()
        .to_string();
    assert!(e.contains("mesh_stations"), "{e}");
}
