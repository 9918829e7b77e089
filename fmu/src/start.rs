//! Start values carried in the FMU's `resources/` folder (issue 23): `stagesim ssp` packages the
//! reviewed design as an FMU whose modelDescription.xml declares the design's parameter values as
//! start values, and writes the same values into `resources/start-values.txt`, which
//! `fmi2Instantiate` reads. So every importer runs the reviewed design from the start values
//! alone, also those that cannot set Enumeration variables (libcosim ignores them: the staging
//! policy, wire material, topology and pointing law would otherwise stay at the defaults).
//!
//! The file is text, one `name = value` line per parameter (`#` starts a comment): reals and
//! integers as numbers, booleans as `true`/`false`, enumerations by item name. Each value is
//! checked against its row of the variable table, as `fmi2Set*` would check it.

use crate::vars::{self, Access, Causality, Kind, VARIABLES, Variable};
use staging::model::Parameters;
use std::path::PathBuf;

/// The file's name in the FMU's `resources/` folder.
pub const FILE: &str = "start-values.txt";

/// Every parameter row of the table with its value in `p` (the table's f64 form), in table order.
pub fn values(p: &Parameters) -> impl Iterator<Item = (&'static Variable, f64)> + '_ {
    VARIABLES.iter().filter_map(move |v| match v.access {
        Access::Param { get, .. } => Some((v, get(p))),
        _ => None,
    })
}

/// The file for parameters `p`: every parameter row of the table, in table order.
pub fn write(p: &Parameters) -> String {
    let mut s = String::from(
        "# Start values of this FMU's parameters (the design stagesim reviewed), read by\n\
         # fmi2Instantiate; modelDescription.xml declares the same values.\n",
    );
    for (v, x) in values(p) {
        s.push_str(&format!("{} = {}\n", v.name, text(v, x)));
    }
    s
}

/// A parameter's value `x` (the table's f64 form) as the file writes it: reals in their
/// shortest round-trip form, integers, `true`/`false`, enumerations by item name.
pub fn text(v: &Variable, x: f64) -> String {
    match v.kind {
        Kind::Real => vars::real_text(x),
        Kind::Integer => format!("{}", x as i64),
        Kind::Boolean => (x != 0.0).to_string(),
        Kind::Enumeration(t) => {
            t.items().nth((x as usize).saturating_sub(1)).map_or(String::new(), |i| i.0.into())
        }
    }
}

/// The parameters the file gives: the defaults ([`vars::default_parameters`]) with each line
/// applied.
///
/// # Errors
/// A message naming the line, the variable and what is accepted: an unknown or non-parameter
/// name, a value given twice, or a value its row refuses.
pub fn parse(file: &str) -> Result<Parameters, String> {
    let mut p = vars::default_parameters();
    let mut seen = Vec::new();
    for (i, raw) in file.lines().enumerate() {
        let line = raw.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        let at = || format!("{FILE} line {}", i + 1);
        let (name, value) = line
            .split_once('=')
            .map(|(n, v)| (n.trim(), v.trim()))
            .ok_or_else(|| format!("{}: `{line}` is not `name = value`", at()))?;
        let var = VARIABLES
            .iter()
            .find(|v| v.name == name && v.causality == Causality::Parameter)
            .ok_or_else(|| format!("{}: `{name}` is not a parameter of this FMU", at()))?;
        if seen.contains(&name) {
            return Err(format!("{}: `{name}` is given twice", at()));
        }
        seen.push(name);
        let x = number(var, value)
            .ok_or_else(|| format!("{}: {name} = `{value}` is not {}", at(), accepted(var)))?;
        vars::check(var, x).map_err(|e| format!("{}: {e}", at()))?;
        if let Access::Param { set, .. } = var.access {
            set(&mut p, x);
        }
    }
    Ok(p)
}

/// What a value of `var` looks like, in words.
fn accepted(var: &Variable) -> String {
    match var.kind {
        Kind::Real => "a number".into(),
        Kind::Integer => "a whole number".into(),
        Kind::Boolean => "true or false".into(),
        Kind::Enumeration(t) => {
            format!("one of {}", t.items().map(|i| i.0).collect::<Vec<_>>().join(", "))
        }
    }
}

/// The value of a line as the table's number (see [`vars::Access`]).
fn number(var: &Variable, value: &str) -> Option<f64> {
    match var.kind {
        Kind::Real | Kind::Integer => value.parse::<f64>().ok(),
        Kind::Boolean => match value {
            "true" => Some(1.0),
            "false" => Some(0.0),
            _ => None,
        },
        Kind::Enumeration(t) => t.items().position(|i| i.0 == value).map(|k| (k + 1) as f64),
    }
}

/// The folder a `fmuResourceLocation` URI names (`file:///abs/path`, `file:/abs/path` or
/// `file://localhost/abs/path`, percent-encoded), or `None` for another scheme.
pub fn resource_dir(location: &str) -> Option<PathBuf> {
    let rest = location.strip_prefix("file:")?;
    let path = if let Some(r) = rest.strip_prefix("//") {
        // An authority: empty or localhost.
        let slash = r.find('/')?;
        let host = &r[..slash];
        if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
            return None;
        }
        &r[slash..]
    } else {
        rest
    };
    let decoded = percent_encoding::percent_decode_str(path).decode_utf8().ok()?;
    Some(PathBuf::from(decoded.into_owned()))
}

/// The start values in the resources folder at `location`, if the FMU carries them.
///
/// # Errors
/// When the file is there but cannot be read or parsed.
pub fn load(location: Option<&str>) -> Result<Option<Parameters>, String> {
    let Some(dir) = location.and_then(resource_dir) else {
        return Ok(None);
    };
    let path = dir.join(FILE);
    if !path.is_file() {
        return Ok(None);
    }
    let text =
        std::fs::read_to_string(&path).map_err(|e| format!("reading {}: {e}", path.display()))?;
    parse(&text).map(Some)
}

#[cfg(test)]
mod tests {
    use super::*;
    use staging::model::{Policy, Topology};

    #[test]
    fn the_file_round_trips_every_parameter() {
        let p = Parameters {
            policy: Policy::HoldAndEject,
            wire_topology: Topology::Series,
            wires_per_stage: 1,
            stage_count: 5,
            orbit_enabled: false,
            thrust: 1.234_567_890_123e-3,
            ..vars::default_parameters()
        };
        assert_eq!(parse(&write(&p)).unwrap(), p);
        assert_eq!(parse("").unwrap(), vars::default_parameters());
    }

    #[test]
    fn bad_lines_are_named() {
        let e = parse("stage.count = 0\n").unwrap_err();
        assert!(e.contains("line 1") && e.contains("stage.count") && e.contains("[1, 100]"), "{e}");
        let e = parse("\n# c\nstaging.policy = sometimes\n").unwrap_err();
        assert!(e.contains("line 3") && e.contains("holdAndEject"), "{e}");
        let e = parse("mass = 3").unwrap_err();
        assert!(e.contains("not a parameter"), "{e}");
        let e = parse("orbit.enabled = yes").unwrap_err();
        assert!(e.contains("true or false"), "{e}");
        let e = parse("stage.count = 3\nstage.count = 4").unwrap_err();
        assert!(e.contains("twice"), "{e}");
        assert!(parse("stage.count").unwrap_err().contains("name = value"));
    }

    #[test]
    fn resource_locations_are_file_uris() {
        let want = Some(PathBuf::from("/tmp/a b/resources"));
        assert_eq!(resource_dir("file:///tmp/a%20b/resources"), want);
        assert_eq!(resource_dir("file:/tmp/a%20b/resources"), want);
        assert_eq!(resource_dir("file://localhost/tmp/a%20b/resources"), want);
        assert_eq!(resource_dir("file://server/share"), None);
        assert_eq!(resource_dir("http://x/y"), None);
        assert_eq!(load(Some("file:///nonexistent/folder")).unwrap(), None);
        assert_eq!(load(None).unwrap(), None);
    }
}
