//! One entry point for callers outside Rust (the Python package): an analysis by its command
//! name, options as a JSON object with the command's flag names (`--mc-samples` is
//! `mc_samples`), the typed result as JSON. Each analysis is the same request struct and
//! function the `stagesim` command calls, so its numbers equal the command's `--json`.

use crate::analysis::{degrade, eject, escape, fuse, mission, mjcf, modes, nea, simulate, study};
use crate::synthesis::{SynthesisError, SynthesisRequest};
use crate::{Design, DesignError};
use serde::de::DeserializeOwned;
use serde_json::Value;

/// The analyses [`analyse`] runs, by the `stagesim` subcommand that prints them.
pub const ANALYSES: [&str; 11] = [
    "mission", "degrade", "fuse", "modes", "escape", "eject", "study", "simulate", "nea", "mjcf",
    "design",
];

/// Inputs a command line takes as files, given as text (the library reads no files).
#[derive(Debug, Clone, Copy, Default)]
pub struct Files<'a> {
    /// `modes --psd`: the launch PSD table and its name.
    pub psd: Option<(&'a str, &'a str)>,
    /// `eject --mjcf`: the MJCF and its name.
    pub mjcf: Option<(&'a str, &'a str)>,
}

/// Why [`analyse`] gave no result.
#[derive(Debug, thiserror::Error)]
pub enum ApiError {
    /// No analysis of that name.
    #[error("no analysis `{name}`: expected one of {}", ANALYSES.join(", "))]
    Unknown {
        /// The name given.
        name: String,
    },
    /// The options are not the command's (an unknown name, a wrong type).
    #[error("{analysis} options: {message}")]
    Options {
        /// The analysis.
        analysis: &'static str,
        /// What is wrong, with the accepted names.
        message: String,
    },
    /// A file given to an analysis that takes none.
    #[error("{analysis} takes no {file} file")]
    File {
        /// The analysis.
        analysis: &'static str,
        /// `psd` or `mjcf`.
        file: &'static str,
    },
    /// The analysis refused the design or an option value.
    #[error(transparent)]
    Design(#[from] DesignError),
    /// The design search stopped.
    #[error(transparent)]
    Synthesis(#[from] SynthesisError),
    /// A result that is not representable as JSON.
    #[error("the result as JSON: {0}")]
    Json(#[from] serde_json::Error),
}

fn request<T: DeserializeOwned>(analysis: &'static str, options: &Value) -> Result<T, ApiError> {
    let options =
        if options.is_null() { Value::Object(Default::default()) } else { options.clone() };
    serde_json::from_value(options)
        .map_err(|e| ApiError::Options { analysis, message: e.to_string() })
}

/// Checks that `options` (a JSON object) are options of analysis `name`: the names and types
/// its request takes (the values are checked when it runs).
///
/// # Errors
/// [`ApiError::Unknown`] or [`ApiError::Options`], as [`analyse`] would give them.
pub fn check_options(name: &str, options: &Value) -> Result<(), ApiError> {
    let Some(&analysis) = ANALYSES.iter().find(|a| **a == name) else {
        return Err(ApiError::Unknown { name: name.to_string() });
    };
    match analysis {
        "mission" => request::<mission::MissionRequest>(analysis, options).map(drop),
        "degrade" => request::<degrade::DegradeRequest>(analysis, options).map(drop),
        "fuse" => request::<fuse::FuseRequest>(analysis, options).map(drop),
        "modes" => request::<modes::ModesRequest>(analysis, options).map(drop),
        "escape" => request::<escape::EscapeRequest>(analysis, options).map(drop),
        "eject" => request::<eject::EjectRequest>(analysis, options).map(drop),
        "study" => request::<study::StudyRequest>(analysis, options).map(drop),
        "simulate" => request::<simulate::SimulateRequest>(analysis, options).map(drop),
        "nea" => request::<nea::NeaRequest>(analysis, options).map(drop),
        "mjcf" => request::<mjcf::MjcfRequest>(analysis, options).map(drop),
        "design" => request::<SynthesisRequest>(analysis, options).map(drop),
        _ => Err(ApiError::Unknown { name: name.to_string() }),
    }
}

/// Runs analysis `name` on `d` with `options` (a JSON object of the command's flags; missing
/// ones take the command's defaults) and `files`.
///
/// # Errors
/// [`ApiError`] naming the analysis, option or value that is not accepted, or the analysis'
/// own error.
pub fn analyse(
    name: &str,
    d: &Design,
    options: &Value,
    files: Files<'_>,
) -> Result<Value, ApiError> {
    let Some(&analysis) = ANALYSES.iter().find(|a| **a == name) else {
        return Err(ApiError::Unknown { name: name.to_string() });
    };
    let no_file = |file| Err(ApiError::File { analysis, file });
    if files.psd.is_some() && analysis != "modes" {
        return no_file("psd");
    }
    if files.mjcf.is_some() && analysis != "eject" {
        return no_file("mjcf");
    }
    Ok(match analysis {
        "mission" => {
            serde_json::to_value(request::<mission::MissionRequest>(analysis, options)?.run(d)?)?
        }
        "degrade" => serde_json::to_value(
            request::<degrade::DegradeRequest>(analysis, options)?.run(d, None)?,
        )?,
        "fuse" => {
            let r: fuse::FuseRequest = request(analysis, options)?;
            if r.survey {
                serde_json::to_value(fuse::survey()?)?
            } else {
                serde_json::to_value(r.run(d)?)?
            }
        }
        "modes" => {
            let r: modes::ModesRequest = request(analysis, options)?;
            let psd = match files.psd {
                Some((text, source)) => Some((modes::parse_psd(text, source)?, source.to_string())),
                None => None,
            };
            serde_json::to_value(r.run(d, psd)?)?
        }
        "escape" => {
            serde_json::to_value(request::<escape::EscapeRequest>(analysis, options)?.run(d)?)?
        }
        "eject" => {
            let r: eject::EjectRequest = request(analysis, options)?;
            let mjcf = files.mjcf.map(|(xml, name)| eject::MjcfText { xml, name });
            serde_json::to_value(r.run(d, mjcf, &|_| ())?)?
        }
        "study" => serde_json::to_value(
            request::<study::StudyRequest>(analysis, options)?.run(d, &|_| ())?,
        )?,
        "simulate" => {
            serde_json::to_value(request::<simulate::SimulateRequest>(analysis, options)?.run(d)?)?
        }
        "nea" => serde_json::to_value(nea::nea(d, &request(analysis, options)?)?)?,
        "mjcf" => serde_json::to_value(request::<mjcf::MjcfRequest>(analysis, options)?.run(d)?)?,
        "design" => {
            serde_json::to_value(request::<SynthesisRequest>(analysis, options)?.run(d, &|_| ())?)?
        }
        _ => return Err(ApiError::Unknown { name: name.to_string() }),
    })
}
