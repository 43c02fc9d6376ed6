//! The one error type of the core: every failure a user can cause (bad scenario field, bad
//! hull file, a ship that cannot float, an integrator that cannot proceed) as a variant with
//! a one-line message naming what is wrong. Depends on: `integrate` (its error is wrapped).

use thiserror::Error;

/// Result with the crate's [`Error`].
pub type Result<T> = std::result::Result<T, Error>;

/// Everything that can go wrong in heelwave, each with a one-line message for the user.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum Error {
    /// A scenario field outside its physical range: names the field, the value and the range.
    #[error("scenario field `{field}` = {value}: {reason}")]
    InvalidField {
        /// Dotted path of the field, e.g. `loading.kg_m`.
        field: String,
        /// The offending value as the user wrote it.
        value: String,
        /// What is allowed.
        reason: String,
    },
    /// A command-line option outside its range or not in its form: names the option (and the
    /// request field it sets), the value and what is allowed.
    #[error("option `{option}` = {value}: {reason}")]
    InvalidOption {
        /// The option as typed, e.g. `--crest`, with the request field in parentheses when
        /// the check is the request's, e.g. `--crest (crest.to)`.
        option: String,
        /// The offending value.
        value: String,
        /// What is allowed.
        reason: String,
    },
    /// The scenario document itself cannot be read (syntax, unknown field, wrong type).
    #[error("scenario: {0}")]
    Scenario(String),
    /// A hull file that cannot be parsed.
    #[error("hull file {name}: {reason}")]
    HullFormat {
        /// File or hull name.
        name: String,
        /// What is wrong, where.
        reason: String,
    },
    /// A hull mesh that parses but is not a closed, outward-oriented, non-degenerate surface.
    #[error("hull {name}: {reason}")]
    HullGeometry {
        /// File or hull name.
        name: String,
        /// What is wrong.
        reason: String,
    },
    /// An unknown built-in hull name.
    #[error("unknown hull `{0}`: built-in hulls are {1}; or give a path to an STL, GDF or .hull.json file")]
    UnknownHull(String, String),
    /// The loading cannot be balanced (too heavy, G above the deck, no equilibrium found).
    #[error("loading: {0}")]
    Loading(String),
    /// A numerical procedure failed to converge.
    #[error("{0}")]
    NoConvergence(String),
    /// The time integrator could not proceed.
    #[error(transparent)]
    Integrate(#[from] crate::integrate::IntegrateError),
    /// Reading a file failed (CLI only).
    #[error("{0}")]
    Io(String),
    /// A time-domain run left the range the model describes (heave, pitch or surge running
    /// away, a state that is no longer finite, a start-up that did not settle): the time and
    /// the state that blew up, never reported as a capsize.
    #[error("the run diverged: {0}")]
    Diverged(String),
    /// A command would cost more work than the budget allows (`budget`): the fields that set
    /// the cost, the estimate and the limit.
    #[error("too much work: {0}")]
    TooMuchWork(String),
}

impl Error {
    /// Shorthand for [`Error::InvalidField`]. The value is shown as [`shown_value`] does (a
    /// number short, text cleaned and cut), so a 1e300 is not printed with 301 digits.
    pub fn field(field: &str, value: impl std::fmt::Display, reason: impl Into<String>) -> Self {
        Error::InvalidField {
            field: field.to_string(),
            value: shown_value(&value.to_string()),
            reason: reason.into(),
        }
    }

    /// The error of a scenario document that serde cannot read, its message made safe: every
    /// quoted part (serde quotes the user's field names and values in backticks) cleaned and
    /// cut by [`user_text`], the rest cleaned of control characters.
    pub fn scenario(message: &str) -> Self {
        Error::Scenario(quoted_user_text(&serde_words(message)))
    }

    /// Shorthand for [`Error::InvalidOption`].
    pub fn option(option: &str, value: impl std::fmt::Display, reason: impl Into<String>) -> Self {
        Error::InvalidOption {
            option: option.to_string(),
            value: shown_value(&value.to_string()),
            reason: reason.into(),
        }
    }

    /// The same error said of the command-line option that set the field: an
    /// [`Error::InvalidField`] of a request (`crest.to`, `heel_max_deg`) becomes an
    /// [`Error::InvalidOption`] naming `option` and the field; other errors are unchanged.
    pub fn for_option(self, option: &str) -> Self {
        match self {
            Error::InvalidField {
                field,
                value,
                reason,
            } => Error::InvalidOption {
                option: format!("{option} ({field})"),
                value,
                reason,
            },
            other => other,
        }
    }
}

/// Most characters of user text (a name, a path, a line of a file) echoed in a message.
pub const MAX_ECHO_CHARS: usize = 80;

/// User text made safe to put in a one-line message: every control or invisible formatting
/// character (ANSI escapes, line breaks, tabs, bidirectional overrides, zero-width marks) is
/// replaced by `�`, so nothing a file or a field holds can move the cursor, colour the
/// terminal, split the message over two lines or reorder what it shows; text longer than
/// [`MAX_ECHO_CHARS`] characters is cut there and ends in `…` (a 50 MB name is not echoed).
/// Every message that quotes what the user wrote goes through this helper.
pub fn user_text(text: &str) -> String {
    let mut out: String = text
        .chars()
        .take(MAX_ECHO_CHARS)
        .map(|c| if hidden(c) { '\u{fffd}' } else { c })
        .collect();
    if text.chars().nth(MAX_ECHO_CHARS).is_some() {
        out.push('…');
    }
    out
}

/// Whether a character would move the cursor, colour the terminal, break the line or
/// reorder what a message shows (control, bidirectional and zero-width characters).
fn hidden(c: char) -> bool {
    c.is_control()
        || matches!(c, '\u{200b}'..='\u{200f}' | '\u{2028}'..='\u{202e}' | '\u{2060}'..='\u{2069}' | '\u{feff}')
}

/// A value for a message: a number as [`shown_number`] gives it when its text is long
/// (`1e300` instead of 301 digits; short numbers keep the user's spelling), other text as
/// [`user_text`] gives it.
pub fn shown_value(text: &str) -> String {
    match text.trim().parse::<f64>() {
        Ok(x) if text.len() > 12 => shown_number(x),
        _ => user_text(text),
    }
}

/// A message that quotes user text between backticks (serde's style): each quoted part
/// through [`user_text`], the text between them cleaned of control characters, the whole at
/// most 600 characters.
pub fn quoted_user_text(message: &str) -> String {
    let clean = |t: &str| -> String {
        t.chars()
            .map(|c| if hidden(c) { '\u{fffd}' } else { c })
            .collect()
    };
    let mut out = String::new();
    for (i, part) in message.split('`').enumerate() {
        if i > 0 {
            out.push('`');
        }
        if i % 2 == 1 {
            out += &user_text(part);
        } else {
            out += &clean(part);
        }
    }
    if out.chars().count() > 600 {
        out = out.chars().take(600).collect::<String>() + "…";
    }
    out
}

/// A serde message with the Rust type it expected said in words: `expected usize` is
/// `expected a whole number (0 or more)`, `expected f64` `expected a number`, so a message
/// names what the user may write, not a type of the code.
pub fn serde_words(message: &str) -> String {
    const WORDS: [(&str, &str); 12] = [
        ("usize", "a whole number (0 or more)"),
        ("u64", "a whole number (0 or more)"),
        ("u32", "a whole number from 0 to 4294967295"),
        ("u16", "a whole number from 0 to 65535"),
        ("u8", "a whole number from 0 to 255"),
        ("isize", "a whole number"),
        ("i64", "a whole number"),
        ("i32", "a whole number from -2147483648 to 2147483647"),
        ("i16", "a whole number from -32768 to 32767"),
        ("i8", "a whole number from -128 to 127"),
        ("f64", "a number"),
        ("f32", "a number"),
    ];
    let mut out = struct_words(message);
    for (rust, words) in WORDS {
        let from = format!("expected {rust}");
        let mut at = 0;
        while let Some(i) = out[at..].find(&from).map(|i| i + at) {
            let end = i + from.len();
            if out[end..].starts_with(|c: char| c.is_alphanumeric() || c == '_') {
                at = end;
                continue;
            }
            let to = format!("expected {words}");
            out.replace_range(i..end, &to);
            at = i + to.len();
        }
    }
    out
}

/// serde's `expected struct Name` (and `expected struct Name with 10 elements`) said as
/// what the user may write: an object with named fields.
fn struct_words(message: &str) -> String {
    let mut out = String::new();
    let mut rest = message;
    while let Some(i) = rest.find("expected struct ") {
        out += &rest[..i];
        let after = &rest[i + "expected struct ".len()..];
        let name_end = after
            .find(|c: char| !(c.is_alphanumeric() || c == '_'))
            .unwrap_or(after.len());
        let mut tail = &after[name_end..];
        if let Some(t) = tail.strip_prefix(" with ") {
            if let Some(k) = t.find(" elements") {
                if t[..k].chars().all(|c| c.is_ascii_digit()) {
                    tail = &t[k + " elements".len()..];
                }
            }
        }
        out += "expected an object with named fields (`{\"name\": value, …}`)";
        rest = tail;
    }
    out + rest
}

/// A number in words of an output (a cause, a hull's name): its shortest round-trip digits,
/// as Rust's `{}` gives them between 10⁻⁵ and 10¹⁶ (so ordinary numbers read as before:
/// `0.45`, `142`), in exponent form outside (`1e-320`, not a 330-digit decimal: `{}` never
/// uses an exponent). NaN and infinities by name.
pub fn round_trip(x: f64) -> String {
    let a = x.abs();
    if a != 0.0 && a.is_finite() && !(1e-5..1e16).contains(&a) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

/// A number for a message: up to 6 significant digits, in exponent form outside
/// 10⁻³…10⁶ (so 1e300 prints as `1e300`, not as 301 digits); NaN and infinities by name.
pub fn shown_number(x: f64) -> String {
    if !x.is_finite() {
        return format!("{x}");
    }
    let a = x.abs();
    if a != 0.0 && !(1e-3..1e6).contains(&a) {
        let s = format!("{x:.5e}");
        // Trim trailing zeros of the mantissa: 1.50000e300 → 1.5e300.
        match s.split_once('e') {
            Some((m, e)) if m.contains('.') => {
                format!("{}e{e}", m.trim_end_matches('0').trim_end_matches('.'))
            }
            _ => s,
        }
    } else {
        let digits = if a == 0.0 {
            0
        } else {
            (5 - a.log10().floor() as i32).max(0) as usize
        };
        let s = format!("{x:.digits$}");
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            s
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rust_types_are_said_in_words() {
        assert_eq!(
            serde_words("invalid value: integer `-1`, expected usize at line 1"),
            "invalid value: integer `-1`, expected a whole number (0 or more) at line 1"
        );
        assert_eq!(
            serde_words("invalid type: string \"a\", expected f64"),
            "invalid type: string \"a\", expected a number"
        );
        assert_eq!(
            serde_words("invalid type: integer `5`, expected struct HeelingCause at line 1"),
            "invalid type: integer `5`, expected an object with named fields (`{\"name\": value, …}`) at line 1"
        );
        assert_eq!(
            serde_words("invalid length 0, expected struct HullSpec with 10 elements at line 1"),
            "invalid length 0, expected an object with named fields (`{\"name\": value, …}`) at line 1"
        );
        // Not a type name: left alone.
        assert_eq!(serde_words("expected u8x"), "expected u8x");
    }

    #[test]
    fn numbers_in_words_are_short_and_round_trip() {
        assert_eq!(round_trip(1e-320), "1e-320");
        assert_eq!(round_trip(1e300), "1e300");
        assert_eq!(round_trip(0.45), "0.45");
        assert_eq!(round_trip(142.0), "142");
        assert_eq!(round_trip(0.0), "0");
        assert_eq!(round_trip(-2.5e-7), "-2.5e-7");
        for x in [1e-320, 5e-324, 1.7976931348623157e308, 0.1 + 0.2, -3.0e-6] {
            assert_eq!(round_trip(x).parse::<f64>().unwrap(), x);
        }
    }
}
