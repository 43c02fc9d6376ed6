//! The repository stands alone and its documents hold: (a) the scenario-field table of
//! `docs/interface.md` lists exactly the fields of the scenario schema in the code, with the
//! code's defaults, and every value outside a documented range is refused naming the field;
//! (b) no tracked file reads or cites the private shelf outside the repository; (c) every
//! relative link in every tracked Markdown file resolves to a tracked file, and a link to a
//! heading of a Markdown file names a heading that exists (GitHub's anchor slugs).
//! Native only: it reads the working tree and runs `git`.
#![cfg(not(target_arch = "wasm32"))]

use heelwave::hull::MeshDensity;
use heelwave::scenario::{
    CauseKind, CriteriaSpec, Damping, HeelingCause, HeelingSpec, HullForm, HullSpec, Loading,
    MomentShape, Scenario, Solver, Water, Wave,
};
use heelwave::sea_state::{Component, SeaState, SpectrumName};
use serde_json::Value;
use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

// ---------------------------------------------------------------------------------------
// Files of the repository

/// Directories never part of the repository when there is no git to ask.
const SKIP_DIRS: [&str; 4] = ["target", ".git", "node_modules", "www/pkg"];

/// The repository's files, relative to the root with `/` separators: what git tracks plus
/// new files it does not ignore (so a file is checked before its first commit); without git,
/// the tree less build output and dependencies.
fn repository_files() -> BTreeSet<String> {
    let out = std::process::Command::new("git")
        .args([
            "ls-files",
            "-z",
            "--cached",
            "--others",
            "--exclude-standard",
        ])
        .current_dir(ROOT)
        .output();
    if let Ok(out) = out {
        if out.status.success() {
            return String::from_utf8_lossy(&out.stdout)
                .split('\0')
                .filter(|p| !p.is_empty() && Path::new(ROOT).join(p).is_file())
                .map(str::to_string)
                .collect();
        }
    }
    let mut files = BTreeSet::new();
    walk(Path::new(ROOT), "", &mut files);
    files
}

fn walk(dir: &Path, rel: &str, files: &mut BTreeSet<String>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for e in entries.flatten() {
        let name = e.file_name().to_string_lossy().to_string();
        let path = if rel.is_empty() {
            name.clone()
        } else {
            format!("{rel}/{name}")
        };
        let Ok(kind) = e.file_type() else { continue };
        if kind.is_dir() {
            if !SKIP_DIRS.contains(&path.as_str()) && !SKIP_DIRS.contains(&name.as_str()) {
                walk(&e.path(), &path, files);
            }
        } else if kind.is_file() {
            files.insert(path);
        }
    }
}

fn read_text(rel: &str) -> String {
    std::fs::read_to_string(Path::new(ROOT).join(rel)).unwrap_or_else(|e| panic!("{rel}: {e}"))
}

// ---------------------------------------------------------------------------------------
// (b) nothing outside the repository

#[test]
fn no_file_reads_or_cites_the_private_shelf() {
    // Built from pieces so that this file does not contain what it looks for.
    let needles: Vec<String> = vec![
        ["..", "/shared"].concat(),
        ["/work", "/shared"].concat(),
        ["shared", "/data"].concat(),
    ];
    let files = repository_files();
    assert!(
        files.contains("Cargo.toml") && files.contains("docs/interface.md"),
        "the file list misses Cargo.toml or docs/interface.md: {} files",
        files.len()
    );
    let mut hits = Vec::new();
    for rel in &files {
        let Ok(bytes) = std::fs::read(Path::new(ROOT).join(rel)) else {
            continue;
        };
        for needle in &needles {
            let n = needle.as_bytes();
            let mut line = 1;
            let mut start = 0;
            for (i, w) in bytes.windows(n.len()).enumerate() {
                if w == n {
                    line += bytes[start..i].iter().filter(|&&b| b == b'\n').count();
                    start = i;
                    hits.push(format!("{rel}:{line}: `{needle}`"));
                }
            }
        }
    }
    assert!(
        hits.is_empty(),
        "files that read or cite what is not in the repository (copy the data in, with its \
         licence and provenance, and cite the copy):\n  {}",
        hits.join("\n  ")
    );
}

#[test]
fn the_hull_source_data_is_in_the_repository() {
    let files = repository_files();
    for f in [
        "hulls/source/dtmb5415/dtmb5415_sections_L142.0.csv",
        "hulls/source/dtmb5415/dtmb5415_iges_fullscale_L142.0.stl",
        "hulls/source/dtmb5415/LICENSE_WaveBEMapp_MIT.txt",
        "hulls/source/dtmb5415/README.md",
    ] {
        assert!(files.contains(f), "{f} is not in the repository");
    }
}

// ---------------------------------------------------------------------------------------
// (c) links

/// GitHub's anchor of a heading: the text as rendered (code spans, emphasis and link
/// syntax reduced to their text), lower case, everything but letters, digits, `_`, `-` and
/// spaces dropped, spaces turned into `-`.
fn slug(heading: &str) -> String {
    let text = strip_links(heading);
    text.chars()
        .flat_map(char::to_lowercase)
        .filter(|c| c.is_alphanumeric() || *c == '_' || *c == '-' || *c == ' ')
        .map(|c| if c == ' ' { '-' } else { c })
        .collect()
}

/// `[text](url)` → `text`.
fn strip_links(s: &str) -> String {
    let mut out = String::new();
    let mut rest = s;
    while let Some(i) = rest.find('[') {
        out.push_str(&rest[..i]);
        let after = &rest[i + 1..];
        match after.find("](") {
            Some(j) if !after[..j].contains('[') => {
                let close = after[j + 2..].find(')').map(|k| j + 2 + k);
                match close {
                    Some(k) => {
                        out.push_str(&after[..j]);
                        rest = &after[k + 1..];
                    }
                    None => {
                        out.push('[');
                        rest = after;
                    }
                }
            }
            _ => {
                out.push('[');
                rest = after;
            }
        }
    }
    out.push_str(rest);
    out
}

/// The lines of a Markdown text that are prose (not inside fenced or indented code blocks),
/// with their line numbers and the code spans removed.
fn prose_lines(text: &str) -> Vec<(usize, String)> {
    let mut out = Vec::new();
    let mut fence: Option<&str> = None;
    let mut prev_blank_or_code = true;
    for (i, line) in text.lines().enumerate() {
        let t = line.trim_start();
        if let Some(f) = fence {
            if t.starts_with(f) {
                fence = None;
            }
            prev_blank_or_code = true;
            continue;
        }
        if t.starts_with("```") || t.starts_with("~~~") {
            fence = Some(&t[..3]);
            continue;
        }
        let indented = line.starts_with("    ") || line.starts_with('\t');
        if indented && prev_blank_or_code && !t.is_empty() {
            // An indented code block (it starts after a blank line).
            continue;
        }
        prev_blank_or_code = t.is_empty();
        out.push((i + 1, remove_code_spans(line)));
    }
    out
}

fn remove_code_spans(line: &str) -> String {
    let mut out = String::new();
    let mut in_code = false;
    for c in line.chars() {
        if c == '`' {
            in_code = !in_code;
            continue;
        }
        if !in_code {
            out.push(c);
        }
    }
    out
}

/// The anchors of a Markdown file: its ATX headings (with GitHub's `-1`, `-2` for repeats)
/// and explicit `<a id>` / `<a name>` anchors.
fn anchors(text: &str) -> BTreeSet<String> {
    let mut seen: BTreeMap<String, usize> = BTreeMap::new();
    let mut out = BTreeSet::new();
    let mut fence = false;
    for line in text.lines() {
        let t = line.trim_start();
        if t.starts_with("```") || t.starts_with("~~~") {
            fence = !fence;
            continue;
        }
        if fence {
            continue;
        }
        let hashes = t.chars().take_while(|&c| c == '#').count();
        if (1..=6).contains(&hashes) && t[hashes..].starts_with(' ') {
            let h = t[hashes..].trim().trim_end_matches('#').trim();
            let base = slug(&h.replace('`', ""));
            let n = seen.entry(base.clone()).or_insert(0);
            out.insert(if *n == 0 {
                base.clone()
            } else {
                format!("{base}-{n}")
            });
            *n += 1;
        }
        for key in ["<a id=\"", "<a name=\""] {
            let mut rest = line;
            while let Some(i) = rest.find(key) {
                let after = &rest[i + key.len()..];
                if let Some(j) = after.find('"') {
                    out.insert(after[..j].to_string());
                }
                rest = after;
            }
        }
    }
    out
}

/// The link targets of a prose line: inline links and images `[..](target)`, reference
/// definitions `[..]: target`, and `href="…"` / `src="…"` attributes.
fn link_targets(line: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut rest = line;
    while let Some(i) = rest.find("](") {
        let after = &rest[i + 2..];
        let end = after.find(')').unwrap_or(after.len());
        let target = after[..end].trim();
        // `(url "title")`: the url is the first word.
        let target = target.split_whitespace().next().unwrap_or("");
        let target = target.trim_start_matches('<').trim_end_matches('>');
        if !target.is_empty() {
            out.push(target.to_string());
        }
        rest = &after[end.min(after.len())..];
    }
    let t = line.trim_start();
    if t.starts_with('[') {
        if let Some(i) = t.find("]:") {
            if let Some(target) = t[i + 2..].split_whitespace().next() {
                out.push(
                    target
                        .trim_start_matches('<')
                        .trim_end_matches('>')
                        .to_string(),
                );
            }
        }
    }
    for key in ["href=\"", "src=\""] {
        let mut rest = line;
        while let Some(i) = rest.find(key) {
            let after = &rest[i + key.len()..];
            if let Some(j) = after.find('"') {
                out.push(after[..j].to_string());
            }
            rest = after;
        }
    }
    out
}

/// Normalise `dir/../x/./y` to `x/y` (None when it climbs out of the repository).
fn normalise(path: &str) -> Option<String> {
    let mut parts: Vec<&str> = Vec::new();
    for p in path.split('/') {
        match p {
            "" | "." => {}
            ".." => {
                parts.pop()?;
            }
            p => parts.push(p),
        }
    }
    Some(parts.join("/"))
}

#[test]
fn every_relative_link_in_the_markdown_files_resolves() {
    let files = repository_files();
    let dirs: BTreeSet<String> = files
        .iter()
        .flat_map(|f| {
            let parts: Vec<&str> = f.split('/').collect();
            (1..parts.len())
                .map(|n| parts[..n].join("/"))
                .collect::<Vec<_>>()
        })
        .collect();
    let markdown: Vec<&String> = files.iter().filter(|f| f.ends_with(".md")).collect();
    assert!(
        markdown.iter().any(|f| f.as_str() == "README.md"),
        "README.md is not among the files"
    );
    let mut anchor_cache: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    let mut broken = Vec::new();
    let mut checked = 0;
    for md in &markdown {
        let text = read_text(md);
        let dir = md.rsplit_once('/').map(|(d, _)| d).unwrap_or("");
        for (line, prose) in prose_lines(&text) {
            for target in link_targets(&prose) {
                if target.contains("://")
                    || target.starts_with("mailto:")
                    || target.starts_with("data:")
                {
                    continue;
                }
                checked += 1;
                let (path, anchor) = match target.split_once('#') {
                    Some((p, a)) => (p, Some(a)),
                    None => (target.as_str(), None),
                };
                let path = path.replace("%20", " ");
                let resolved = if path.is_empty() {
                    Some(md.to_string())
                } else if let Some(abs) = path.strip_prefix('/') {
                    normalise(abs)
                } else {
                    normalise(&format!("{dir}/{path}"))
                };
                let Some(resolved) = resolved else {
                    broken.push(format!("{md}:{line}: `{target}` leaves the repository"));
                    continue;
                };
                let is_file = files.contains(&resolved);
                if !is_file && !dirs.contains(&resolved) {
                    broken.push(format!(
                        "{md}:{line}: `{target}`: {resolved} is not in the repository"
                    ));
                    continue;
                }
                if let Some(anchor) = anchor.filter(|a| !a.is_empty()) {
                    if is_file && resolved.ends_with(".md") {
                        let set = anchor_cache
                            .entry(resolved.clone())
                            .or_insert_with(|| anchors(&read_text(&resolved)));
                        if !set.contains(anchor) {
                            broken.push(format!(
                                "{md}:{line}: `{target}`: {resolved} has no heading #{anchor}"
                            ));
                        }
                    }
                }
            }
        }
    }
    assert!(
        checked > 10,
        "only {checked} relative links found: is the parser blind?"
    );
    assert!(
        broken.is_empty(),
        "broken links:\n  {}",
        broken.join("\n  ")
    );
}

#[test]
fn slugs_follow_github() {
    assert_eq!(slug("Dynamic angle"), "dynamic-angle");
    assert_eq!(
        slug("Corrections to the paper's model"),
        "corrections-to-the-papers-model"
    );
    assert_eq!(
        slug("GM and GZ, in a wave (quasi-static)"),
        "gm-and-gz-in-a-wave-quasi-static"
    );
    assert_eq!(slug("heeling.phase_at_g_deg"), "heelingphase_at_g_deg");
    assert_eq!(
        slug("See [the model](model.md) – now"),
        "see-the-model--now"
    );
    let a = anchors("# A\n## A\n```\n# not a heading\n```\n### B `c`\n<a id=\"x\"></a>\n");
    let want: BTreeSet<String> = ["a", "a-1", "b-c", "x"].map(String::from).into();
    assert_eq!(a, want);
    assert_eq!(
        link_targets("see [a](b.md#c) and ![i](img.png \"t\") <a href=\"x.html\">"),
        vec!["b.md#c", "img.png", "x.html"]
    );
    assert_eq!(
        normalise("docs/../hulls/./x.md").as_deref(),
        Some("hulls/x.md")
    );
    assert_eq!(normalise("../x"), None);
}

// ---------------------------------------------------------------------------------------
// (a) the scenario table of docs/interface.md against the schema in the code

/// A scenario with every optional field given, written out field by field with no `..`,
/// so that a field added to the schema fails to compile here until it is added (and then
/// documented): `skip_serializing_if` fields appear only when they are `Some`.
fn every_field_given() -> Scenario {
    Scenario {
        hull: "dimensions".into(),
        hull_spec: Some(HullSpec {
            lpp_m: 100.0,
            beam_m: 16.0,
            draft_m: 6.4,
            depth_m: 9.0,
            block_coefficient: Some(0.8),
            displacement_t: Some(8400.0),
            midship_coefficient: Some(0.99),
            parallel_middle_body: 0.3,
            form: HullForm::Parametric,
            density_kg_m3: 1025.0,
        }),
        hull_lpp_m: Some(142.0),
        hull_ap_x_m: Some(0.0),
        mesh: MeshDensity::Coarse,
        mesh_stations: Some(41),
        loading: Loading {
            displacement_t: Some(8635.0),
            draft_m: Some(6.15),
            kg_m: Some(7.555),
            lcg_m: Some(70.137),
            kxx_m: Some(6.932),
            kyy_m: Some(36.802),
            free_surface_moment_t_m: 0.0,
        },
        water: Water {
            density_kg_m3: 1025.0,
            gravity_m_s2: 9.81,
        },
        damping: Damping {
            alpha_per_s: Some(0.0085),
            beta_per_rad: Some(0.1237),
        },
        wave: Some(Wave {
            omega_rad_s: 0.6283,
            height_m: Some(3.0),
            steepness: Some(0.02),
            heading_deg: 180.0,
        }),
        sea_state: Some(SeaState {
            spectrum: SpectrumName::Jonswap,
            hs_m: 4.0,
            tp_s: Some(10.0),
            tz_s: Some(7.5),
            gamma: 3.3,
            sigma_a: 0.07,
            sigma_b: 0.09,
            components: vec![Component {
                amplitude_m: 1.0,
                omega_rad_s: 0.6,
                phase_deg: 0.0,
            }],
            component_count: 200,
            omega_min_rad_s: Some(0.3),
            omega_max_rad_s: Some(2.0),
            seed: 1,
            heading_deg: 180.0,
        }),
        speed_m_s: 0.0,
        heeling: HeelingSpec {
            lever_m: Some(0.5),
            target_dynamic_angle_deg: Some(30.0),
            shape: MomentShape::Step,
            crest_position: 0.494,
            pulse_roll_periods: 2.0,
            phase_at_g_deg: Some(180.0),
            cause: Some(HeelingCause {
                kind: CauseKind::CraneLift,
                moment_kn_m: Some(1000.0),
                weight_t: Some(50.0),
                transverse_m: Some(5.0),
                load_kg_m: Some(8.0),
                load_y_m: Some(0.0),
                boom_head_height_m: Some(25.0),
                outreach_m: Some(12.0),
            }),
        },
        hydrodynamics: "strip".into(),
        radiation: heelwave::radiation::Radiation::Memory,
        duration_s: 150.0,
        initial_heel_deg: 0.0,
        solver: Solver {
            rtol: 1e-4,
            atol: 1e-6,
        },
        criteria: CriteriaSpec {
            downflooding_angle_deg: Some(45.0),
            windage_area_m2: Some(1200.0),
            windage_height_m: Some(6.0),
            underwater_lateral_centre_depth_m: Some(3.0),
            bilge_keel_area_m2: 40.0,
            sharp_bilge: false,
            service_speed_m_s: Some(15.4),
            full_load_draught_m: Some(6.15),
            passenger_ship: true,
            crowding_persons: Some(300.0),
            crowding_mass_per_person_kg: 75.0,
            crowding_shift_m: Some(5.0),
            second_generation: true,
        },
    }
}

/// Dotted paths of the leaves of a JSON object (nested objects expanded).
fn leaf_paths(v: &Value, prefix: &str, out: &mut Vec<String>) {
    match v {
        Value::Object(m) => {
            for (k, child) in m {
                let p = if prefix.is_empty() {
                    k.clone()
                } else {
                    format!("{prefix}.{k}")
                };
                leaf_paths(child, &p, out);
            }
        }
        _ => out.push(prefix.to_string()),
    }
}

fn at_path<'a>(v: &'a Value, path: &str) -> Option<&'a Value> {
    path.split('.').try_fold(v, |v, k| v.get(k))
}

fn set_path(v: &mut Value, path: &str, x: Value) {
    let mut cur = v;
    let keys: Vec<&str> = path.split('.').collect();
    for k in &keys[..keys.len() - 1] {
        cur = cur
            .as_object_mut()
            .expect("an object on the path")
            .entry(k.to_string())
            .or_insert_with(|| Value::Object(Default::default()));
    }
    cur.as_object_mut()
        .expect("an object on the path")
        .insert(keys[keys.len() - 1].to_string(), x);
}

/// One row of the scenario table.
#[derive(Debug)]
struct Row {
    line: usize,
    path: String,
    default: String,
    range: String,
    /// The type column (`number`, `whole number or null`, …).
    kind: String,
}

/// The scenario table of docs/interface.md: the table whose header starts with
/// `| JSON path |`, its `default` and `range` columns found by their header names.
fn scenario_table() -> Vec<Row> {
    let text = read_text("docs/interface.md");
    let lines: Vec<&str> = text.lines().collect();
    // Cells split at the pipes that are not escaped (`\|` is a pipe inside a cell).
    let cells = |l: &str| -> Vec<String> {
        let t = l.trim().trim_start_matches('|').trim_end_matches('|');
        let mut out = vec![String::new()];
        let mut escaped = false;
        for c in t.chars() {
            match c {
                '|' if !escaped => out.push(String::new()),
                _ => out.last_mut().unwrap().push(c),
            }
            escaped = c == '\\';
        }
        out.into_iter().map(|c| c.trim().to_string()).collect()
    };
    let headers: Vec<usize> = lines
        .iter()
        .enumerate()
        .filter(|(_, l)| {
            l.trim_start().starts_with('|')
                && cells(l)
                    .first()
                    .is_some_and(|c| c.eq_ignore_ascii_case("JSON path"))
        })
        .map(|(i, _)| i)
        .collect();
    assert_eq!(
        headers.len(),
        1,
        "docs/interface.md must have exactly one table whose first column is `JSON path` (found {})",
        headers.len()
    );
    let h = headers[0];
    let head = cells(lines[h]);
    let col = |name: &str| {
        head.iter()
            .position(|c| c.eq_ignore_ascii_case(name))
            .unwrap_or_else(|| panic!("the scenario table has no `{name}` column: {head:?}"))
    };
    let (c_default, c_range, c_type) = (col("default"), col("range"), col("type"));
    let mut rows = Vec::new();
    for (i, l) in lines.iter().enumerate().skip(h + 2) {
        if !l.trim_start().starts_with('|') {
            break;
        }
        let c = cells(l);
        let first = &c[0];
        assert!(
            first.starts_with('`') && first.ends_with('`') && first.len() > 2,
            "docs/interface.md:{}: the first cell must be the JSON path in backticks, got `{first}`",
            i + 1
        );
        assert!(
            c.len() == head.len(),
            "docs/interface.md:{}: {} cells, the header has {}",
            i + 1,
            c.len(),
            head.len()
        );
        rows.push(Row {
            line: i + 1,
            path: first.trim_matches('`').to_string(),
            default: c[c_default].clone(),
            range: c[c_range].clone(),
            kind: c[c_type].clone(),
        });
    }
    rows
}

/// The first code span of a cell.
fn first_code_span(cell: &str) -> Option<&str> {
    let i = cell.find('`')?;
    let j = cell[i + 1..].find('`')?;
    Some(&cell[i + 1..i + 1 + j])
}

#[test]
fn the_scenario_table_lists_exactly_the_fields_of_the_schema() {
    let mut code = Vec::new();
    leaf_paths(
        &serde_json::to_value(every_field_given()).unwrap(),
        "",
        &mut code,
    );
    let code: BTreeSet<String> = code.into_iter().collect();
    let rows = scenario_table();
    let mut doc = BTreeSet::new();
    for r in &rows {
        assert!(
            doc.insert(r.path.clone()),
            "docs/interface.md:{}: `{}` listed twice",
            r.line,
            r.path
        );
    }
    let missing: Vec<&String> = code.difference(&doc).collect();
    let extra: Vec<&String> = doc.difference(&code).collect();
    assert!(
        missing.is_empty() && extra.is_empty(),
        "the scenario table of docs/interface.md and the schema in src/scenario.rs differ:\n  \
         in the code, not in the table: {missing:?}\n  in the table, not in the code: {extra:?}"
    );
    // The table is read as the contract: every field it names is accepted by the parser.
    let mut v = serde_json::to_value(every_field_given()).unwrap();
    set_path(&mut v, "heeling.phase_at_g_deg", Value::from(0.0));
    assert!(Scenario::from_json(&v.to_string()).is_ok());
}

/// The defaults: those of `Scenario::default()`, and for `wave.*` those a given wave object
/// takes (`{}` is still water).
fn defaults() -> Value {
    let s = Scenario {
        wave: Some(Wave::default()),
        sea_state: Some(SeaState::default()),
        ..Scenario::default()
    };
    serde_json::to_value(s).unwrap()
}

fn same_json(a: &Value, b: &Value) -> bool {
    match (a.as_f64(), b.as_f64()) {
        (Some(x), Some(y)) => (x - y).abs() <= 1e-12 * x.abs().max(y.abs()),
        _ => a == b,
    }
}

#[test]
fn the_scenario_table_gives_the_code_defaults() {
    let d = defaults();
    let mut wrong = Vec::new();
    for r in scenario_table() {
        let Some(span) = first_code_span(&r.default) else {
            wrong.push(format!(
                "docs/interface.md:{}: `{}`: the default must start with a JSON value in backticks",
                r.line, r.path
            ));
            continue;
        };
        let Ok(doc) = serde_json::from_str::<Value>(span) else {
            wrong.push(format!(
                "docs/interface.md:{}: `{}`: default `{span}` is not a JSON value",
                r.line, r.path
            ));
            continue;
        };
        let code = at_path(&d, &r.path).cloned().unwrap_or(Value::Null);
        if !same_json(&doc, &code) {
            wrong.push(format!(
                "docs/interface.md:{}: `{}`: the table says {doc}, the code's default is {code}",
                r.line, r.path
            ));
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

/// A documented interval `[lo, hi]`, `(lo, hi]`, …: bounds and whether each is closed.
/// Numbers may be written as fractions (`1/7`).
fn interval(span: &str) -> Option<(f64, bool, f64, bool)> {
    let s = span.trim();
    let open_lo = s.starts_with('(');
    let closed_lo = s.starts_with('[');
    let closed_hi = s.ends_with(']');
    let open_hi = s.ends_with(')');
    if !(open_lo || closed_lo) || !(open_hi || closed_hi) {
        return None;
    }
    let inner = &s[1..s.len() - 1];
    let (a, b) = inner.split_once(',')?;
    let num = |t: &str| -> Option<f64> {
        let t = t.trim().replace('−', "-");
        match t.split_once('/') {
            Some((p, q)) => Some(p.trim().parse::<f64>().ok()? / q.trim().parse::<f64>().ok()?),
            None => t.parse().ok(),
        }
    };
    Some((num(a)?, closed_lo, num(b)?, closed_hi))
}

#[test]
fn values_outside_a_documented_range_are_refused_naming_the_field() {
    let context = defaults();
    let mut checked = 0;
    let mut wrong = Vec::new();
    for r in scenario_table() {
        let Some((lo, lo_closed, hi, hi_closed)) = first_code_span(&r.range).and_then(interval)
        else {
            continue;
        };
        // Just outside the range: the next whole number for a whole-number field.
        let whole = r.kind.starts_with("whole number");
        let step = |b: f64| {
            if whole {
                1.0
            } else if b == 0.0 {
                1e-6
            } else {
                1e-6 * b.abs()
            }
        };
        let outside = [
            if lo_closed { lo - step(lo) } else { lo },
            if hi_closed { hi + step(hi) } else { hi },
        ];
        for x in outside {
            checked += 1;
            let mut v = context.clone();
            // A scenario gives a regular wave or an irregular sea, not both.
            let other = if r.path.starts_with("sea_state.") {
                "wave"
            } else {
                "sea_state"
            };
            v.as_object_mut().expect("an object").remove(other);
            if r.path.starts_with("hull_spec.") {
                // A complete hull spec around the field under test.
                set_path(&mut v, "hull", Value::from("dimensions"));
                set_path(
                    &mut v,
                    "hull_spec",
                    serde_json::json!({"lpp_m": 100, "beam_m": 16, "draft_m": 6.4, "depth_m": 9,
                                       "block_coefficient": 0.8, "midship_coefficient": 0.99}),
                );
            }
            let value = if whole {
                Value::from(x as i64)
            } else {
                Value::from(x)
            };
            set_path(&mut v, &r.path, value);
            let result = Scenario::from_json(&v.to_string())
                .and_then(|s| heelwave::api::resolve(&s, None).map(|_| ()));
            match result {
                Err(heelwave::Error::InvalidField { field, .. }) if field == r.path => {}
                other => wrong.push(format!(
                    "docs/interface.md:{}: `{}` = {x} is outside the documented range {} but gives {:?}",
                    r.line, r.path, r.range, other
                )),
            }
        }
    }
    assert!(
        checked >= 30,
        "only {checked} range checks: is the range column read?"
    );
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

#[test]
fn intervals_are_read_as_written() {
    assert_eq!(interval("[0, 1]"), Some((0.0, true, 1.0, true)));
    assert_eq!(interval("(0, 7200]"), Some((0.0, false, 7200.0, true)));
    assert_eq!(interval("[0, 1/7]"), Some((0.0, true, 1.0 / 7.0, true)));
    assert_eq!(interval("(0, 90)"), Some((0.0, false, 90.0, false)));
    assert_eq!(interval("[−20, 20]"), Some((-20.0, true, 20.0, true)));
    assert_eq!(interval("step"), None);
}

/// The modules of `src/` that name `crate::api` (or `use crate::{api, …}`): only the doors
/// and the command-level tools may sit on the command layer (issue 13: no module below `api`
/// imports it, so the core never loops back through the commands).
#[test]
fn only_the_doors_import_the_command_layer() {
    const DOORS: [&str; 5] = [
        "src/api.rs",
        "src/batch.rs",
        "src/commands/mod.rs",
        "src/reproduce.rs",
        "src/wasm.rs",
    ];
    let mut importers = BTreeSet::new();
    for f in repository_files() {
        if !f.starts_with("src/") || !f.ends_with(".rs") || f.starts_with("src/bin/") {
            continue;
        }
        let text = read_text(&f);
        let names_api = text.lines().any(|l| {
            let l = l.trim_start();
            !l.starts_with("//")
                && (l.contains("crate::api::")
                    || l.contains("crate::api;")
                    || l.contains("use crate::{api")
                    || (l.starts_with("use crate::{") && l.contains(" api,")))
        });
        if names_api {
            importers.insert(f);
        }
    }
    let outside: Vec<_> = importers
        .iter()
        .filter(|f| !DOORS.contains(&f.as_str()))
        .collect();
    assert!(
        outside.is_empty(),
        "modules below the command layer import it: {outside:?}"
    );
    // The check can fail: the doors themselves are found.
    assert!(importers.contains("src/wasm.rs"), "{importers:?}");
}
