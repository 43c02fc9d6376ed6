//! The `heelwave` command line: a thin door onto the command table (`heelwave::commands`).
//! Each scenario command is made from its table entry (`scenario_subcommand`: a flag per
//! option, typed by its kind, its help from the description, unit and default): it reads a
//! scenario (path, `-` for stdin, omitted for `{}`), turns the flags given into the entry's
//! options object, runs the entry and prints one JSON document on stdout (or CSV with `--csv`:
//! array fields as columns; the table's JSON-only commands refuse it); on bad input it prints
//! a one-line error on stderr, naming the scenario field or the flag, and exits 1. The
//! commands without a scenario (`decay-fit`, `batch`, `make-hulls`, `reproduce`) are written
//! out here. No default is repeated here: the table's are shown and used.
//! Depends on: clap, serde_json, the `heelwave` library (`commands`, `api`, `batch`, `hull`,
//! `input`, `reproduce`).

#[cfg(not(target_arch = "wasm32"))]
mod cli {
    use clap::builder::ValueParser;
    use clap::parser::ValueSource;
    use clap::{Arg, ArgAction, ArgMatches, CommandFactory, FromArgMatches, Parser, Subcommand};
    use heelwave::api;
    use heelwave::commands::{self, OptionKind, OptionSpec};
    use heelwave::scenario::Scenario;
    use heelwave::{Error, Result};
    use serde_json::Value;
    use std::process::ExitCode;

    #[derive(Parser)]
    #[command(
        name = "heelwave",
        version,
        about = "Dynamic roll angle of a ship under a sudden heeling moment in head and following waves",
        subcommand_required = true,
        arg_required_else_help = true
    )]
    struct Cli {
        /// Work limit (s of computing on the reference core): a command whose estimated
        /// cost is larger is refused before it starts.
        #[arg(long, global = true, default_value_t = heelwave::budget::DEFAULT_LIMIT_S)]
        work_limit: f64,
        /// The commands that take no scenario, written out here; the scenario commands are
        /// the command table's (`scenario_subcommand`).
        #[command(subcommand)]
        command: Option<Other>,
    }

    #[derive(Subcommand)]
    enum Other {
        /// Fit linear and quadratic roll damping to a decay record (CSV: t s, roll deg).
        DecayFit {
            /// CSV file, `-` for standard input.
            record: String,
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

    /// A flag of a scenario command: one option of the table, or the consecutive options that
    /// share it and take their values together (`--crest FROM:TO:STEP` sets `from`, `to` and
    /// `step`).
    struct Flag {
        /// The flag without its dashes: the argument's id and long name.
        name: &'static str,
        /// The options it sets, in the table's order.
        specs: Vec<&'static OptionSpec>,
    }

    impl Flag {
        /// Whether it takes `A:B:C` for several options.
        fn is_range(&self) -> bool {
            self.specs.len() > 1
        }

        /// The value's placeholder: `FROM:TO:STEP` of a range, else the flag in capitals.
        fn value_name(&self) -> String {
            let names: Vec<String> = if self.is_range() {
                self.specs.iter().map(|s| s.key.to_uppercase()).collect()
            } else {
                vec![self.name.replace('-', "_").to_uppercase()]
            };
            names.join(":")
        }

        /// The default as the flag takes it (`0:1:0.05`), if the option has one.
        fn default_text(&self, defaults: &Value) -> Option<String> {
            let texts: Option<Vec<String>> = self
                .specs
                .iter()
                .map(|s| match defaults.get(s.key)? {
                    Value::String(t) => Some(t.clone()),
                    Value::Number(n) => Some(match n.as_u64() {
                        Some(u) => u.to_string(),
                        None => n.as_f64()?.to_string(),
                    }),
                    _ => None,
                })
                .collect();
            texts.map(|t| t.join(":"))
        }

        /// Its help: the options' descriptions, the form of a range, the unit, and what a
        /// negated flag does.
        fn help(&self) -> String {
            let s = self.specs[0];
            let said: Vec<&str> = self.specs.iter().map(|s| s.description).collect();
            let mut help = said.join(", ");
            if self.is_range() {
                help = format!("{help}, as {}", self.value_name());
            }
            if !s.unit.is_empty() {
                help = format!("{help}, in {}", s.unit);
            }
            if s.negated {
                help = format!("{help} [this flag: {} = false]", s.key);
            }
            let mut chars = help.chars();
            match chars.next() {
                Some(c) => c.to_uppercase().chain(chars).collect(),
                None => help,
            }
        }
    }

    /// The flags of a command, in the table's order.
    fn flags(entry: &'static commands::Command) -> Vec<Flag> {
        let mut out: Vec<Flag> = Vec::new();
        for s in entry.options.iter().filter(|s| !s.flag.is_empty()) {
            let name = s.flag.trim_start_matches('-');
            match out.last_mut() {
                Some(f) if f.name == name => f.specs.push(s),
                _ => out.push(Flag {
                    name,
                    specs: vec![s],
                }),
            }
        }
        out
    }

    /// Text made to live as long as the command line's definition (clap keeps `&'static str`
    /// defaults); a few bytes, once a run.
    fn leak(text: String) -> &'static str {
        Box::leak(text.into_boxed_str())
    }

    /// Parse a number of a flag, finite, refused in the user's words (the unit and an example).
    fn number_parser(unit: &'static str, example: Option<String>) -> ValueParser {
        let unit = if unit.is_empty() {
            String::new()
        } else {
            format!(" in {unit}")
        };
        let eg = example.map(|e| format!(", e.g. {e}")).unwrap_or_default();
        let why = format!("must be a number{unit}{eg}");
        ValueParser::new(move |t: &str| match t.trim().parse::<f64>() {
            Ok(v) if v.is_finite() => Ok(v),
            _ => Err(why.clone()),
        })
    }

    /// Parse a whole number of a flag, refused in the user's words.
    fn integer_parser(example: Option<String>) -> ValueParser {
        let eg = example.map(|e| format!(", e.g. {e}")).unwrap_or_default();
        let why = format!("must be a whole number{eg}");
        ValueParser::new(move |t: &str| t.trim().parse::<u64>().map_err(|_| why.clone()))
    }

    /// The argument of a flag: typed by the option's kind, its help from the description,
    /// the unit and the default.
    fn flag_arg(f: &Flag, defaults: &Value) -> Arg {
        let s = f.specs[0];
        let default = f.default_text(defaults);
        let arg = Arg::new(f.name)
            .long(f.name)
            .help(f.help())
            .value_name(leak(f.value_name()));
        let arg = match (f.is_range(), s.kind) {
            (false, OptionKind::Boolean) => return arg.action(ArgAction::SetTrue),
            (true, _) | (false, OptionKind::Text) => arg,
            (false, OptionKind::Number) => arg.value_parser(number_parser(s.unit, default.clone())),
            (false, OptionKind::Integer) => arg.value_parser(integer_parser(default.clone())),
            (false, OptionKind::Numbers) => {
                let arg = arg.value_parser(number_parser(s.unit, None));
                return arg
                    .action(ArgAction::Append)
                    .help(f.help() + "; repeat for more");
            }
        };
        match default {
            Some(d) => arg.default_value(leak(d)),
            None => arg,
        }
    }

    /// The subcommand of a command of the table: the scenario, `--csv`, an argument per flag
    /// of its options, and `criteria`'s `--strict` (an exit status: the table has no
    /// counterpart).
    fn scenario_subcommand(entry: &'static commands::Command) -> clap::Command {
        let csv = if entry.csv() {
            "Print CSV instead of JSON (arrays as columns)"
        } else {
            "Refused: the result is JSON only (a grid or rows, not columns)"
        };
        let mut cmd = clap::Command::new(entry.name)
            .about(entry.summary)
            .arg(
                Arg::new("scenario")
                    .value_name("SCENARIO")
                    .help("Scenario JSON file, `-` for standard input; omitted means `{}`"),
            )
            .arg(
                Arg::new("csv")
                    .long("csv")
                    .action(ArgAction::SetTrue)
                    .help(csv),
            );
        let defaults = (entry.defaults)();
        for f in flags(entry) {
            cmd = cmd.arg(flag_arg(&f, &defaults));
        }
        if entry.name == "criteria" {
            cmd = cmd.arg(
                Arg::new("strict")
                    .long("strict")
                    .action(ArgAction::SetTrue)
                    .help("Exit with status 3 when any verdict fails (the JSON is printed all the same)"),
            );
        }
        cmd
    }

    /// The options object of the flags given (the others keep the table's defaults): a
    /// range's `FROM:TO:STEP` read here, so its error names the flag and the form.
    fn options_of(entry: &'static commands::Command, m: &ArgMatches) -> Result<Value> {
        let defaults = (entry.defaults)();
        let mut o = serde_json::Map::new();
        for f in flags(entry) {
            if m.value_source(f.name) != Some(ValueSource::CommandLine) {
                continue;
            }
            let s = f.specs[0];
            let key = s.key.to_string();
            let flag = format!("--{}", f.name);
            if f.is_range() {
                let text = m.get_one::<String>(f.name).map_or("", String::as_str);
                let example = f.default_text(&defaults).unwrap_or_default();
                let parts = range_of(&flag, text, f.specs.len(), &example)?;
                for (s, v) in f.specs.iter().zip(parts) {
                    o.insert(s.key.to_string(), v.into());
                }
                continue;
            }
            let v: Value = match s.kind {
                OptionKind::Boolean => (!s.negated).into(),
                OptionKind::Number => m.get_one::<f64>(f.name).copied().into(),
                OptionKind::Integer => m.get_one::<u64>(f.name).copied().into(),
                OptionKind::Numbers => m
                    .get_many::<f64>(f.name)
                    .map(|v| v.copied().collect::<Vec<f64>>())
                    .into(),
                OptionKind::Text => m.get_one::<String>(f.name).cloned().into(),
            };
            o.insert(key, v);
        }
        Ok(Value::Object(o))
    }

    /// An option's error said with the flag that set it: the table's `options (crest.to)`
    /// becomes `--crest (crest.to)` (the field's last part is the option's key).
    fn flag_names(e: Error, entry: &'static commands::Command) -> Error {
        let Error::InvalidOption {
            option,
            value,
            reason,
        } = e
        else {
            return e;
        };
        let field = option
            .strip_prefix("options (")
            .and_then(|f| f.strip_suffix(')'));
        let flag = field.and_then(|field| {
            let key = field.rsplit('.').next().unwrap_or(field);
            let spec = entry.options.iter().find(|s| s.key == key)?;
            (!spec.flag.is_empty()).then(|| format!("{} ({field})", spec.flag))
        });
        Error::InvalidOption {
            option: flag.unwrap_or(option),
            value,
            reason,
        }
    }

    /// Run a command of the table: its scenario read first (stdin with `-`, so a writer is
    /// never cut off by an early exit), `--csv` refused for a JSON-only result, then the
    /// options; status 3 for `criteria --strict` when a verdict fails.
    fn run_scenario_command(entry: &'static commands::Command, m: &ArgMatches) -> Result<ExitCode> {
        let scenario = read_scenario(&m.get_one::<String>("scenario").cloned())?;
        let csv = m.get_flag("csv");
        if csv && !entry.csv() {
            return Err(Error::option(
                "--csv",
                entry.name,
                format!(
                    "{} writes JSON only (its result is a grid, not columns)",
                    entry.name
                ),
            ));
        }
        let options = options_of(entry, m)?;
        let reader: &dyn Fn(&str) -> Result<Vec<u8>> = &heelwave::hull::read_hull_file;
        let context = commands::Context {
            read: Some(reader),
            shared: None,
        };
        let out = (entry.run)(&scenario, &options, &context).map_err(|e| flag_names(e, entry))?;
        print(&out, csv)?;
        let strict = entry.name == "criteria" && m.get_flag("strict");
        if strict && out["all_pass"] == Value::Bool(false) {
            let failed: Vec<String> = out["rows"]
                .as_array()
                .into_iter()
                .flatten()
                .filter(|r| r["pass"] == Value::Bool(false))
                .map(|r| {
                    let text = |k: &str| r[k].as_str().unwrap_or_default().to_string();
                    format!("{} {}", text("clause"), text("quantity"))
                })
                .collect();
            eprintln!("heelwave: criteria --strict: failed: {}", failed.join("; "));
            return Ok(ExitCode::from(3));
        }
        Ok(ExitCode::SUCCESS)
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

    /// Parse the `FROM:TO:STEP` of `option` into its `n` numbers (named in the error, with
    /// `example`).
    fn range_of(option: &str, text: &str, n: usize, example: &str) -> Result<Vec<f64>> {
        let parts: Vec<&str> = text.split(':').collect();
        let nums: Vec<f64> = parts
            .iter()
            .filter_map(|p| p.trim().parse::<f64>().ok())
            .filter(|v| v.is_finite())
            .collect();
        if parts.len() == n && nums.len() == n {
            return Ok(nums);
        }
        let form: Vec<String> = ["FROM", "TO", "STEP"]
            .iter()
            .map(|s| s.to_string())
            .collect();
        let form = if n == 3 {
            form.join(":")
        } else {
            format!("{n} numbers joined by `:`")
        };
        Err(Error::option(
            option,
            text,
            format!("must be {form}, e.g. {example}"),
        ))
    }

    /// Run a command: status 0, or 3 for `criteria --strict` when a verdict fails.
    fn run(cli: Cli, m: &ArgMatches) -> Result<ExitCode> {
        heelwave::budget::set_limit_s(cli.work_limit)?;
        if let Some((name, sub)) = m.subcommand() {
            if let Some(entry) = commands::find(name) {
                return run_scenario_command(entry, sub);
            }
        }
        let done = match cli.command {
            Some(Other::DecayFit { record }) => {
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
            Some(Other::Batch {
                input,
                threads,
                no_shared_setup,
            }) => batch(input.as_deref(), threads, !no_shared_setup),
            Some(Other::MakeHulls { data, out }) => make_hulls(&data, &out),
            Some(Other::Reproduce { out, check }) => reproduce(&out, check),
            // clap requires a subcommand, and every one is the table's or `Other`'s.
            None => Err(Error::Io("no command given: see heelwave --help".into())),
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

    /// The command line: the scenario commands of the table, then the others, with negative
    /// numbers taken as values (so that `--record -5` is refused by the option's own check,
    /// in its words, not as an unknown option `-5`).
    fn command_line() -> clap::Command {
        let negative = |a: clap::Arg| {
            if a.get_action().takes_values() {
                a.allow_negative_numbers(true)
            } else {
                a
            }
        };
        let mut cmd = Cli::command();
        let others: Vec<String> = cmd
            .get_subcommands()
            .map(|c| c.get_name().to_string())
            .collect();
        for (i, name) in others.iter().enumerate() {
            let order = commands::COUNT + i;
            cmd = cmd.mut_subcommand(name, |c| c.display_order(order));
        }
        for (i, entry) in commands::TABLE.iter().enumerate() {
            cmd = cmd.subcommand(scenario_subcommand(entry).display_order(i));
        }
        cmd.mut_args(negative)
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
                // The table's flags carry their own words (the unit, an example): kept.
                let own = std::error::Error::source(&e)
                    .map(|s| s.to_string())
                    .filter(|s| s.starts_with("must be"));
                let reason = match (WHOLE_OPTIONS.iter().find(|(o, _)| *o == id), own) {
                    (Some((_, words)), _) => {
                        format!("must be {words}, in digits (no sign, fraction or exponent)")
                    }
                    (None, Some(own)) => own,
                    (None, None) => "must be a number (decimal, e.g. 600 or 1.5e2)".to_string(),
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
        let m = match command_line().try_get_matches() {
            Ok(m) => m,
            Err(e) => return command_line_error(e),
        };
        let cli = match Cli::from_arg_matches(&m) {
            Ok(cli) => cli,
            Err(e) => return command_line_error(e),
        };
        match run(cli, &m) {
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
