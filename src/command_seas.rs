//! Which seas each command runs in: still water, a regular wave, an irregular sea state. One
//! table, read by the commands' own checks ([`check`], called by `api` on the resolved
//! inputs) and by the page through the WebAssembly door (`commandSeas()`), so that the page
//! disables a button before the core would refuse its case, from the same knowledge.
//! A command that needs a regular wave (the quasi-static GM in the wave and what is built on
//! it) or a crest position (the crest sweep) has nothing to stand on in a sea state, where the
//! crest at any instant is a matter of chance; the statistics of a sea state need one.
//! Depends on: serde (the table's names), `inputs`, `error`.

use crate::inputs::Inputs;
use crate::{Error, Result};
use serde::Serialize;

/// The seas one command runs in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct CommandSeas {
    /// The command's name, as the command line and `estimateCost` spell it.
    pub command: &'static str,
    /// Runs in still water (no `wave`, no `sea_state`).
    pub still_water: bool,
    /// Runs in a regular `wave`.
    pub regular_wave: bool,
    /// Runs in an irregular `sea_state`.
    pub sea_state: bool,
}

const fn seas(command: &'static str, still: bool, wave: bool, sea: bool) -> CommandSeas {
    CommandSeas {
        command,
        still_water: still,
        regular_wave: wave,
        sea_state: sea,
    }
}

/// Every scenario command and the seas it runs in. The statics (`hydrostatics`, `gz`,
/// `heeling`, `criteria`) do not look at the sea; `coefficients` and `rao` take only its
/// heading; `criteria`'s time-domain weather run is in still water and the regular wave
/// (in a sea state it runs in still water only and says so).
pub const COMMAND_SEAS: &[CommandSeas] = &[
    seas("hydrostatics", true, true, true),
    seas("gz", true, true, true),
    seas("heeling", true, true, true),
    seas("criteria", true, true, true),
    seas("simulate", true, true, true),
    seas("spectrum", true, true, true),
    seas("sweep", true, true, false),
    seas("sweep-positions", true, true, false),
    seas("gm-wave", false, true, false),
    seas("gz-wave", false, true, false),
    seas("mathieu", false, true, false),
    seas("coefficients", true, true, true),
    seas("rao", true, true, true),
    seas("probability", false, false, true),
    seas("roll-stats", false, false, true),
];

/// The seas of `command`, or `None` for a name not in the table.
pub fn of(command: &str) -> Option<&'static CommandSeas> {
    COMMAND_SEAS.iter().find(|c| c.command == command)
}

/// An error in the user's words when `command` does not run in the sea of `inputs`; `what`
/// names the command in the message ("sweep", "the Mathieu chart"). A command not in the
/// table runs anywhere.
pub fn check(command: &str, what: &str, inputs: &Inputs) -> Result<()> {
    let Some(c) = of(command) else {
        return Ok(());
    };
    let (sea, wave) = (inputs.sea.is_some(), inputs.wave.is_some());
    if sea && !c.sea_state {
        return Err(Error::field(
            "sea_state",
            "{…}",
            format!(
                "{what} runs in a regular wave{}; in an irregular sea use simulate, probability or roll-stats",
                if c.still_water { " or still water" } else { " only" }
            ),
        ));
    }
    if !sea && !wave && !c.still_water && c.regular_wave {
        return Err(Error::field(
            "wave",
            "null",
            format!("{what} needs a wave: give wave.omega_rad_s and its height or steepness"),
        ));
    }
    if !sea && ((wave && !c.regular_wave) || (!wave && !c.still_water)) {
        return Err(Error::field(
            "sea_state",
            "null",
            format!("{what} needs an irregular sea: give sea_state (spectrum, hs_m, tp_s, seed)"),
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_command_runs_somewhere_and_names_are_unique() {
        for (i, c) in COMMAND_SEAS.iter().enumerate() {
            assert!(c.still_water || c.regular_wave || c.sea_state, "{c:?}");
            assert!(
                COMMAND_SEAS[..i].iter().all(|d| d.command != c.command),
                "{} twice",
                c.command
            );
        }
        assert_eq!(of("sweep").map(|c| c.sea_state), Some(false));
        assert!(of("no-such-command").is_none());
    }
}
