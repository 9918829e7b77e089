//! A request as the command line that asks for it: what a report's "reproduce" line is, written
//! from the very options the review ran, so the line cannot drift from the run.

use serde::Serialize;
use serde_json::Value;

/// An analysis' options in its command's flag names and units (the `*Request` structs).
pub trait Request: Serialize + Default {
    /// The `stagesim` subcommand that takes these flags.
    const COMMAND: &'static str;
    /// Flags the command line requires (written even at their default value), as field names.
    const REQUIRED: &'static [&'static str] = &[];
}

macro_rules! requests {
    ($($ty:ty => $cmd:literal $(, required $($req:literal),+)?;)+) => {
        $(impl Request for $ty {
            const COMMAND: &'static str = $cmd;
            $(const REQUIRED: &'static [&'static str] = &[$($req),+];)?
        })+
    };
}

requests! {
    super::mission::MissionRequest => "mission";
    super::escape::EscapeRequest => "escape";
    // `--after-h` and `--thrust-factor` have no default on the command line.
    super::degrade::DegradeRequest => "degrade", required "after_h", "thrust_factor";
    super::fuse::FuseRequest => "fuse";
    super::simulate::SimulateRequest => "simulate";
    super::eject::EjectRequest => "eject";
    super::study::StudyRequest => "study";
    super::modes::ModesRequest => "modes";
    super::nea::NeaRequest => "nea";
    super::mjcf::MjcfRequest => "mjcf";
    crate::synthesis::SynthesisRequest => "design";
}

/// `COMMAND --flag value ...`: the flags of `r` that differ from the command's defaults, and
/// the required ones, in the request's field order. A field `mc_samples` is `--mc-samples`; a
/// `true` flag is written bare; a list repeats its flag (what clap takes with or without a
/// delimiter).
pub fn command_line<R: Request>(r: &R) -> String {
    let (Ok(Value::Object(given)), Ok(Value::Object(default))) =
        (serde_json::to_value(r), serde_json::to_value(R::default()))
    else {
        // Every request serialises to an object (a test runs them all).
        return R::COMMAND.to_string();
    };
    let mut line = R::COMMAND.to_string();
    for (name, value) in &given {
        if default.get(name) == Some(value) && !R::REQUIRED.contains(&name.as_str()) {
            continue;
        }
        let flag = format!(" --{}", name.replace('_', "-"));
        match value {
            Value::Bool(true) => line.push_str(&flag),
            // A `false` that is not the default, or an unset option: no flag says it.
            Value::Bool(false) | Value::Null => {}
            Value::Array(items) => {
                for item in items {
                    line.push_str(&flag);
                    line.push(' ');
                    line.push_str(&word(item));
                }
            }
            v => {
                line.push_str(&flag);
                line.push(' ');
                line.push_str(&word(v));
            }
        }
    }
    line
}

/// One value as a shell word (quoted when it holds anything but plain characters).
fn word(v: &Value) -> String {
    let s = match v {
        Value::String(s) => s.clone(),
        v => v.to_string(),
    };
    if !s.is_empty()
        && s.chars().all(|c| {
            c.is_ascii_alphanumeric() || matches!(c, '.' | '-' | '+' | '_' | ':' | '=' | ',')
        })
    {
        s
    } else {
        format!("'{}'", s.replace('\'', r"'\''"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::degrade::DegradeRequest;
    use crate::analysis::mission::MissionRequest;

    #[test]
    fn defaults_write_the_bare_command_and_required_flags() {
        assert_eq!(command_line(&MissionRequest::default()), "mission");
        assert_eq!(
            command_line(&DegradeRequest::default()),
            "degrade --after-h 100.0 --thrust-factor 0.75"
        );
    }

    #[test]
    fn changed_flags_are_written_in_field_order() {
        let r = MissionRequest { seed: 7, no_fuel: true, mc_samples: 500, ..Default::default() };
        assert_eq!(command_line(&r), "mission --mc-samples 500 --seed 7 --no-fuel");
        let d = DegradeRequest { previous_h: vec![10.0, 20.5], ..Default::default() };
        assert_eq!(
            command_line(&d),
            "degrade --after-h 100.0 --thrust-factor 0.75 --previous-h 10.0 --previous-h 20.5"
        );
    }

    #[test]
    fn words_with_spaces_are_quoted() {
        assert_eq!(word(&Value::String("a b".into())), "'a b'");
        assert_eq!(word(&Value::String("it's".into())), r"'it'\''s'");
        assert_eq!(word(&serde_json::json!(1e-10)), "1e-10");
    }
}
