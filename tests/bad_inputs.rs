//! Every bad input we could think of, through the command line: each must exit non-zero with
//! one line on stderr that names what is wrong, print nothing on stdout, never panic, and
//! finish in bounded time. The table of cases and messages is written to
//! `bad_inputs.md` in cargo's test temp folder (the issue note quotes it). The WebAssembly door throws the same
//! messages (same `api` functions; `tests/wasm_api.rs`). Native only.
#![cfg(not(target_arch = "wasm32"))]

use std::io::Write;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

fn tmp(name: &str, bytes: &[u8]) -> String {
    let dir = std::env::temp_dir().join(format!("heelwave-bad-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, bytes).unwrap();
    p.to_string_lossy().into_owned()
}

/// Run with a deadline (a hang is a failure, not a stuck test: exit code −2). `HEELWAVE_BIN` runs the
/// table against another build (e.g. an older one, to see which cases it fails).
fn run(args: &[String], stdin: &str) -> (i32, String, String) {
    let deadline = std::env::var("HEELWAVE_DEADLINE_S")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(120);
    run_within(args, stdin.as_bytes(), deadline)
}

/// [`run`] with its deadline in s and the standard input as bytes. The input is written and
/// the outputs are read on threads of their own: a child that refuses at once and exits
/// before reading its input (a broken pipe, not a failure of the test), or one that prints
/// more than a pipe holds before it reads the rest, cannot fail or hang the test.
fn run_within(args: &[String], stdin: &[u8], deadline: u64) -> (i32, String, String) {
    use std::io::Read;
    let bin = std::env::var("HEELWAVE_BIN").unwrap_or(env!("CARGO_BIN_EXE_heelwave").into());
    let mut child = Command::new(bin)
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut input = child.stdin.take().unwrap();
    let bytes = stdin.to_vec();
    // A write error means the child stopped reading (it exited): what it printed is checked.
    let writer = std::thread::spawn(move || drop(input.write_all(&bytes)));
    let drain = |mut r: Box<dyn Read + Send>| {
        std::thread::spawn(move || {
            let mut v = Vec::new();
            let _ = r.read_to_end(&mut v);
            String::from_utf8_lossy(&v).into_owned()
        })
    };
    let out = drain(Box::new(child.stdout.take().unwrap()));
    let err = drain(Box::new(child.stderr.take().unwrap()));
    let start = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break status;
        }
        if start.elapsed() > Duration::from_secs(deadline) {
            child.kill().unwrap();
            let _ = child.wait();
            return (
                -2,
                String::new(),
                format!("did not finish within {deadline} s"),
            );
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    let _ = writer.join();
    (
        status.code().unwrap_or(-1),
        out.join().unwrap(),
        err.join().unwrap(),
    )
}

#[test]
fn every_bad_input_gets_a_clear_one_line_answer() {
    let cube = |scale: f64| {
        let mut s = String::from("solid c\n");
        let v =
            |x: f64, y: f64, z: f64| format!("vertex {} {} {}\n", x * scale, y * scale, z * scale);
        let quads = [
            [(0., 0., 0.), (0., 1., 0.), (1., 1., 0.), (1., 0., 0.)],
            [(0., 0., 1.), (1., 0., 1.), (1., 1., 1.), (0., 1., 1.)],
            [(0., 0., 0.), (1., 0., 0.), (1., 0., 1.), (0., 0., 1.)],
            [(0., 1., 0.), (0., 1., 1.), (1., 1., 1.), (1., 1., 0.)],
            [(0., 0., 0.), (0., 0., 1.), (0., 1., 1.), (0., 1., 0.)],
            [(1., 0., 0.), (1., 1., 0.), (1., 1., 1.), (1., 0., 1.)],
        ];
        for q in quads {
            for t in [[q[0], q[1], q[2]], [q[0], q[2], q[3]]] {
                s += "facet normal 0 0 0\nouter loop\n";
                for p in t {
                    s += &v(p.0, p.1, p.2);
                }
                s += "endloop\nendfacet\n";
            }
        }
        s + "endsolid c\n"
    };
    let mm = tmp("mm.stl", cube(20_000.0).as_bytes());
    let open = tmp(
        "open.stl",
        (cube(20.0)
            .lines()
            .take(1 + 7 * 11)
            .collect::<Vec<_>>()
            .join("\n")
            + "\nendsolid c\n")
            .as_bytes(),
    );
    let empty = tmp("empty.stl", b"");
    let mut trunc = vec![0u8; 80];
    trunc.extend_from_slice(&12u32.to_le_bytes());
    trunc.extend(vec![0u8; 50 * 11]);
    let trunc = tmp("truncated.stl", &trunc);
    let garbage = tmp(
        "garbage.stl",
        b"solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0\n",
    );
    let gdf_bad = tmp("bad.gdf", b"header\n1.0 9.81\n0 0\nmany\n");
    let gdf_short = tmp(
        "short.gdf",
        b"header\n1.0 9.81\n0 0\n2\n0 0 0 1 0 0 1 1 0\n",
    );
    let json_bad = tmp("bad.hull.json", br#"{"format":"heelwave-hull/1","name":"x","lpp_m":10,"sections":[{"x_m":0,"points":[[0,0],[1,1]]}]}"#);
    let csv_bad = tmp("decay.csv", b"t,roll\n0,1\n1,two\n");
    let wamit_dir = std::env::temp_dir().join(format!("heelwave-bad-{}", std::process::id()));
    let wamit = wamit_dir.join("results").to_string_lossy().into_owned();
    std::fs::write(format!("{wamit}.1"), "1.0 3 3 not-a-number\n").unwrap();
    // Issue 18: one file per cause.
    let dir = wamit_dir.clone();
    let link = |name: &str| {
        let p = dir.join(name);
        let _ = std::fs::remove_file(&p);
        std::os::unix::fs::symlink("/dev/zero", &p).unwrap();
        p.to_string_lossy().into_owned()
    };
    let zero_stl = link("zero.stl");
    let zero_csv = link("zero.csv");
    let zero_json = link("zero.json");
    let zero_wamit = dir.join("zero").to_string_lossy().into_owned();
    link("zero.1");
    // WAMIT files: a good .1 and .3fk/.3sc to combine with one bad file at a time.
    let one = |lines: &str| {
        let mut s = String::new();
        for per in ["12.566371", "6.283185"] {
            for (i, j, a, b) in [
                (1, 1, "1e2", "1e1"),
                (3, 3, "2e3", "5e2"),
                (5, 5, "4e5", "2e4"),
            ] {
                s += &format!("{per} {i} {j} {a} {b}\n");
            }
        }
        s + lines
    };
    let three = "12.566371 180 1 1e2 0 1e2 0\n12.566371 180 3 2e3 0 2e3 0\n12.566371 180 5 5e3 0 5e3 0\n6.283185 180 1 1e2 0 1e2 0\n6.283185 180 3 2e3 0 2e3 0\n6.283185 180 5 5e3 0 5e3 0\n";
    let wamit_case = |name: &str, dot1: &str, exts: &[&str]| {
        let base = dir.join(name).to_string_lossy().into_owned();
        std::fs::write(format!("{base}.1"), dot1).unwrap();
        for e in exts {
            std::fs::write(format!("{base}{e}"), three).unwrap();
        }
        base
    };
    let neg_damping = wamit_case(
        "neg_damping",
        &one("").replace("6.283185 3 3 2e3 5e2", "6.283185 3 3 2e3 -5e2"),
        &[".3fk", ".3sc"],
    );
    let huge_a33 = wamit_case(
        "huge_a33",
        &one("").replace("6.283185 3 3 2e3", "6.283185 3 3 1e300"),
        &[".3fk", ".3sc"],
    );
    let big_a33 = wamit_case(
        "big_a33",
        &one("").replace("6.283185 3 3 2e3", "6.283185 3 3 1e15"),
        &[".3fk", ".3sc"],
    );
    let missing_mode = wamit_case(
        "missing_mode",
        &one("").replace("6.283185 5 5 4e5 2e4\n", ""),
        &[".3fk", ".3sc"],
    );
    let conflicting = wamit_case(
        "conflicting",
        &one("6.283185 3 3 2.5e3 5e2\n"),
        &[".3fk", ".3sc"],
    );
    let total_only = wamit_case("total_only", &one(""), &[".3"]);
    let hull_json = |name: &str, edit: &dyn Fn(&mut serde_json::Value)| {
        let f = heelwave::hull::box_barge_default();
        let mut v: serde_json::Value =
            serde_json::from_str(&heelwave::hull::sections::to_json(&f)).unwrap();
        edit(&mut v);
        tmp(name, v.to_string().as_bytes())
    };
    let neg_alpha = hull_json("neg_alpha.hull.json", &|v| {
        v["particulars"]["alpha_per_s"] = serde_json::json!(-0.1)
    });
    let zero_kyy = hull_json("zero_kyy.hull.json", &|v| {
        v["particulars"]["kyy_m"] = serde_json::json!(0)
    });
    let neg_density = hull_json("neg_density.hull.json", &|v| {
        v["particulars"]["density_kg_m3"] = serde_json::json!(-1)
    });
    let array_particulars = hull_json("array.hull.json", &|v| {
        v["particulars"] = serde_json::json!([7.555])
    });
    let crossing_section = hull_json("crossing.hull.json", &|v| {
        v["sections"][0]["points"] = serde_json::json!([[0, 0], [5, 0], [5, 6], [1, 2], [6, 3]])
    });
    let high_keel = hull_json("high_keel.hull.json", &|v| {
        for s in v["sections"].as_array_mut().unwrap() {
            for p in s["points"].as_array_mut().unwrap() {
                p[1] = serde_json::json!(p[1].as_f64().unwrap() + 100.0);
            }
        }
    });
    let boxes = {
        let mut s = cube(20.0);
        s = s.replace("endsolid c\n", "");
        let second = cube(20.0).replacen("solid c\n", "", 1);
        // The second cube shifted by half its size: the two run into each other.
        let shifted: String = second
            .lines()
            .map(|l| match l.strip_prefix("vertex ") {
                Some(xyz) => {
                    let v: Vec<f64> = xyz.split(' ').map(|t| t.parse().unwrap()).collect();
                    format!("vertex {} {} {}\n", v[0] + 10.0, v[1] + 5.0, v[2] + 5.0)
                }
                None => format!("{l}\n"),
            })
            .collect();
        s += &shifted;
        tmp("two_boxes.stl", s.as_bytes())
    };
    let folded = tmp(
        "folded.stl",
        cube(20.0)
            .replace("vertex 20 20 20", "vertex 20 20 -10")
            .as_bytes(),
    );
    let sections_dir = dir.join("sections_nan");
    std::fs::create_dir_all(&sections_dir).unwrap();
    std::fs::write(
        sections_dir.join("dtmb5415_sections_L142.0.csv"),
        "station,x_fromAP,part,k,y,z\n0,0,0,0,0,0\n0,NaN,0,1,0,1\n1,10,0,0,0,0\n",
    )
    .unwrap();
    let sections_dir = sections_dir.to_string_lossy().into_owned();
    let huge_coordinate = tmp("huge.stl", cube(1e150).as_bytes());
    let evil_name = serde_json::to_string("\u{1b}[31mevil\nname.stl").unwrap();
    // Half a megabyte of name (the scenario file's cap is 1 MiB; a 10 MB one is refused by it).
    let long_name = format!(r#"{{"hull":"{}.stl"}}"#, "n".repeat(500_000));
    let huge_scenario = tmp(
        "huge_scenario.json",
        format!(r#"{{"hull":"{}.stl"}}"#, "n".repeat(10_000_000)).as_bytes(),
    );
    let tiny_decay = tmp(
        "tiny_decay.csv",
        (0..400)
            .map(|i| {
                let t = i as f64 * 0.1;
                format!("{t},{:e}\n", 1e-300 * (-0.05 * t).exp() * (0.6 * t).cos())
            })
            .collect::<String>()
            .as_bytes(),
    );
    // Issue 28, cause 5: records that are not decays.
    let decay_csv = |name: &str, roll_deg: &dyn Fn(f64) -> f64| {
        tmp(
            name,
            (0..600)
                .map(|i| {
                    let t = i as f64 * 0.1;
                    format!("{t},{}\n", roll_deg(t))
                })
                .collect::<String>()
                .as_bytes(),
        )
    };
    let growing_decay = decay_csv("growing.csv", &|t| 2.0 * (0.05 * t).exp() * (0.6 * t).cos());
    let square_decay = decay_csv("square.csv", &|t| 5.0 * (0.6 * t).cos().signum());
    // A path to an unrelated file: its lines are not echoed.
    let unrelated = tmp(
        "notes.txt",
        b"root:x:0:0:root:/root:/bin/bash\nsecret line two\n",
    );
    let unrelated_csv = tmp(
        "notes.csv",
        b"root:x:0:0:root:/root:/bin/bash\nsecret line two\n",
    );
    let dims = |extra: &str| {
        format!(
            r#"{{"hull":"dimensions","hull_spec":{{"lpp_m":100,"beam_m":10,"draft_m":5,"depth_m":8,{extra}}}}}"#
        )
    };
    let following =
        |v: f64| format!(r#"{{"speed_m_s":{v},"wave":{{"omega_rad_s":0.6283,"heading_deg":0}}}}"#);
    let hull = |p: &str, extra: &str| {
        format!(r#"{{"hull":{}{extra}}}"#, serde_json::to_string(p).unwrap())
    };
    let w = r#""wave":{"omega_rad_s":0.6283,"steepness":0.02}"#;
    let cases: Vec<(&str, Vec<&str>, String, &str)> = vec![
        (
            "empty STL",
            vec!["hydrostatics", "-"],
            hull(&empty, ""),
            "empty STL",
        ),
        (
            "binary STL with a wrong triangle count",
            vec!["hydrostatics", "-"],
            hull(&trunc, ""),
            "12 triangles",
        ),
        (
            "ASCII STL with a bad vertex line",
            vec!["hydrostatics", "-"],
            hull(&garbage, ""),
            "line 4",
        ),
        (
            "open mesh",
            vec!["hydrostatics", "-"],
            hull(&open, r#","loading":{"kg_m":5}"#),
            "open mesh",
        ),
        (
            "mesh in millimetres",
            vec!["hydrostatics", "-"],
            hull(&mm, ""),
            "millimetres",
        ),
        (
            "GDF with a bad NPAN",
            vec!["hydrostatics", "-"],
            hull(&gdf_bad, ""),
            "NPAN",
        ),
        (
            "GDF with too few numbers",
            vec!["hydrostatics", "-"],
            hull(&gdf_short, ""),
            "numbers",
        ),
        (
            "hull file with one section",
            vec!["hydrostatics", "-"],
            hull(&json_bad, ""),
            "at least two",
        ),
        (
            "missing hull file",
            vec!["hydrostatics", "-"],
            hull("/no/such/hull.stl", ""),
            "cannot read",
        ),
        (
            "unknown built-in hull",
            vec!["hydrostatics", "-"],
            r#"{"hull":"titanic"}"#.into(),
            "titanic",
        ),
        (
            "scenario not JSON",
            vec!["hydrostatics", "-"],
            "{hull:".into(),
            "scenario",
        ),
        (
            "unknown scenario field",
            vec!["simulate", "-"],
            r#"{"speed":3}"#.into(),
            "unknown field `speed`",
        ),
        (
            "wrong type",
            vec!["simulate", "-"],
            r#"{"speed_m_s":"fast"}"#.into(),
            "invalid type",
        ),
        (
            "null where a number is needed (a JS NaN)",
            vec!["simulate", "-"],
            r#"{"duration_s":null}"#.into(),
            "invalid type",
        ),
        (
            "negative displacement",
            vec!["hydrostatics", "-"],
            r#"{"loading":{"displacement_t":-5}}"#.into(),
            "loading.displacement_t",
        ),
        (
            "displacement above what the hull floats",
            vec!["hydrostatics", "-"],
            r#"{"loading":{"displacement_t":30000}}"#.into(),
            "can float",
        ),
        (
            "KG above the deck",
            vec!["hydrostatics", "-"],
            r#"{"loading":{"kg_m":20}}"#.into(),
            "above the deck",
        ),
        (
            "KG below the keel",
            vec!["hydrostatics", "-"],
            r#"{"loading":{"kg_m":-1}}"#.into(),
            "above the keel",
        ),
        (
            "LCG off the hull",
            vec!["hydrostatics", "-"],
            r#"{"loading":{"lcg_m":400}}"#.into(),
            "loading.lcg_m",
        ),
        (
            "zero kxx",
            vec!["simulate", "-"],
            r#"{"loading":{"kxx_m":0}}"#.into(),
            "loading.kxx_m",
        ),
        (
            "negative kyy",
            vec!["simulate", "-"],
            r#"{"loading":{"kyy_m":-3}}"#.into(),
            "loading.kyy_m",
        ),
        (
            "draft above the deck",
            vec!["hydrostatics", "-"],
            r#"{"loading":{"displacement_t":null,"draft_m":30}}"#.into(),
            "loading.draft_m",
        ),
        (
            "zero density",
            vec!["hydrostatics", "-"],
            r#"{"water":{"density_kg_m3":0}}"#.into(),
            "water.density_kg_m3",
        ),
        (
            "negative gravity",
            vec!["hydrostatics", "-"],
            r#"{"water":{"gravity_m_s2":-9.81}}"#.into(),
            "water.gravity_m_s2",
        ),
        (
            "negative roll damping",
            vec!["simulate", "-"],
            r#"{"damping":{"alpha_per_s":-0.1}}"#.into(),
            "damping.alpha_per_s",
        ),
        (
            "negative wave frequency",
            vec!["simulate", "-"],
            r#"{"wave":{"omega_rad_s":-0.5}}"#.into(),
            "wave.omega_rad_s",
        ),
        (
            "breaking steepness",
            vec!["simulate", "-"],
            r#"{"wave":{"omega_rad_s":0.6283,"steepness":0.2}}"#.into(),
            "breaking limit",
        ),
        (
            "breaking height",
            vec!["simulate", "-"],
            r#"{"wave":{"omega_rad_s":0.6283,"height_m":30}}"#.into(),
            "breaking limit",
        ),
        (
            "heading out of range",
            vec!["simulate", "-"],
            r#"{"wave":{"omega_rad_s":0.6283,"heading_deg":400}}"#.into(),
            "wave.heading_deg",
        ),
        (
            "negative speed",
            vec!["simulate", "-"],
            r#"{"speed_m_s":-2}"#.into(),
            "speed_m_s",
        ),
        (
            "ship riding the wave",
            vec!["simulate", "-"],
            r#"{"speed_m_s":15.61,"wave":{"omega_rad_s":0.6283,"heading_deg":0}}"#.to_string(),
            "rides the wave",
        ),
        (
            "crest position above 1",
            vec!["simulate", "-"],
            r#"{"heeling":{"crest_position":1.5}}"#.into(),
            "heeling.crest_position",
        ),
        (
            "target dynamic angle of 95°",
            vec!["heeling", "-"],
            r#"{"heeling":{"target_dynamic_angle_deg":95}}"#.into(),
            "target_dynamic_angle_deg",
        ),
        (
            "target beyond the vanishing angle",
            vec!["heeling", "-"],
            r#"{"heeling":{"target_dynamic_angle_deg":85}}"#.into(),
            "vanishing angle",
        ),
        (
            "zero pulse length",
            vec!["simulate", "-"],
            r#"{"heeling":{"shape":"pulse","pulse_roll_periods":0}}"#.into(),
            "pulse_roll_periods",
        ),
        (
            "unknown moment shape",
            vec!["simulate", "-"],
            r#"{"heeling":{"shape":"ramp"}}"#.into(),
            "unknown variant",
        ),
        (
            "zero duration",
            vec!["simulate", "-"],
            r#"{"duration_s":0}"#.into(),
            "duration_s",
        ),
        (
            "absurd duration",
            vec!["simulate", "-"],
            r#"{"duration_s":1e9}"#.into(),
            "duration_s",
        ),
        (
            "zero tolerance",
            vec!["simulate", "-"],
            r#"{"solver":{"rtol":0}}"#.into(),
            "solver.rtol",
        ),
        (
            "unknown hydrodynamics path",
            vec!["simulate", "-"],
            format!(r#"{{"hydrodynamics":"/no/such/results",{w}}}"#),
            "not found",
        ),
        (
            "malformed WAMIT .1",
            vec!["simulate", "-"],
            format!(
                r#"{{"hydrodynamics":{},{w}}}"#,
                serde_json::to_string(&wamit).unwrap()
            ),
            "line 1",
        ),
        (
            "empty hydrodynamics",
            vec!["simulate", "-"],
            r#"{"hydrodynamics":""}"#.into(),
            "hydrodynamics",
        ),
        (
            "gm-wave without a wave",
            vec!["gm-wave", "-"],
            "{}".into(),
            "needs a wave",
        ),
        (
            "sweep range outside [0, 1]",
            vec!["sweep", "-", "--crest", "0:2:0.1"],
            "{}".into(),
            "crest.to",
        ),
        (
            "sweep range not FROM:TO:STEP",
            vec!["sweep", "-", "--crest", "a:b"],
            "{}".into(),
            "FROM:TO:STEP",
        ),
        (
            "GZ step zero",
            vec!["gz", "-", "--heel-step", "0"],
            "{}".into(),
            "heel_step_deg",
        ),
        (
            "GZ range above 180°",
            vec!["gz", "-", "--heel-max", "270"],
            "{}".into(),
            "heel_max_deg",
        ),
        (
            "coefficients with hydrodynamics none",
            vec!["coefficients", "-"],
            r#"{"hydrodynamics":"none"}"#.into(),
            "has no coefficients",
        ),
        (
            "decay record with a non-number",
            vec!["decay-fit", &csv_bad],
            String::new(),
            "error: decay record /",
        ),
        (
            "scenario file missing",
            vec!["simulate", "/no/such/scenario.json"],
            String::new(),
            "cannot read",
        ),
        // Issue 18, cause 5: no size cap on files read.
        (
            "hull file size cap (/dev/zero)",
            vec!["hydrostatics", "-"],
            hull(&zero_stl, ""),
            "larger than the cap of 256000000 bytes",
        ),
        (
            "scenario size cap (/dev/zero)",
            vec!["hydrostatics", &zero_json],
            String::new(),
            "larger than the cap",
        ),
        (
            "decay CSV size cap (/dev/zero)",
            vec!["decay-fit", &zero_csv],
            String::new(),
            "larger than the cap of 12865536 bytes",
        ),
        (
            "WAMIT size cap (/dev/zero)",
            vec!["simulate", "-"],
            format!(
                r#"{{"hydrodynamics":{},{w}}}"#,
                serde_json::to_string(&zero_wamit).unwrap()
            ),
            "zero.1: it is larger than the cap",
        ),
        // Cause 3: inputs never range-checked (hull file, WAMIT).
        (
            "hull file with negative alpha",
            vec!["simulate", "-"],
            hull(&neg_alpha, ""),
            "particulars.alpha_per_s = -0.1",
        ),
        (
            "hull file with kyy 0",
            vec!["simulate", "-"],
            hull(&zero_kyy, ""),
            "particulars.kyy_m = 0",
        ),
        (
            "hull file with density -1",
            vec!["hydrostatics", "-"],
            hull(&neg_density, ""),
            "particulars.density_kg_m3 = -1",
        ),
        (
            "WAMIT negative damping",
            vec!["simulate", "-"],
            format!(
                r#"{{"hydrodynamics":{},{w}}}"#,
                serde_json::to_string(&neg_damping).unwrap()
            ),
            "is negative",
        ),
        (
            "WAMIT A33 = 1e300",
            vec!["simulate", "-"],
            format!(
                r#"{{"hydrodynamics":{},{w}}}"#,
                serde_json::to_string(&huge_a33).unwrap()
            ),
            "added mass 1e300 is beyond",
        ),
        (
            "WAMIT A33 beyond the body's size",
            vec!["simulate", "-"],
            format!(
                r#"{{"hydrodynamics":{},{w}}}"#,
                serde_json::to_string(&big_a33).unwrap()
            ),
            "for a body",
        ),
        (
            "WAMIT missing mode",
            vec!["simulate", "-"],
            format!(
                r#"{{"hydrodynamics":{},{w}}}"#,
                serde_json::to_string(&missing_mode).unwrap()
            ),
            "no line for mode (5, 5)",
        ),
        (
            "WAMIT conflicting duplicate lines",
            vec!["simulate", "-"],
            format!(
                r#"{{"hydrodynamics":{},{w}}}"#,
                serde_json::to_string(&conflicting).unwrap()
            ),
            "conflicting duplicate lines",
        ),
        (
            "WAMIT .1 with a total .3 only (README and code agree)",
            vec!["simulate", "-"],
            format!(
                r#"{{"hydrodynamics":{},{w}}}"#,
                serde_json::to_string(&total_only).unwrap()
            ),
            "only .3 was found",
        ),
        // Cause 4: objects given as arrays (hull file).
        (
            "hull file particulars as an array",
            vec!["hydrostatics", "-"],
            hull(&array_particulars, ""),
            "not a list",
        ),
        // Cause 6: NaN in the sections CSV panicked make-hulls.
        (
            "sections CSV with NaN",
            vec![
                "make-hulls",
                "--data",
                &sections_dir,
                "--out",
                "/nonexistent",
            ],
            String::new(),
            "line 3: x_fromAP `NaN` is not a finite number",
        ),
        // Cause 7: meshes that are closed but wrong.
        (
            "two intersecting boxes",
            vec!["hydrostatics", "-"],
            hull(&boxes, r#","loading":{"kg_m":5}"#),
            "crosses itself",
        ),
        (
            "self-intersecting surface",
            vec!["hydrostatics", "-"],
            hull(&folded, r#","loading":{"kg_m":5}"#),
            "crosses itself",
        ),
        (
            "self-crossing section",
            vec!["hydrostatics", "-"],
            hull(&crossing_section, ""),
            "crosses itself",
        ),
        (
            "hull file keel far from the baseline",
            vec!["hydrostatics", "-"],
            hull(&high_keel, ""),
            "keel at midships",
        ),
        // Cause 8: messages that echo raw input.
        (
            "hull name with ANSI escapes and a newline",
            vec!["hydrostatics", "-"],
            format!(r#"{{"hull":{evil_name}}}"#),
            "cannot read",
        ),
        (
            "10 MB hull name (shortened in the message)",
            vec!["hydrostatics", "-"],
            long_name,
            "cannot read nnnn",
        ),
        (
            "10 MB scenario (the scenario cap)",
            vec!["hydrostatics", &huge_scenario],
            String::new(),
            "larger than the cap of 1048576 bytes",
        ),
        // Issue 18, the scenario level: structs only as objects, numbers short, names clean.
        (
            "loading given as an array",
            vec!["heeling", "-"],
            r#"{"loading":[7.555]}"#.into(),
            "`loading` must be an object",
        ),
        (
            "whole scenario as an array",
            vec!["heeling", "-"],
            "[7.555]".into(),
            "must be a JSON object",
        ),
        (
            "wave given as an array",
            vec!["simulate", "-"],
            r#"{"wave":[0.6,2]}"#.into(),
            "`wave` must be an object",
        ),
        (
            "unknown field whose name holds ANSI escapes",
            vec!["simulate", "-"],
            "{\"x\\u001b[31m\\ny\":1}".into(),
            "unknown field",
        ),
        (
            "speed 1e300 (no 301 digits)",
            vec!["simulate", "-"],
            r#"{"speed_m_s":1e300}"#.into(),
            "`speed_m_s` = 1e300:",
        ),
        (
            "phase at G 1e308",
            vec!["simulate", "-"],
            r#"{"heeling":{"phase_at_g_deg":1e308}}"#.into(),
            "`heeling.phase_at_g_deg` = 1e308:",
        ),
        (
            "steepness giving a 493 m wave",
            vec!["simulate", "-"],
            r#"{"wave":{"omega_rad_s":0.1115,"steepness":0.1}}"#.into(),
            "above the 100 m that wave.height_m allows",
        ),
        // Messages that named the wrong thing.
        (
            "wave frequency 0.01 at zero speed (not the speed)",
            vec!["simulate", "-"],
            r#"{"wave":{"omega_rad_s":0.01,"height_m":1}}"#.into(),
            "`wave.omega_rad_s` = 0.01: gives an encounter frequency",
        ),
        (
            "a 1 kg ship",
            vec!["hydrostatics", "-"],
            r#"{"loading":{"displacement_t":0.001}}"#.into(),
            "too light",
        ),
        (
            "a nearly sunk ship",
            vec!["hydrostatics", "-"],
            r#"{"loading":{"displacement_t":21200}}"#.into(),
            "nearly sunk",
        ),
        // Cause 1: unbounded work, refused up front.
        (
            "sweep with a crest step of 1e-9",
            vec!["sweep", "-", "--crest", "0:1:1e-9", "--first-swing"],
            "{}".into(),
            "more than 10000",
        ),
        (
            "kxx 0.001 (a 1.4 ms roll period)",
            vec!["simulate", "-"],
            r#"{"loading":{"kxx_m":0.001}}"#.into(),
            "too much work: simulate",
        ),
        (
            "sweep of 7200 s at rtol 1e-12",
            vec!["sweep", "-"],
            r#"{"duration_s":7200,"solver":{"rtol":1e-12},"wave":{"omega_rad_s":0.6283}}"#.into(),
            "too much work: sweep",
        ),
        (
            "coefficients at 1941 frequencies",
            vec!["coefficients", "-", "--omega", "0.3:10:0.005"],
            "{}".into(),
            "too much work: coefficients",
        ),
        (
            "time-domain RAO at 1941 frequencies",
            vec!["rao", "-", "--omega", "0.3:10:0.005", "--time-domain"],
            "{}".into(),
            "too much work: rao",
        ),
        (
            "work limit not positive",
            vec!["hydrostatics", "-", "--work-limit=0"],
            "{}".into(),
            "--work-limit",
        ),
        // Cause 2: a diverged run reported as a capsize.
        (
            "following sea at 15.09 m/s (diverges in the start-up)",
            vec!["simulate", "-"],
            following(15.09),
            "the run diverged: at t = ",
        ),
        (
            "following sea at 14 m/s (heave runs away)",
            vec!["sweep", "-", "--first-swing"],
            following(14.0),
            "the run diverged",
        ),
        // Cause 6: NaN standard errors of a decay fit.
        (
            "decay record of amplitude 1e-300 deg",
            vec!["decay-fit", &tiny_decay],
            String::new(),
            "roll range",
        ),
        (
            "unknown wave pressure",
            vec!["gm-wave", "-", "--pressure", "smith"],
            format!("{{{w}}}"),
            "--pressure",
        ),
        // Issue 28, cause 4: messages name what the user gave, in the user's words.
        (
            "hull_spec displacement more than L × B × T holds (CB 975.6)",
            vec!["hydrostatics", "-"],
            dims(r#""displacement_t":5000000"#),
            "scenario field `hull_spec.displacement_t` = 5000000: is more than the box",
        ),
        (
            "hull_spec displacement of a CP above 1 (said of the displacement)",
            vec!["hydrostatics", "-"],
            dims(r#""displacement_t":4800,"midship_coefficient":0.9"#),
            "scenario field `hull_spec.displacement_t` = 4800: the displacement gives CB",
        ),
        (
            "draught of 1e-300 m (names the draught too)",
            vec!["hydrostatics", "-"],
            r#"{"loading":{"draft_m":1e-300}}"#.into(),
            "scenario field `loading.draft_m` = 1e-300: gives a displacement of 127.04 t, which is too light",
        ),
        (
            "component count -1 (no Rust type)",
            vec!["hydrostatics", "-"],
            r#"{"sea_state":{"hs_m":2,"tp_s":8,"component_count":-1}}"#.into(),
            "expected a whole number from 0 to 4294967295",
        ),
        (
            "sea seed 1.5 (no Rust type)",
            vec!["hydrostatics", "-"],
            r#"{"sea_state":{"hs_m":2,"tp_s":8,"seed":1.5}}"#.into(),
            "expected a whole number (0 or more)",
        ),
        (
            "gust under a windage of 1e6 m² (said of the windage, not the loading)",
            vec!["heeling", "-"],
            r#"{"heeling":{"cause":{"kind":"wind"},"shape":"gust"},"criteria":{"windage_area_m2":1000000,"windage_height_m":10}}"#.into(),
            "scenario field `criteria.windage_area_m2` = 1000000: gives a steady wind lever",
        ),
        (
            "hull path to an unrelated text file (its lines not echoed)",
            vec!["hydrostatics", "-"],
            hull(&unrelated, ""),
            "found text that is not numbers: this is not a WAMIT GDF file",
        ),
        (
            "decay-fit of an unrelated text file (its lines not echoed)",
            vec!["decay-fit", &unrelated_csv],
            String::new(),
            "line 2, the first after the header: it is text",
        ),
        // Issue 28, cause 5: a decay fit of a record that is not a decay.
        (
            "decay record that grows",
            vec!["decay-fit", &growing_decay],
            String::new(),
            "this roll grows",
        ),
        (
            "decay record that is a square wave",
            vec!["decay-fit", &square_decay],
            String::new(),
            "this is not a free decay",
        ),
        (
            "coordinates of 1e150 (no 150-digit numbers)",
            vec!["hydrostatics", "-"],
            hull(&huge_coordinate, ""),
            "diagonal 1.73205e150 m",
        ),
    ];
    let mut table = String::from("| # | bad input | command | message |\n|---|---|---|---|\n");
    // Every case is run and every failure listed (not only the first).
    let mut failures = Vec::new();
    for (i, (name, args, stdin, needle)) in cases.iter().enumerate() {
        let args: Vec<String> = args.iter().map(|s| s.to_string()).collect();
        let (code, out, err) = run(&args, stdin);
        let line = err.trim_end();
        let problems = [
            (code == 0, "exit 0".to_string()),
            (
                !out.is_empty(),
                format!("stdout {}", out.chars().take(200).collect::<String>()),
            ),
            (
                line.lines().count() != 1,
                format!(
                    "not one line: {}",
                    err.chars().take(300).collect::<String>()
                ),
            ),
            (err.contains("panicked"), format!("panic: {err}")),
            (
                !line.contains(needle),
                format!(
                    "`{}` lacks `{needle}`",
                    line.chars().take(300).collect::<String>()
                ),
            ),
            (
                line.chars().any(|c| c.is_control()),
                format!(
                    "control characters in {:?}",
                    line.chars().take(300).collect::<String>()
                ),
            ),
            (
                line.len() >= 1000,
                format!("{} bytes of message", line.len()),
            ),
        ];
        for (bad, what) in problems {
            if bad {
                failures.push(format!("{name}: {what}"));
            }
        }
        table += &format!(
            "| {} | {name} | `heelwave {}` | {} |\n",
            i + 1,
            args[0],
            line.replace('|', "\\|")
        );
    }
    assert!(
        failures.is_empty(),
        "{} failures:\n{}",
        failures.len(),
        failures.join("\n")
    );
    let path = concat!(env!("CARGO_TARGET_TMPDIR"), "/bad_inputs.md");
    let _ = std::fs::write(path, &table);
    assert!(cases.len() >= 90);
}

#[test]
fn byte_order_mark_at_the_start_of_a_scenario_is_accepted() {
    // A UTF-8 BOM gave "expected value at line 1 column 1".
    let (code, out, err) = run(
        &["hydrostatics".to_string(), "-".to_string()],
        "\u{feff}{\"hull\":\"box_barge\"}",
    );
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("displacement_t"));
    let p = tmp("bom.json", "\u{feff}{}".as_bytes());
    let (code, _, err) = run(&["hydrostatics".to_string(), p], "");
    assert_eq!(code, 0, "{err}");
}

/// Issue 28, cause 4 on the command line and cause 5 in the criteria: a value clap cannot
/// read is said in one line naming the option and what it may be (it was clap's three lines
/// with Rust's `invalid digit found in string`, and a negative number was "unexpected
/// argument '-5'"); a ship too light for any equilibrium is refused naming the field the
/// user gave (it was the equilibrium's failure naming both fields); a δGM1/GM row left null
/// by a GM that is not positive says why; serde's Rust words (`expected struct
/// HeelingCause`, a bare `expected value` for a name given as a number) said as what to
/// write; a sea past breaking refused before the hull is read; a decay file's errors said of
/// the file, not of a "scenario field".
#[test]
fn command_line_values_light_ships_and_null_rows_are_said() {
    let s = |x: &str| x.to_string();
    let cases: Vec<(Vec<String>, &str, &str, &str)> = vec![
        (
            vec![s("probability"), s("--onsets"), s("-1"), s("-")],
            "",
            "option `--onsets` = \"-1\": must be a whole number of onsets, 1 or more",
            "invalid digit",
        ),
        (
            vec![s("roll-stats"), s("--seeds"), s("1.5"), s("-")],
            "",
            "option `--seeds` = \"1.5\": must be a whole number of seeds, 1 or more",
            "invalid digit",
        ),
        (
            vec![s("probability"), s("--threshold"), s("abc"), s("-")],
            "",
            "option `--threshold` = \"abc\": must be a number",
            "float literal",
        ),
        (
            vec![s("probability"), s("--record"), s("-5"), s("-")],
            "",
            "option `--record (record_s)` = -5: must be between 10 and 36000 s",
            "unexpected argument",
        ),
        (
            vec![s("gz"), s("--bogus"), s("-")],
            "",
            "unexpected argument '--bogus' found (heelwave --help lists",
            "Usage:",
        ),
        (
            vec![s("hydrostatics"), s("-")],
            r#"{"heeling":{"cause":5}}"#,
            "invalid type: integer `5`, expected an object with named fields",
            "struct",
        ),
        (
            vec![s("hydrostatics"), s("-")],
            r#"{"mesh":5}"#,
            "`mesh` must be one of its names, as text in quotes, not `5`",
            "expected value",
        ),
        (
            vec![s("hydrostatics"), s("-")],
            r#"{"loading":5}"#,
            "expected `loading` as an object with named fields",
            "not a list",
        ),
        (
            // A sea past breaking is refused before the hull is read (or meshed).
            vec![s("simulate"), s("-")],
            r#"{"hull":"/no/such/hull.stl","sea_state":{"hs_m":30,"tp_s":1}}"#,
            "scenario field `sea_state.hs_m` = 30",
            "hull.stl",
        ),
        (
            vec![s("decay-fit"), tmp("text.csv", b"name,shell\nroot,/bin/sh\n")],
            "",
            "error: decay record /",
            "scenario field",
        ),
        (
            vec![s("decay-fit"), s("-")],
            "t,roll\n0,1\n1,1\n2,1\n",
            "error: decay record on standard input: ",
            "scenario field",
        ),
        (
            vec![s("hydrostatics"), s("-")],
            r#"{"loading":{"displacement_t":100}}"#,
            "scenario field `loading.displacement_t` = 100: is too light for DTMB 5415 to float on its mesh",
            "loading.draft_m",
        ),
    ];
    let mut failures = Vec::new();
    for (args, stdin, needle, never) in &cases {
        let (code, out, err) = run(args, stdin);
        let line = err.trim_end();
        if code == 0
            || !out.is_empty()
            || line.lines().count() != 1
            || !line.contains(needle)
            || line.contains(never)
        {
            failures.push(format!(
                "{}: exit {code}, stderr `{line}`: lacks `{needle}` or has `{never}`",
                args.join(" ")
            ));
        }
    }
    // GM = −2.5 m: both δGM1/GM rows are null, fail, and say why.
    let (code, out, err) = run(&[s("criteria"), s("-")], r#"{"loading":{"kg_m":12}}"#);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let rows: Vec<&serde_json::Value> = v["rows"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|r| r["quantity"].as_str().unwrap_or("").starts_with("δGM1/GM"))
        .collect();
    if rows.len() != 2
        || !rows.iter().all(|r| {
            r["value"].is_null()
                && r["pass"] == false
                && r["note"]
                    .as_str()
                    .unwrap_or("")
                    .starts_with("value null: GM = -2.50475 m is not positive")
        })
    {
        failures.push(format!("δGM1/GM rows at GM < 0: {rows:?}"));
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// Issue 28: fields checked against each other, not one by one. Each case was accepted
/// before (and diverged later or gave a number for an impossible ship); each now exits
/// non-zero at once with one line naming the user's field.
#[test]
fn fields_are_checked_against_each_other() {
    let cases: Vec<(&str, &str, &str)> = vec![
        (
            "Hs 30 m at Tp 1 s",
            r#"{"sea_state":{"hs_m":30,"tp_s":1}}"#,
            "`sea_state.hs_m`",
        ),
        (
            "Hs 30 m at Tp 10 s",
            r#"{"sea_state":{"hs_m":30,"tp_s":10}}"#,
            "breaking limit 1/7",
        ),
        (
            "a 50 m component at 10 rad/s",
            r#"{"sea_state":{"spectrum":"components","components":[{"amplitude_m":50,"omega_rad_s":10}]}}"#,
            "`sea_state.components[0].amplitude_m`",
        ),
        (
            "a band of 9.9–10 rad/s carrying Hs 4 m",
            r#"{"sea_state":{"hs_m":4,"tp_s":10,"omega_min_rad_s":9.9,"omega_max_rad_s":10}}"#,
            "omega_min_rad_s",
        ),
        (
            "a weight shifted heavier than the ship",
            r#"{"heeling":{"cause":{"kind":"weight_shift","weight_t":1e6,"transverse_m":5}}}"#,
            "`heeling.cause.weight_t`",
        ),
        (
            "a weight shifted farther than the breadth",
            r#"{"heeling":{"cause":{"kind":"weight_shift","weight_t":10,"transverse_m":500}}}"#,
            "`heeling.cause.transverse_m`",
        ),
        (
            "50 000 t of passengers",
            r#"{"heeling":{"cause":{"kind":"crowding"}},"criteria":{"crowding_persons":666667,"crowding_shift_m":5}}"#,
            "`criteria.crowding_persons`",
        ),
        (
            "a crane head 100 m below the keel",
            r#"{"heeling":{"cause":{"kind":"crane_lift","weight_t":10,"load_kg_m":5,"load_y_m":0,"boom_head_height_m":-100,"outreach_m":10}}}"#,
            "`heeling.cause.boom_head_height_m`",
        ),
    ];
    let mut failures = Vec::new();
    for (name, scenario, needle) in &cases {
        let (code, out, err) = run(&["heeling".to_string(), "-".to_string()], scenario);
        let line = err.trim_end();
        if code == 0 || !out.is_empty() || line.lines().count() != 1 || !line.contains(needle) {
            failures.push(format!(
                "{name}: exit {code}, stderr `{line}`, lacks `{needle}`?"
            ));
        }
    }
    // Spectrum fields beside explicit components are named in the notes, not ignored.
    let (code, out, err) = run(
        &["hydrostatics".to_string(), "-".to_string()],
        r#"{"sea_state":{"spectrum":"components","hs_m":6,"components":[{"amplitude_m":1,"omega_rad_s":0.5}]}}"#,
    );
    if code != 0 || !out.contains("sea_state.hs_m not used") {
        failures.push(format!(
            "hs_m beside components: exit {code}, {err}, notes lack it"
        ));
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// Issue 28, cause 3: no batch input may hang the batch, abort it or lose the lines after a
/// bad one; an input that cannot be read exits non-zero. Each case failed before the reader
/// thread and the limits (a directory exited 0; `/dev/zero` read for a minute printing
/// nothing; `--threads 100000` printed nothing for a minute; a path 20 000 fields deep
/// overflowed the stack; a 2 MB line was refused at 1 MiB).
#[test]
fn batch_inputs_cannot_hang_abort_or_lose_lines() {
    let s = |x: &str| x.to_string();
    let good = r#"{"id":"ok","command":"hydrostatics","scenario":{"hull":"box_barge"}}"#;
    let lines = |out: &str| -> Vec<serde_json::Value> {
        out.lines()
            .map(|l| serde_json::from_str(l).unwrap_or_else(|e| panic!("{e}: {l}")))
            .collect()
    };
    let mut failures = Vec::new();
    let mut check = |name: &str, bad: bool, what: String| {
        if bad {
            failures.push(format!("{name}: {what}"));
        }
    };

    // A folder, by path and on standard input: a non-zero exit naming it.
    let dir = std::env::temp_dir().to_string_lossy().into_owned();
    let (code, out, err) = run_within(&[s("batch"), dir.clone()], b"", 30);
    check(
        "a folder",
        code == 0 || !out.is_empty() || !err.contains("it is a folder") || err.contains("panicked"),
        format!("exit {code}, stdout {out:?}, stderr {err:?}"),
    );

    // /dev/zero: one error line naming the limit at once, then a stop with a clear error.
    let (code, out, err) = run_within(&[s("batch"), s("/dev/zero")], b"", 30);
    check(
        "/dev/zero",
        code == 0
            || !out.contains("longer than the limit of 16777216 bytes")
            || !err.contains("not JSON Lines"),
        format!(
            "exit {code}, stdout {:?}, stderr {err:?}",
            out.chars().take(300).collect::<String>()
        ),
    );

    // Threads beyond the maximum: refused at once, naming the option.
    for n in ["100000", "18446744073709551615"] {
        let (code, out, err) = run_within(&[s("batch"), s("--threads"), s(n)], good.as_bytes(), 30);
        check(
            &format!("--threads {n}"),
            code == 0
                || !out.is_empty()
                || !err.contains("option `--threads`")
                || !err.contains("at most 256"),
            format!("exit {code}, stderr {err:?}"),
        );
    }

    // A grid path 20 000 fields deep: an error line for it, and the next line still runs.
    let deep = format!(
        r#"{{"id":"deep","command":"hydrostatics","grid":[{{"field":"scenario{}","values":[1]}}]}}"#,
        ".a".repeat(20_000)
    );
    let (code, out, err) = run_within(&[s("batch")], format!("{deep}\n{good}\n").as_bytes(), 60);
    let got = lines(&out);
    check(
        "a grid path 20 000 fields deep",
        code != 0
            || got.len() != 2
            || got[0]["ok"] != false
            || !got[0]["error"]
                .as_str()
                .unwrap_or("")
                .contains("20001 fields deep: at most 32")
            || got[1]["ok"] != true,
        format!("exit {code}, stdout {out:?}, stderr {err:?}"),
    );

    // A valid line of 2 MB (white space inside the object) runs: the limit is 16 MiB.
    let big = format!(
        r#"{{"id":"big",{}"command":"hydrostatics","scenario":{{"hull":"box_barge"}}}}"#,
        " ".repeat(2_000_000)
    );
    let (code, out, err) = run_within(&[s("batch")], format!("{big}\n{good}\n").as_bytes(), 60);
    let got = lines(&out);
    check(
        "a valid 2 MB line",
        code != 0 || got.len() != 2 || got[0]["ok"] != true || got[1]["ok"] != true,
        format!(
            "exit {code}, stdout {:?}, stderr {err:?}",
            out.chars().take(300).collect::<String>()
        ),
    );

    // A line over the limit: its error line, and the batch goes on with the next one.
    let huge = format!(r#"{{"id":"huge","pad":"{}"}}"#, "x".repeat(17 << 20));
    let (code, out, err) = run_within(&[s("batch")], format!("{huge}\n{good}\n").as_bytes(), 60);
    let got = lines(&out);
    check(
        "a 17 MiB line",
        code != 0
            || got.len() != 2
            || !got[0]["error"]
                .as_str()
                .unwrap_or("")
                .contains("longer than the limit")
            || got[1]["ok"] != true,
        format!(
            "exit {code}, stdout {:?}, stderr {err:?}",
            out.chars().take(300).collect::<String>()
        ),
    );
    assert!(
        failures.is_empty(),
        "{} failures:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

/// Issue 28, causes 4 and 5 where the command succeeds: a batch option of the wrong type is
/// named with its field and said without a Rust type; a lever of 1e-320 m is printed in its
/// shortest round-trip form (it was a 330-digit decimal in `moment_cause`).
#[test]
fn batch_options_and_tiny_numbers_are_said_in_the_users_terms() {
    let s = |x: &str| x.to_string();
    let (code, out, err) = run(
        &[s("batch")],
        "{\"id\":1,\"command\":\"probability\",\"options\":{\"onsets\":-1}}\n{\"id\":2,\"command\":\"probability\",\"options\":{\"seeds\":1.5}}\n",
    );
    assert_eq!(code, 0, "{err}");
    let lines: Vec<serde_json::Value> = out
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    let e1 = lines[0]["error"].as_str().unwrap();
    assert!(e1.starts_with("option `options (onsets)` = -1:"), "{e1}");
    assert!(
        e1.contains("must be a whole number of onsets, 1 or more") && !e1.contains("usize"),
        "{e1}"
    );
    let e2 = lines[1]["error"].as_str().unwrap();
    assert!(e2.starts_with("option `options (seeds)` = 1.5:"), "{e2}");
    assert!(!e2.contains("usize") && !e2.contains("u64"), "{e2}");

    let (code, out, err) = run(&[s("heeling"), s("-")], r#"{"heeling":{"lever_m":1e-320}}"#);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["moment_cause"], "constant lever 1e-320 m as given");
    // Its angles are the small-angle limits l/GM and 2 l/GM (they were 8e-32° and null);
    // numbers this small are subnormal, with about 5 significant digits.
    let gm = v["gm_m"].as_f64().unwrap();
    let (s_deg, d_deg) = (
        v["static_angle_deg"].as_f64().unwrap(),
        v["dynamic_angle_deg"].as_f64().unwrap(),
    );
    assert!(
        (s_deg / (1e-320 / gm).to_degrees() - 1.0).abs() < 1e-3,
        "{s_deg}"
    );
    assert!((d_deg / s_deg - 2.0).abs() < 1e-3, "{d_deg}");
    assert!(v.get("notes").is_none(), "{out}");

    // A lever no GZ reaches: its null angles are said, with why (they were null alone).
    let (code, out, err) = run(&[s("heeling"), s("-")], r#"{"heeling":{"lever_m":5}}"#);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert!(
        v["static_angle_deg"].is_null() && v["dynamic_angle_deg"].is_null(),
        "{out}"
    );
    let notes = v["notes"].to_string();
    assert!(
        notes.contains("static_angle_deg is null: GZ (at most"),
        "{notes}"
    );
    assert!(notes.contains("dynamic_angle_deg is null"), "{notes}");
    assert!(out.lines().all(|l| l.len() < 200), "a long line in {out}");
}
