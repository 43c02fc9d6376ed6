//! Reading what users give, before any parser sees it: files with a size cap (refused before
//! they are read whole, so `/dev/zero` or a runaway export fails at once), text with a UTF-8
//! byte-order mark stripped, and JSON structs that must be objects (serde would take a
//! positional array for a struct: `{"particulars": [7.5]}` would silently become a
//! displacement), and serde_json's messages that name nothing ("expected value") made
//! plain ([`serde_json_words`]). The caps themselves live beside the formats they bound (`hull::stl`,
//! `hull::gdf`, `hull::sections`, `hydrodynamics::wamit`, `analysis::roll_decay`).
//! Depends on: `error`, serde.

use crate::error::{user_text, Error, Result};

/// A size cap of one kind of input file: the most bytes it may have, and why (said in the
/// message when a file is larger).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SizeCap {
    /// Most bytes accepted.
    pub bytes: u64,
    /// What the cap is derived from, e.g. "500 000 triangles × 512 bytes a facet".
    pub why: &'static str,
}

impl SizeCap {
    /// The cap in MB for messages (one decimal).
    fn megabytes(&self) -> String {
        format!("{:.1} MB", self.bytes as f64 / 1e6)
    }

    /// Refuse contents (already in memory: the page passes them) longer than the cap.
    pub fn check(&self, name: &str, len: usize) -> Result<()> {
        if len as u64 > self.bytes {
            return Err(Error::HullFormat {
                name: user_text(name),
                reason: format!(
                    "{len} bytes is more than the cap of {} bytes ({}; {})",
                    self.bytes,
                    self.megabytes(),
                    self.why
                ),
            });
        }
        Ok(())
    }

    /// The error of a file found larger than the cap while reading it ([`Error::Io`]).
    pub fn too_large(&self, path: &str) -> Error {
        Error::Io(format!(
            "cannot read {}: it is larger than the cap of {} bytes ({}; {})",
            user_text(path),
            self.bytes,
            self.megabytes(),
            self.why
        ))
    }
}

/// Most bytes of a scenario file on the command line: a scenario is under 1 kB of numbers
/// and choices (its hull and hydrodynamics are paths there, not the files' contents), so
/// 1 MiB is a thousand times what any scenario needs and still refuses a runaway file at once.
pub const SCENARIO_CAP: SizeCap = SizeCap {
    bytes: 1 << 20,
    why: "a scenario is under 1 kB of JSON; the hull is a path, not its contents",
};

/// Read the file at `path`, refusing it once more than `cap.bytes` have been read (at most
/// cap + 1 bytes are ever read or held). Errors are [`Error::Io`] naming the file and, for an
/// oversized file, the cap. Native only (the page passes contents, checked with
/// [`SizeCap::check`]).
#[cfg(not(target_arch = "wasm32"))]
pub fn read_capped(path: &str, cap: &SizeCap) -> Result<Vec<u8>> {
    let io = |e: std::io::Error| Error::Io(format!("cannot read {}: {e}", user_text(path)));
    let file = std::fs::File::open(path).map_err(io)?;
    read_capped_from(file, path, cap)
}

/// [`read_capped`] from any reader (standard input, an open file); `path` names it.
pub fn read_capped_from(reader: impl std::io::Read, path: &str, cap: &SizeCap) -> Result<Vec<u8>> {
    use std::io::Read;
    let mut bytes = Vec::new();
    reader
        .take(cap.bytes.saturating_add(1))
        .read_to_end(&mut bytes)
        .map_err(|e| Error::Io(format!("cannot read {}: {e}", user_text(path))))?;
    if bytes.len() as u64 > cap.bytes {
        return Err(cap.too_large(path));
    }
    Ok(bytes)
}

/// Text without a leading UTF-8 byte-order mark (spreadsheet exports and Windows editors
/// write one; JSON and CSV parsers would take it for a stray character).
pub fn strip_bom(text: &str) -> &str {
    text.strip_prefix('\u{feff}').unwrap_or(text)
}

/// Bytes as UTF-8 text with any byte-order mark stripped; `name` names the file in the error.
pub fn text<'a>(name: &str, bytes: &'a [u8]) -> Result<&'a str> {
    match std::str::from_utf8(bytes) {
        Ok(t) => Ok(strip_bom(t)),
        Err(e) => Err(Error::HullFormat {
            name: user_text(name),
            reason: format!(
                "not UTF-8 text (invalid byte at offset {})",
                e.valid_up_to()
            ),
        }),
    }
}

/// Deserialize a struct only from a JSON object (`{"field": value}`), never from a
/// positional array: use as `#[serde(deserialize_with = "...")]` through a small wrapper
/// that names the field. `what` is said in the error, e.g. "`particulars`".
pub fn object<'de, D, T>(deserializer: D, what: &'static str) -> std::result::Result<T, D::Error>
where
    D: serde::Deserializer<'de>,
    T: serde::Deserialize<'de>,
{
    // `any`, not `map`: serde_json then hands a list to `visit_seq`, which says so.
    deserializer.deserialize_any(ObjectVisitor::<T>(what, std::marker::PhantomData))
}

/// Deserialize a list of structs, each only from a JSON object (see [`object`]).
pub fn objects<'de, D, T>(
    deserializer: D,
    what: &'static str,
) -> std::result::Result<Vec<T>, D::Error>
where
    D: serde::Deserializer<'de>,
    T: serde::Deserialize<'de>,
{
    struct Seq<T>(&'static str, std::marker::PhantomData<T>);
    impl<'de, T: serde::Deserialize<'de>> serde::de::Visitor<'de> for Seq<T> {
        type Value = Vec<T>;
        fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
            write!(f, "a list of {} objects", self.0)
        }
        fn visit_seq<A: serde::de::SeqAccess<'de>>(
            self,
            mut seq: A,
        ) -> std::result::Result<Vec<T>, A::Error> {
            let mut out = Vec::new();
            while let Some(ObjectOnly(v)) =
                seq.next_element_seed(ObjectSeed::<T>(self.0, std::marker::PhantomData))?
            {
                out.push(v);
            }
            Ok(out)
        }
    }
    deserializer.deserialize_seq(Seq::<T>(what, std::marker::PhantomData))
}

struct ObjectOnly<T>(T);

struct ObjectSeed<T>(&'static str, std::marker::PhantomData<T>);

impl<'de, T: serde::Deserialize<'de>> serde::de::DeserializeSeed<'de> for ObjectSeed<T> {
    type Value = ObjectOnly<T>;
    fn deserialize<D: serde::Deserializer<'de>>(
        self,
        d: D,
    ) -> std::result::Result<ObjectOnly<T>, D::Error> {
        object(d, self.0).map(ObjectOnly)
    }
}

struct ObjectVisitor<T>(&'static str, std::marker::PhantomData<T>);

impl<'de, T: serde::Deserialize<'de>> serde::de::Visitor<'de> for ObjectVisitor<T> {
    type Value = T;
    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        write!(
            f,
            "{} as an object with named fields (`{{\"name\": value, …}}`)",
            self.0
        )
    }
    fn visit_seq<A: serde::de::SeqAccess<'de>>(self, _: A) -> std::result::Result<T, A::Error> {
        Err(serde::de::Error::custom(format!(
            "{} must be an object with named fields (`{{\"name\": value, …}}`), not a list",
            self.0
        )))
    }
    fn visit_map<A: serde::de::MapAccess<'de>>(self, map: A) -> std::result::Result<T, A::Error> {
        T::deserialize(serde::de::value::MapAccessDeserializer::new(map))
    }
}

/// serde_json's message for a JSON document it cannot read as `T`, with what serde_json says
/// without naming anything made plain: a name-valued field (`mesh`, a `kind`) given a number,
/// a list or an object makes it say only "expected value at line L column C"; the field
/// before that place is named, with the value found there.
pub fn serde_json_words(text: &str, e: &serde_json::Error) -> String {
    let message = e.to_string();
    if !message.starts_with("expected value at line")
        || serde_json::from_str::<serde_json::Value>(text).is_err()
    {
        return message;
    }
    let Some(line) = text.lines().nth(e.line().saturating_sub(1)) else {
        return message;
    };
    let before: String = line.chars().take(e.column().saturating_sub(1)).collect();
    let after: String = line
        .chars()
        .skip(e.column().saturating_sub(1))
        .take_while(|c| !matches!(c, ',' | '}' | ']') && !c.is_whitespace())
        .collect();
    // The last `"key":` before the place.
    let key = before.rfind(':').and_then(|colon| {
        let head = before[..colon].trim_end().strip_suffix('"')?;
        let open = head.rfind('"')?;
        Some(head[open + 1..].to_string())
    });
    let found = match after.chars().next() {
        Some('[') => "a list".to_string(),
        Some('{') => "an object".to_string(),
        _ => format!("`{}`", user_text(&after)),
    };
    match key {
        Some(k) => format!(
            "`{}` must be one of its names, as text in quotes, not {found} at line {} column {}",
            user_text(&k),
            e.line(),
            e.column()
        ),
        None => message,
    }
}
