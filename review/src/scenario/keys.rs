//! Partial scenarios and `--set` overrides: the user's tables laid over the embedded default,
//! key by key, with every unknown key named (and a hint when it is a known key in another unit).

use super::{DEFAULT_TOML, Problem, ScenarioError};
use std::fmt;
use std::str::FromStr;

/// Unit suffixes of scenario keys, longest first, with the unit they stand for. A key is its
/// stem plus one of these (`thrust_mn` = stem `thrust`, unit mN).
const UNIT_SUFFIXES: &[(&str, &str)] = &[
    ("_n_per_m", "N/m"),
    ("_m3_s2", "m^3/s^2"),
    ("_deg_s", "deg/s"),
    ("_m_s", "m/s"),
    ("_litres", "litres"),
    ("_mohm", "mOhm"),
    ("_ohm", "Ohm"),
    ("_days", "days"),
    ("_mn", "mN"),
    ("_kg", "kg"),
    ("_mm", "mm"),
    ("_km", "km"),
    ("_hz", "Hz"),
    ("_ms", "ms"),
    ("_cm", "cm"),
    ("_um", "um"),
    ("_us", "us"),
    ("_kw", "kW"),
    ("_mw", "mW"),
    ("_deg", "deg"),
    ("_rad", "rad"),
    ("_n", "N"),
    ("_g", "g"),
    ("_h", "h"),
    ("_s", "s"),
    ("_m", "m"),
    ("_v", "V"),
    ("_f", "F"),
    ("_w", "W"),
    ("_u", "U"),
    ("_d", "days"),
];

/// A key without its unit suffix, and the unit (if it has one).
fn stem(key: &str) -> (&str, Option<&'static str>) {
    for (suffix, unit) in UNIT_SUFFIXES {
        if let Some(s) = key.strip_suffix(suffix)
            && !s.is_empty()
        {
            return (s, Some(unit));
        }
    }
    (key, None)
}

/// The default scenario as a TOML table (the full key set).
fn default_table() -> toml::Table {
    toml::from_str(DEFAULT_TOML).expect("the embedded default scenario is TOML (tested)")
}

/// What to say about `key`, unknown in `section` whose known keys are `known`.
fn unknown_key_hint(key: &str, known: &toml::Table) -> String {
    let (s, _) = stem(key);
    let same_stem: Vec<String> = known
        .keys()
        .filter(|k| stem(k).0 == s)
        .map(|k| match stem(k).1 {
            Some(unit) => format!("{k} ({unit})"),
            None => k.clone(),
        })
        .collect();
    let mut listed: Vec<&str> = known.keys().map(String::as_str).collect();
    if known.contains_key("dry_mass_kg") {
        listed.push("fuel_mass_kg");
        listed.sort_unstable();
    }
    if same_stem.is_empty() {
        format!("unknown key; accepted: {}", listed.join(", "))
    } else {
        format!(
            "unknown key: did you mean {}? (units are in the key names)",
            same_stem.join(" or ")
        )
    }
}

/// Lays `user` over the embedded default: every table and key the user gives replaces the
/// default's, the rest stays. Every key or table the default does not have is a problem (all are
/// reported at once); a value of the wrong type is left for the typed parse to name.
pub fn overlay(user: toml::Table) -> Result<toml::Table, ScenarioError> {
    let mut merged = default_table();
    let mut problems = Vec::new();
    let sections: Vec<String> = merged.keys().cloned().collect();
    for (section, value) in user {
        let Some(toml::Value::Table(base)) = merged.get_mut(&section) else {
            problems.push(Problem {
                key: section.clone(),
                value: "(table)".into(),
                accepted: format!("unknown section; accepted: {}", sections.join(", ")),
            });
            continue;
        };
        let toml::Value::Table(entries) = value else {
            problems.push(Problem {
                key: section.clone(),
                value: value.to_string(),
                accepted: format!("must be a table `[{section}]` of keys"),
            });
            continue;
        };
        for (key, v) in entries {
            if base.contains_key(&key) || is_optional_key(&section, &key) {
                base.insert(key, v);
            } else {
                problems.push(Problem {
                    key: format!("{section}.{key}"),
                    value: v.to_string(),
                    accepted: unknown_key_hint(&key, base),
                });
            }
        }
    }
    if problems.is_empty() { Ok(merged) } else { Err(ScenarioError::Invalid(problems)) }
}

/// Keys the format accepts that the default leaves out (commented in the default file).
fn is_optional_key(section: &str, key: &str) -> bool {
    matches!((section, key), ("stages", "fuel_mass_kg"))
}

/// One `--set section.key=value` override. The value is TOML (`0.5`, `"series"`, `true`,
/// `"auto"`); a bare word that is not TOML is taken as a string (`--set staging.wire_topology=series`).
#[derive(Debug, Clone, PartialEq)]
pub struct Override {
    /// Scenario table, e.g. `thruster`.
    pub section: String,
    /// Key in that table, e.g. `throttle`.
    pub key: String,
    /// The value to put there.
    pub value: toml::Value,
}

impl Override {
    /// Puts the value into the user's table (the overlay then checks the key exists).
    pub fn apply(&self, user: &mut toml::Table) {
        let entry = user
            .entry(self.section.clone())
            .or_insert_with(|| toml::Value::Table(toml::Table::new()));
        if let toml::Value::Table(t) = entry {
            t.insert(self.key.clone(), self.value.clone());
        }
    }
}

impl fmt::Display for Override {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}.{}={}", self.section, self.key, self.value)
    }
}

/// Why a `--set` argument was not understood.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("--set {given:?}: {why}; expected section.key=value, e.g. thruster.throttle=0.5")]
pub struct OverrideError {
    /// The argument as given.
    pub given: String,
    /// What is wrong with it.
    pub why: &'static str,
}

impl FromStr for Override {
    type Err = OverrideError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let err = |why| OverrideError { given: s.to_string(), why };
        let (path, raw) = s.split_once('=').ok_or_else(|| err("no `=`"))?;
        let (section, key) = path.trim().split_once('.').ok_or_else(|| err("no `.` in the key"))?;
        if section.is_empty() || key.is_empty() || key.contains('.') {
            return Err(err("the key must be exactly section.key"));
        }
        let raw = raw.trim();
        if raw.is_empty() {
            return Err(err("no value after `=`"));
        }
        let value = toml::from_str::<toml::Table>(&format!("v = {raw}"))
            .ok()
            .and_then(|mut t| t.remove("v"))
            .unwrap_or_else(|| toml::Value::String(raw.to_string()));
        Ok(Override { section: section.to_string(), key: key.to_string(), value })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stems_strip_the_unit() {
        assert_eq!(stem("thrust_mn"), ("thrust", Some("mN")));
        assert_eq!(stem("thrust_n"), ("thrust", Some("N")));
        assert_eq!(stem("stiffness_n_per_m"), ("stiffness", Some("N/m")));
        assert_eq!(stem("count"), ("count", None));
        assert_eq!(stem("height_cm"), ("height", Some("cm")));
    }

    #[test]
    fn override_values_are_toml_or_bare_words() {
        let o: Override = "thruster.throttle=0.5".parse().unwrap();
        assert_eq!((o.section.as_str(), o.key.as_str()), ("thruster", "throttle"));
        assert_eq!(o.value, toml::Value::Float(0.5));
        let o: Override = "staging.wire_topology=series".parse().unwrap();
        assert_eq!(o.value, toml::Value::String("series".into()));
        let o: Override = "stages.count=\"auto\"".parse().unwrap();
        assert_eq!(o.value, toml::Value::String("auto".into()));
        let o: Override = "orbit.enabled=false".parse().unwrap();
        assert_eq!(o.value, toml::Value::Boolean(false));
        for bad in ["throttle=0.5", "thruster.throttle", "thruster.throttle=", "a.b.c=1"] {
            let e = bad.parse::<Override>().unwrap_err();
            assert!(e.to_string().contains("expected section.key=value"), "{e}");
        }
    }
}
