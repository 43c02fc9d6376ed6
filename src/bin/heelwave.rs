//! The `heelwave` command line: a thin door onto `heelwave::api`. Each command reads a
//! scenario (path, `-` for stdin, omitted for `{}`), prints one JSON document on stdout (or
//! CSV with `--csv`: array fields as columns; `mathieu` refuses it), and on bad input prints a
//! one-line error on stderr, naming the scenario field or the option, and exits 1. The
//! options' defaults are the api's (`api::SweepRequest::default()`, …), not repeated here.
//! Depends on: clap, serde_json, the `heelwave` library.

#[cfg(not(target_arch = "wasm32"))]
mod cli {
    use clap::{Parser, Subcommand};
    use heelwave::analysis::gm_wave::WavePressure;
    use heelwave::api;
    use heelwave::scenario::Scenario;
    use heelwave::{Error, Result};
    use std::process::ExitCode;

    #[derive(Parser)]
    #[command(
        name = "heelwave",
        version,
        about = "Dynamic roll angle of a ship under a sudden heeling moment in head and following waves"
    )]
    struct Cli {
        /// Work limit (s of computing on the reference core): a command whose estimated
        /// cost is larger is refused before it starts.
        #[arg(long, global = true, default_value_t = heelwave::budget::DEFAULT_LIMIT_S)]
        work_limit: f64,
        #[command(subcommand)]
        command: Command,
    }

    #[derive(Subcommand)]
    enum Command {
        /// Free-floating equilibrium and the hydrostatic table.
        Hydrostatics(Common),
        /// Still-water GZ curve with free sinkage and trim.
        Gz {
            #[command(flatten)]
            common: Common,
            /// Largest heel (deg).
            #[arg(long, default_value_t = api::GzRequest::default().heel_max_deg)]
            heel_max: f64,
            /// Heel step (deg).
            #[arg(long, default_value_t = api::GzRequest::default().heel_step_deg)]
            heel_step: f64,
        },
        /// Heeling lever (given or sized for the target dynamic angle) and its angles.
        Heeling(Common),
        /// Time-domain simulation: the roll response to the heeling moment.
        Simulate {
            #[command(flatten)]
            common: Common,
            /// Also export the loads by origin (pressure, radiation, diffraction, roll
            /// damping, control) at every output sample: `loads` in the JSON.
            #[arg(long)]
            loads: bool,
        },
        /// In an irregular sea (`sea_state`): the probability that the moment, switched on at
        /// a random instant, rolls the ship past 30°, 40°, the deck edge, downflooding or
        /// the vanishing angle, with Clopper–Pearson intervals.
        Probability {
            #[command(flatten)]
            common: Common,
            /// Onsets on each realisation.
            #[arg(long, default_value_t = api::ProbabilityRequest::default().onsets)]
            onsets: usize,
            /// Realisations: the scenario's sea_state.seed and the next ones.
            #[arg(long, default_value_t = api::ProbabilityRequest::default().seeds)]
            seeds: usize,
            /// Length of each realisation after the start-up (s), over which the onsets
            /// are drawn.
            #[arg(long, default_value_t = api::ProbabilityRequest::default().record_s)]
            record: f64,
            /// A further threshold (deg); repeat for more.
            #[arg(long)]
            threshold: Vec<f64>,
            /// Downflooding angle (deg), a threshold; default: the scenario's
            /// criteria.downflooding_angle_deg, if given.
            #[arg(long)]
            downflooding: Option<f64>,
            /// Confidence level of the intervals.
            #[arg(long, default_value_t = api::ProbabilityRequest::default().confidence)]
            confidence: f64,
        },
        /// In an irregular sea without the moment: roll maxima, their Rayleigh and Weibull
        /// fits and the most probable largest roll in an hour.
        RollStats {
            #[command(flatten)]
            common: Common,
            /// Realisations: the scenario's sea_state.seed and the next ones.
            #[arg(long, default_value_t = api::RollStatsRequest::default().seeds)]
            seeds: usize,
            /// Length of each realisation after the start-up (s).
            #[arg(long, default_value_t = api::RollStatsRequest::default().record_s)]
            record: f64,
        },
        /// Dynamic angle against the crest position at the moment's onset.
        Sweep {
            #[command(flatten)]
            common: Common,
            /// Crest positions FROM:TO:STEP (x/Lpp).
            #[arg(long, default_value_t = crest_text(&api::SweepRequest::default()))]
            crest: String,
            /// Stop each run after its first swing (the dynamic angle); max roll is then the first swing's.
            #[arg(long)]
            first_swing: bool,
        },
        /// Quasi-static GM on the scenario's wave against crest position.
        GmWave {
            #[command(flatten)]
            common: Common,
            /// Crest positions FROM:TO:STEP (x/Lpp).
            #[arg(long, default_value_t = crest_text(&api::GmWaveRequest::default()))]
            crest: String,
            /// Pressure on the hull: `hydrostatic` below the local surface, or `stretched`
            /// (the time domain's, with the Smith effect).
            #[arg(long, default_value = "hydrostatic")]
            pressure: String,
        },
        /// Radiation and excitation coefficients against wave frequency.
        Coefficients {
            #[command(flatten)]
            common: Common,
            /// Wave frequencies FROM:TO:STEP (rad/s).
            #[arg(long, default_value_t = omega_text(&api::OmegaRange::default()))]
            omega: String,
        },
        /// Heave and pitch RAOs: linear, and with --time-domain from simulations.
        Rao {
            #[command(flatten)]
            common: Common,
            /// Wave frequencies FROM:TO:STEP (rad/s).
            #[arg(long, default_value_t = omega_text(&api::OmegaRange::default()))]
            omega: String,
            /// Also read the RAOs off time-domain simulations.
            #[arg(long)]
            time_domain: bool,
        },
        /// Amplitude spectrum of the transient roll after the onset.
        Spectrum(Common),
        /// Ince–Strutt chart with the ship's operating point in the scenario's wave (JSON only:
        /// the chart is a grid, not columns).
        Mathieu {
            #[command(flatten)]
            common: Common,
            /// Pressure on the hull of the GM in the wave: `hydrostatic` below the local
            /// surface, or `stretched` (the time domain's, with the Smith effect).
            #[arg(long, default_value = "hydrostatic")]
            pressure: String,
        },
        /// Fit linear and quadratic roll damping to a decay record (CSV: t s, roll deg).
        DecayFit {
            /// CSV file, `-` for standard input.
            record: String,
        },
        /// GZ curve on the scenario's wave with its crest at heeling.crest_position.
        GzWave {
            #[command(flatten)]
            common: Common,
            /// Largest heel (deg).
            #[arg(long, default_value_t = api::GzRequest::IN_WAVE.heel_max_deg)]
            heel_max: f64,
            /// Heel step (deg).
            #[arg(long, default_value_t = api::GzRequest::IN_WAVE.heel_step_deg)]
            heel_step: f64,
            /// Pressure on the hull: `hydrostatic` below the local surface, or `stretched`
            /// (the time domain's, with the Smith effect).
            #[arg(long, default_value = "hydrostatic")]
            pressure: String,
        },
        /// Run a campaign: JSON Lines of cases (`docs/interface.md`, "Batch") from INPUT, one
        /// JSON line per case on standard output in input order, on every core.
        Batch {
            /// JSON Lines file; `-` or omitted for standard input.
            input: Option<String>,
            /// Worker threads (0: every core, or RAYON_NUM_THREADS), at most 256.
            #[arg(long, default_value_t = heelwave::batch::BatchOptions::default().threads)]
            threads: usize,
            /// Compute each case's set-up (statics, coefficients) afresh instead of sharing it
            /// between cases with the same hull and loading: the same output, slower.
            #[arg(long)]
            no_shared_setup: bool,
        },
        /// Verdicts of the stability rules on the scenario's loading: IS Code 2008 Part A 2.2,
        /// 2.3 and 3.1, and the Level 1 checks of the second generation criteria (JSON only).
        Criteria {
            #[command(flatten)]
            common: Common,
            /// Exit with status 3 when any verdict fails (the JSON is printed all the same).
            #[arg(long)]
            strict: bool,
            /// Also run the weather criterion's scenario in the time domain, in still water
            /// and in the scenario's wave.
            #[arg(long)]
            time_domain: bool,
        },
        /// Regenerate the shipped hull files in hulls/ from the source data in hulls/source/dtmb5415.
        MakeHulls {
            /// Folder with dtmb5415_sections_L142.0.csv.
            #[arg(long, default_value = "hulls/source/dtmb5415")]
            data: String,
            /// Output folder.
            #[arg(long, default_value = "hulls")]
            out: String,
        },
        /// Regenerate the paper's figures (SVG) and VALIDATION.md; --check compares the numbers.
        Reproduce {
            /// Output folder (figures/ and VALIDATION.md).
            #[arg(long, default_value = "validation")]
            out: String,
            /// Recompute the numbers (no figures) and fail if they differ from OUT/VALIDATION.md.
            #[arg(long)]
            check: bool,
        },
    }

    #[derive(clap::Args)]
    struct Common {
        /// Scenario JSON file, `-` for standard input; omitted means `{}`.
        scenario: Option<String>,
        /// Print CSV instead of JSON (arrays as columns).
        #[arg(long)]
        csv: bool,
    }

    /// Read a file with a size cap (refused once the cap is passed, naming file and cap).
    fn read_file(path: &str, cap: &heelwave::input::SizeCap) -> Result<Vec<u8>> {
        heelwave::input::read_capped(path, cap)
    }

    fn read_scenario(arg: &Option<String>) -> Result<Scenario> {
        Scenario::from_json(&read_scenario_text(arg, &heelwave::input::SCENARIO_CAP)?)
    }

    /// The text of a file argument (`-` for stdin; omitted: `{}`), at most `cap`, without a
    /// byte-order mark.
    fn read_scenario_text(arg: &Option<String>, cap: &heelwave::input::SizeCap) -> Result<String> {
        let (name, bytes) = match arg.as_deref() {
            None => return Ok("{}".to_string()),
            Some("-") => (
                "standard input",
                heelwave::input::read_capped_from(std::io::stdin(), "standard input", cap)?,
            ),
            Some(p) => (p, read_file(p, cap)?),
        };
        let text = String::from_utf8(bytes).map_err(|_| {
            Error::Io(format!(
                "{} is not UTF-8 text",
                heelwave::error::user_text(name)
            ))
        })?;
        Ok(heelwave::input::strip_bom(&text).to_string())
    }

    /// The request fields of `probability` and `roll-stats` and the options that set them.
    const PROBABILITY_OPTIONS: &[(&str, &str)] = &[
        ("onsets", "--onsets"),
        ("seeds", "--seeds"),
        ("record_s", "--record"),
        ("thresholds_deg", "--threshold"),
        ("downflooding_deg", "--downflooding"),
        ("confidence", "--confidence"),
    ];

    /// A request field's error said with the option that set it: `--record (record_s)`.
    fn option_names(e: Error, options: &[(&str, &str)]) -> Error {
        match e {
            Error::InvalidField {
                field,
                value,
                reason,
            } => match options.iter().find(|(f, _)| *f == field) {
                Some((f, o)) => Error::InvalidOption {
                    option: format!("{o} ({f})"),
                    value,
                    reason,
                },
                None => Error::InvalidField {
                    field,
                    value,
                    reason,
                },
            },
            other => other,
        }
    }

    /// Print a serde value as JSON, or as CSV: array fields become columns (padded), scalars
    /// are written as `# name = value` comment lines first.
    fn print<T: serde::Serialize>(value: &T, csv: bool) -> Result<()> {
        let v = serde_json::to_value(value).map_err(|e| Error::Io(e.to_string()))?;
        let text = if csv {
            to_csv(&v)
        } else {
            serde_json::to_string_pretty(&v).map_err(|e| Error::Io(e.to_string()))? + "\n"
        };
        use std::io::Write;
        let mut out = std::io::stdout().lock();
        match out.write_all(text.as_bytes()).and_then(|_| out.flush()) {
            // A closed pipe (`| head`) is the reader's choice, not an error.
            Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => {
                Err(Error::Io(format!("cannot write output: {e}")))
            }
            _ => Ok(()),
        }
    }

    /// CSV text of a result: array fields as columns, other fields as `# name = value` lines.
    fn to_csv(v: &serde_json::Value) -> String {
        use std::fmt::Write;
        let mut s = String::new();
        let obj = v.as_object().cloned().unwrap_or_default();
        let mut cols: Vec<(String, Vec<serde_json::Value>)> = Vec::new();
        for (k, val) in &obj {
            match val {
                serde_json::Value::Array(a)
                    if a.iter().all(|x| !x.is_array() && !x.is_object()) =>
                {
                    cols.push((k.clone(), a.clone()))
                }
                serde_json::Value::Object(o) => {
                    for (k2, v2) in o {
                        if let serde_json::Value::Array(a) = v2 {
                            cols.push((format!("{k}.{k2}"), a.clone()));
                        } else {
                            let _ = writeln!(s, "# {k}.{k2} = {v2}");
                        }
                    }
                }
                other => {
                    let _ = writeln!(s, "# {k} = {other}");
                }
            }
        }
        if !cols.is_empty() {
            let _ = writeln!(
                s,
                "{}",
                cols.iter()
                    .map(|c| c.0.as_str())
                    .collect::<Vec<_>>()
                    .join(",")
            );
            let n = cols.iter().map(|c| c.1.len()).max().unwrap_or(0);
            for i in 0..n {
                let row: Vec<String> = cols
                    .iter()
                    .map(|c| c.1.get(i).map(|x| x.to_string()).unwrap_or_default())
                    .collect();
                let _ = writeln!(s, "{}", row.join(","));
            }
        }
        s
    }

    /// `FROM:TO:STEP` of a sweep request, as its option takes it.
    fn crest_text(r: &api::SweepRequest) -> String {
        format!("{}:{}:{}", r.from, r.to, r.step)
    }

    /// `FROM:TO:STEP` of a frequency range, as its option takes it.
    fn omega_text(r: &api::OmegaRange) -> String {
        format!("{}:{}:{}", r.from, r.to, r.step)
    }

    /// Parse the `FROM:TO:STEP` of `option` (named in the error, with `example`).
    fn range_of(option: &str, text: &str, example: &str) -> Result<(f64, f64, f64)> {
        let parts: Vec<&str> = text.split(':').collect();
        let nums: Vec<f64> = parts.iter().filter_map(|p| p.trim().parse().ok()).collect();
        match nums[..] {
            [from, to, step] if parts.len() == 3 => Ok((from, to, step)),
            _ => Err(Error::option(
                option,
                text,
                format!("must be FROM:TO:STEP, e.g. {example}"),
            )),
        }
    }

    /// The sweep request of `--crest`, checked (errors name the option).
    fn crest_request(text: &str, full: bool) -> Result<api::SweepRequest> {
        let example = crest_text(&api::SweepRequest::default());
        let (from, to, step) = range_of("--crest", text, &example)?;
        let r = api::SweepRequest {
            from,
            to,
            step,
            full,
        };
        r.positions().map_err(|e| e.for_option("--crest"))?;
        Ok(r)
    }

    /// The frequency range of `--omega`, checked (errors name the option).
    fn omega_request(text: &str) -> Result<api::OmegaRange> {
        let example = omega_text(&api::OmegaRange::default());
        let (from, to, step) = range_of("--omega", text, &example)?;
        let r = api::OmegaRange { from, to, step };
        r.values().map_err(|e| e.for_option("--omega"))?;
        Ok(r)
    }

    /// The heel range of `--heel-max` and `--heel-step`, checked against `limits` (errors
    /// name the option).
    fn heel_request(max: f64, step: f64, limits: api::HeelLimits) -> Result<api::GzRequest> {
        let r = api::GzRequest {
            heel_max_deg: max,
            heel_step_deg: step,
        };
        r.check(limits).map_err(|e| match &e {
            Error::InvalidField { field, .. } if field == "heel_step_deg" => {
                e.for_option("--heel-step")
            }
            _ => e.for_option("--heel-max"),
        })?;
        Ok(r)
    }

    /// `--csv` of a command whose output has no columns: refused.
    fn json_only(command: &str, csv: bool) -> Result<bool> {
        if csv {
            return Err(Error::option(
                "--csv",
                command,
                format!("{command} writes JSON only (its result is a grid, not columns)"),
            ));
        }
        Ok(false)
    }

    /// Run a command: status 0, or 3 for `criteria --strict` when a verdict fails.
    fn run(cli: Cli) -> Result<ExitCode> {
        heelwave::budget::set_limit_s(cli.work_limit)?;
        let reader: &dyn Fn(&str) -> Result<Vec<u8>> = &heelwave::hull::read_hull_file;
        let read = Some(reader);
        // The scenario (stdin with `-`) is read before the options are checked, so a reader
        // that writes it is never cut off by an early exit.
        let scenario = |c: &Common| read_scenario(&c.scenario);
        let done = match cli.command {
            Command::Hydrostatics(c) => print(&api::hydrostatics(&scenario(&c)?, read)?, c.csv),
            Command::Gz {
                common: c,
                heel_max,
                heel_step,
            } => {
                let sc = scenario(&c)?;
                let req = heel_request(heel_max, heel_step, api::GZ_LIMITS)?;
                print(&api::gz(&sc, &req, read)?, c.csv)
            }
            Command::Heeling(c) => print(&api::heeling(&scenario(&c)?, read)?, c.csv),
            Command::Simulate { common: c, loads } => {
                let o = api::SimulateOptions { loads };
                print(&api::simulate_with(&scenario(&c)?, read, o)?, c.csv)
            }
            Command::Sweep {
                common: c,
                crest,
                first_swing,
            } => {
                let sc = scenario(&c)?;
                let req = crest_request(&crest, !first_swing)?;
                print(&api::sweep(&sc, &req, read, &mut |_, _| {})?, c.csv)
            }
            Command::Probability {
                common: c,
                onsets,
                seeds,
                record,
                threshold,
                downflooding,
                confidence,
            } => {
                let sc = scenario(&c)?;
                let req = api::ProbabilityRequest {
                    onsets,
                    seeds,
                    record_s: record,
                    thresholds_deg: threshold,
                    downflooding_deg: downflooding,
                    confidence,
                    part: None,
                };
                let out = api::probability(&sc, &req, read, &mut |_, _| {})
                    .map_err(|e| option_names(e, PROBABILITY_OPTIONS))?;
                print(&out, c.csv)
            }
            Command::RollStats {
                common: c,
                seeds,
                record,
            } => {
                let sc = scenario(&c)?;
                let req = api::RollStatsRequest {
                    seeds,
                    record_s: record,
                };
                let out = api::roll_stats(&sc, &req, read, &mut |_, _| {})
                    .map_err(|e| option_names(e, PROBABILITY_OPTIONS))?;
                print(&out, c.csv)
            }
            Command::GmWave {
                common: c,
                crest,
                pressure,
            } => {
                let sc = scenario(&c)?;
                let req = crest_request(&crest, true)?;
                let p = WavePressure::parse(&pressure, "--pressure")?;
                print(&api::gm_wave_with(&sc, &req, p, read)?, c.csv)
            }
            Command::Coefficients { common: c, omega } => {
                let sc = scenario(&c)?;
                let range = omega_request(&omega)?;
                print(&api::coefficients(&sc, &range, read)?, c.csv)
            }
            Command::Rao {
                common: c,
                omega,
                time_domain,
            } => {
                let sc = scenario(&c)?;
                let range = omega_request(&omega)?;
                print(&api::rao(&sc, &range, time_domain, read)?, c.csv)
            }
            Command::Spectrum(c) => print(&api::spectrum(&scenario(&c)?, read)?, c.csv),
            Command::Mathieu {
                common: c,
                pressure,
            } => {
                let sc = scenario(&c)?;
                let csv = json_only("mathieu", c.csv)?;
                let p = WavePressure::parse(&pressure, "--pressure")?;
                print(&api::mathieu_with(&sc, p, read)?, csv)
            }
            Command::DecayFit { record } => {
                let text = read_scenario_text(
                    &Some(record.clone()),
                    &heelwave::analysis::roll_decay::CSV_CAP,
                )?;
                // The record is a file of the command line, not a scenario field: its
                // errors are said of the file.
                let fit = api::decay_fit(&text).map_err(|e| match e {
                    Error::InvalidField {
                        field,
                        value,
                        reason,
                    } if field == "decay record" || field == "decay_csv" => {
                        let name = if record == "-" {
                            "on standard input".to_string()
                        } else {
                            heelwave::error::user_text(&record)
                        };
                        Error::Io(format!("decay record {name}: {value}: {reason}"))
                    }
                    other => other,
                })?;
                print(&fit, false)
            }
            Command::GzWave {
                common: c,
                heel_max,
                heel_step,
                pressure,
            } => {
                let sc = scenario(&c)?;
                let req = heel_request(heel_max, heel_step, api::GZ_WAVE_LIMITS)?;
                let p = WavePressure::parse(&pressure, "--pressure")?;
                print(&api::gz_wave_with(&sc, &req, p, read)?, c.csv)
            }
            Command::Criteria {
                common: c,
                strict,
                time_domain,
            } => {
                let sc = scenario(&c)?;
                let csv = json_only("criteria", c.csv)?;
                let out = api::criteria(&sc, time_domain, read)?;
                print(&out, csv)?;
                if strict && !out.report.all_pass {
                    let failed: Vec<String> = out
                        .report
                        .rows
                        .iter()
                        .filter(|r| !r.pass)
                        .map(|r| format!("{} {}", r.clause, r.quantity))
                        .collect();
                    eprintln!("heelwave: criteria --strict: failed: {}", failed.join("; "));
                    return Ok(ExitCode::from(3));
                }
                Ok(())
            }
            Command::Batch {
                input,
                threads,
                no_shared_setup,
            } => batch(input.as_deref(), threads, !no_shared_setup),
            Command::MakeHulls { data, out } => make_hulls(&data, &out),
            Command::Reproduce { out, check } => reproduce(&out, check),
        };
        done.map(|()| ExitCode::SUCCESS)
    }

    /// `heelwave batch`: the cases of `input` (a file, or standard input) on every core, their
    /// lines on standard output as they are ready, a summary on standard error. Exits
    /// non-zero when the input cannot be read to its end (a directory, a read error, an
    /// input that is not JSON Lines), after writing the lines of the cases read before.
    fn batch(input: Option<&str>, threads: usize, share_setup: bool) -> Result<()> {
        use heelwave::batch::LineReader;
        use std::io::Write;
        heelwave::batch::check_threads(threads, "--threads")?;
        let start = std::time::Instant::now();
        let options = heelwave::batch::BatchOptions {
            threads,
            share_setup,
            ..Default::default()
        };
        let reader: &(dyn Fn(&str) -> Result<Vec<u8>> + Sync) = &heelwave::hull::read_hull_file;
        let mut out = std::io::stdout().lock();
        let mut closed = false;
        let mut emit = |line: &str| -> Result<()> {
            match writeln!(out, "{line}").and_then(|_| out.flush()) {
                Ok(()) => Ok(()),
                Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => {
                    closed = true;
                    Err(Error::Io("output closed".into()))
                }
                Err(e) => Err(Error::Io(format!("cannot write output: {e}"))),
            }
        };
        let (summary, failure) = match input {
            None | Some("-") => {
                let lines =
                    LineReader::new(std::io::BufReader::new(std::io::stdin()), "standard input");
                let failure = lines.failure();
                let summary = heelwave::batch::run(lines, &options, Some(reader), &mut emit);
                (summary, failure)
            }
            Some(path) => {
                let cannot = |why: String| {
                    Error::Io(format!(
                        "cannot read {}: {why}",
                        heelwave::error::user_text(path)
                    ))
                };
                if std::fs::metadata(path).is_ok_and(|m| m.is_dir()) {
                    return Err(cannot(
                        "it is a folder; give a JSON Lines file, or `-` for standard input".into(),
                    ));
                }
                let file = std::fs::File::open(path).map_err(|e| cannot(e.to_string()))?;
                let lines = LineReader::new(std::io::BufReader::new(file), path);
                let failure = lines.failure();
                let summary = heelwave::batch::run(lines, &options, Some(reader), &mut emit);
                (summary, failure)
            }
        };
        let summary = match summary {
            Err(_) if closed => return Ok(()), // `| head`: the reader's choice
            other => other?,
        };
        eprintln!(
            "heelwave batch: {} cases ({} ran, {} error lines) in {:.1} s",
            summary.cases,
            summary.ok,
            summary.errors,
            start.elapsed().as_secs_f64()
        );
        let failed = failure.lock().ok().and_then(|mut f| f.take());
        match failed {
            Some(e) => Err(e),
            None => Ok(()),
        }
    }

    /// `heelwave make-hulls`: write the shipped hull files from the sections CSV in `data`.
    fn make_hulls(data: &str, out: &str) -> Result<()> {
        let csv = read_file(
            &format!("{data}/dtmb5415_sections_L142.0.csv"),
            &heelwave::hull::sections::CSV_CAP,
        )?;
        let csv =
            String::from_utf8(csv).map_err(|_| Error::Io("sections CSV is not UTF-8".into()))?;
        let files = [
            ("dtmb5415", heelwave::hull::dtmb5415_file(&csv)?),
            ("box_barge", heelwave::hull::box_barge_default()),
            ("wigley", heelwave::hull::wigley_default()),
        ];
        for (name, f) in files {
            let path = format!("{out}/{name}.hull.json");
            std::fs::write(&path, heelwave::hull::sections::to_json(&f))
                .map_err(|e| Error::Io(format!("cannot write {path}: {e}")))?;
            eprintln!("wrote {path}");
        }
        Ok(())
    }

    /// `heelwave reproduce`: the figures and VALIDATION.md in `out`, or with `check` the
    /// numbers compared with `out/VALIDATION.md`.
    fn reproduce(out: &str, check: bool) -> Result<()> {
        let start = std::time::Instant::now();
        let mut progress = |m: &str| {
            eprintln!("[{:6.1} s] {m}", start.elapsed().as_secs_f64());
        };
        let dir = std::path::Path::new(out);
        if !check {
            return heelwave::reproduce::reproduce(dir, &mut progress);
        }
        match heelwave::reproduce::check(dir, &mut progress)? {
            None => {
                eprintln!("{out}/VALIDATION.md is up to date");
                Ok(())
            }
            Some(msg) => Err(Error::Io(msg)),
        }
    }

    /// The command line as clap reads it, with negative numbers taken as values (so that
    /// `--record -5` is refused by the option's own check, in its words, not as an unknown
    /// option `-5`).
    fn command_line() -> clap::Command {
        let negative = |a: clap::Arg| {
            if a.get_action().takes_values() {
                a.allow_negative_numbers(true)
            } else {
                a
            }
        };
        <Cli as clap::CommandFactory>::command()
            .mut_args(negative)
            .mut_subcommands(move |c| c.mut_args(negative))
    }

    /// Whole-number options and what they may be (the rest that take numbers are decimal
    /// numbers).
    const WHOLE_OPTIONS: [(&str, &str); 3] = [
        ("onsets", "a whole number of onsets, 1 or more"),
        ("seeds", "a whole number of seeds, 1 or more"),
        (
            "threads",
            "a whole number of threads, 0 (every core) or more",
        ),
    ];

    /// A command line clap refuses, said in one line in the user's words: an option's value
    /// that is not a number names the option, the value and what it may be (never Rust's
    /// `invalid digit found in string`); anything else is clap's first line, with where to
    /// look. Help and version are printed as clap prints them.
    fn command_line_error(e: clap::Error) -> ExitCode {
        use clap::error::{ContextKind, ContextValue, ErrorKind};
        if matches!(
            e.kind(),
            ErrorKind::DisplayHelp
                | ErrorKind::DisplayVersion
                | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand
        ) {
            e.exit();
        }
        let context = |k: ContextKind| match e.get(k) {
            Some(ContextValue::String(s)) => Some(s.clone()),
            _ => None,
        };
        let line = match (
            e.kind(),
            context(ContextKind::InvalidArg),
            context(ContextKind::InvalidValue),
        ) {
            (ErrorKind::ValueValidation | ErrorKind::InvalidValue, Some(arg), Some(value)) => {
                let option = arg.split_whitespace().next().unwrap_or(&arg).to_string();
                let id = option.trim_start_matches('-').replace('-', "_");
                let reason = match WHOLE_OPTIONS.iter().find(|(o, _)| *o == id) {
                    Some((_, words)) => {
                        format!("must be {words}, in digits (no sign, fraction or exponent)")
                    }
                    None => "must be a number (decimal, e.g. 600 or 1.5e2)".to_string(),
                };
                Error::option(
                    &option,
                    format!("\"{}\"", heelwave::error::user_text(&value)),
                    reason,
                )
                .to_string()
            }
            _ => {
                let text = e.to_string();
                let first = text.lines().next().unwrap_or("").trim();
                format!(
                    "{} (heelwave --help lists the commands, heelwave COMMAND --help their options)",
                    heelwave::error::user_text(first.strip_prefix("error: ").unwrap_or(first))
                )
            }
        };
        eprintln!("heelwave: error: {line}");
        ExitCode::from(e.exit_code().clamp(1, 255) as u8)
    }

    pub fn main() -> ExitCode {
        let parsed = command_line()
            .try_get_matches()
            .and_then(|m| <Cli as clap::FromArgMatches>::from_arg_matches(&m));
        let cli = match parsed {
            Ok(cli) => cli,
            Err(e) => return command_line_error(e),
        };
        match run(cli) {
            Ok(code) => code,
            Err(e) => {
                eprintln!("heelwave: error: {e}");
                ExitCode::FAILURE
            }
        }
    }
}

#[cfg(not(target_arch = "wasm32"))]
fn main() -> std::process::ExitCode {
    cli::main()
}

/// The command line is native only; the WebAssembly build exports the library instead.
#[cfg(target_arch = "wasm32")]
fn main() {}
