//! Helpers the integration tests share (each test file takes them with `mod common;`).
#![allow(dead_code)]

/// JSON text without the white space outside its strings: the command line's pretty output
/// in one line, its numbers untouched (not parsed and printed again).
pub fn compact(pretty: &str) -> String {
    let (mut out, mut in_string, mut escaped) = (String::new(), false, false);
    for c in pretty.chars() {
        if in_string {
            out.push(c);
            match (escaped, c) {
                (true, _) => escaped = false,
                (false, '\\') => escaped = true,
                (false, '"') => in_string = false,
                _ => {}
            }
        } else if c == '"' {
            in_string = true;
            out.push(c);
        } else if !c.is_whitespace() {
            out.push(c);
        }
    }
    out
}
