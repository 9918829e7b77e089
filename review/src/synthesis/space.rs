//! The search space: the scenario's free design variables as one vector of real coordinates,
//! the form a swarm moves in. A whole number is its value (rounded to the nearest); a positive
//! number is its logarithm (a spring twice as stiff is as far from the start as one half as
//! stiff), and the value is rounded to three significant digits so that the design written out
//! is the design reviewed; a material is the index into its list.

use crate::scenario::{Bound, Kind, Override, Scenario, VARIABLES, Variable};

/// How one free variable maps to its coordinate.
#[derive(Debug, Clone, PartialEq)]
pub enum Dim {
    /// `lo..=hi`, coordinate in `[lo - 1/2, hi + 1/2]`.
    Integer {
        /// Smallest value.
        lo: u32,
        /// Largest value.
        hi: u32,
    },
    /// `lo..=hi`, coordinate `ln x` in `[ln lo, ln hi]`.
    Log {
        /// Smallest value.
        lo: f64,
        /// Largest value.
        hi: f64,
    },
    /// One of the names, coordinate in `[0, n]` (the index is its floor).
    Choice(Vec<String>),
}

/// One free variable.
#[derive(Debug, Clone, PartialEq)]
pub struct Free {
    /// The variable.
    pub var: Variable,
    /// Its coordinate.
    pub dim: Dim,
}

/// The free variables of a scenario (those whose `[design]` bound is not `"fixed"`).
#[derive(Debug, Clone, PartialEq)]
pub struct Space {
    /// In [`VARIABLES`] order.
    pub free: Vec<Free>,
}

/// Rounds to three significant digits.
pub fn round3(v: f64) -> f64 {
    if v == 0.0 || !v.is_finite() {
        return v;
    }
    let p = 10f64.powi(2 - v.abs().log10().floor() as i32);
    (v * p).round() / p
}

impl Space {
    /// The free variables of `s` (its bounds are validated by the scenario).
    pub fn of(s: &Scenario) -> Space {
        let free = VARIABLES
            .iter()
            .filter_map(|v| {
                let dim = match (s.design.bound(v)?, v.kind) {
                    (Bound::Range([a, b]), Kind::Integer { .. }) => {
                        Dim::Integer { lo: *a as u32, hi: *b as u32 }
                    }
                    (Bound::Range([a, b]), Kind::Positive) => Dim::Log { lo: *a, hi: *b },
                    (Bound::Choices(c), Kind::Material) => Dim::Choice(c.clone()),
                    _ => return None,
                };
                Some(Free { var: *v, dim })
            })
            .collect();
        Space { free }
    }

    /// The box of the coordinates: (lower, upper).
    pub fn bounds(&self) -> (Vec<f64>, Vec<f64>) {
        self.free
            .iter()
            .map(|f| match &f.dim {
                Dim::Integer { lo, hi } => (f64::from(*lo) - 0.5, f64::from(*hi) + 0.5),
                Dim::Log { lo, hi } => (lo.ln(), hi.ln()),
                Dim::Choice(c) => (0.0, c.len() as f64),
            })
            .unzip()
    }

    /// The value of each free variable at `x`, as the `--set` overrides that give it.
    pub fn decode(&self, x: &[f64]) -> Vec<Override> {
        self.free
            .iter()
            .zip(x)
            .map(|(f, &c)| {
                let value = match &f.dim {
                    Dim::Integer { lo, hi } => {
                        toml::Value::Integer(i64::from((c.round() as u32).clamp(*lo, *hi)))
                    }
                    Dim::Log { lo, hi } => toml::Value::Float(round3(c.exp()).clamp(*lo, *hi)),
                    Dim::Choice(names) => {
                        let i = (c.floor().max(0.0) as usize).min(names.len() - 1);
                        toml::Value::String(names[i].clone())
                    }
                };
                let (section, key) = f.var.key.split_once('.').unwrap_or((f.var.key, ""));
                Override { section: section.into(), key: key.into(), value }
            })
            .collect()
    }

    /// The coordinates of the scenario's own values (clamped into the box; a material not in
    /// its list takes the first).
    pub fn encode(&self, s: &Scenario) -> Vec<f64> {
        let table: toml::Table = toml::from_str(&s.to_toml()).unwrap_or_default();
        self.free
            .iter()
            .map(|f| {
                let now = current(&table, f.var.key);
                match &f.dim {
                    Dim::Integer { lo, hi } => {
                        now.and_then(|v| v.as_integer()).map_or(f64::from(*lo), |i| {
                            (i as f64).clamp(f64::from(*lo), f64::from(*hi))
                        })
                    }
                    Dim::Log { lo, hi } => {
                        now.and_then(as_f64).map_or(lo.ln(), |v| v.clamp(*lo, *hi).ln())
                    }
                    Dim::Choice(names) => {
                        let name = now.and_then(|v| v.as_str().map(str::to_owned));
                        let i = names.iter().position(|n| Some(n) == name.as_ref()).unwrap_or(0);
                        i as f64 + 0.5
                    }
                }
            })
            .collect()
    }
}

/// The value of `section.key` in a scenario table.
pub fn current<'a>(table: &'a toml::Table, key: &str) -> Option<&'a toml::Value> {
    let (section, k) = key.split_once('.')?;
    table.get(section)?.get(k)
}

/// A number of a TOML value (integer or float).
pub fn as_f64(v: &toml::Value) -> Option<f64> {
    v.as_float().or_else(|| v.as_integer().map(|i| i as f64))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_design_round_trips_through_its_coordinates() {
        let s = Scenario::default_scenario();
        let space = Space::of(&s);
        assert_eq!(space.free.len(), VARIABLES.len());
        let x = space.encode(&s);
        let (lo, hi) = space.bounds();
        assert!(x.iter().zip(lo.iter().zip(&hi)).all(|(c, (a, b))| a <= c && c <= b));
        let back = Scenario::parse(&s.to_toml(), &space.decode(&x)).unwrap();
        // Every default value inside its bound comes back (to three significant digits).
        assert_eq!(back.stages.count, s.stages.count);
        assert_eq!(back.staging.wire_material, s.staging.wire_material);
        assert!((back.staging.wire_diameter_mm - 0.203).abs() < 1e-12);
        assert!((back.springs.stiffness_n_per_m - 500.0).abs() < 1e-9);
    }

    #[test]
    fn fixed_variables_leave_the_space() {
        let s = Scenario::parse("[design]\nstages_count = \"fixed\"\n", &[]).unwrap();
        let space = Space::of(&s);
        assert_eq!(space.free.len(), VARIABLES.len() - 1);
        assert!(space.free.iter().all(|f| f.var.key != "stages.count"));
    }

    #[test]
    fn values_stay_in_their_bounds_at_the_corners_of_the_box() {
        let s = Scenario::default_scenario();
        let space = Space::of(&s);
        let (lo, hi) = space.bounds();
        for x in [lo, hi] {
            for (f, o) in space.free.iter().zip(space.decode(&x)) {
                match (&f.dim, &o.value) {
                    (Dim::Log { lo, hi }, toml::Value::Float(v)) => {
                        assert!(lo <= v && v <= hi, "{} = {v}", f.var.key);
                    }
                    (Dim::Integer { lo, hi }, toml::Value::Integer(v)) => {
                        assert!(i64::from(*lo) <= *v && *v <= i64::from(*hi), "{}", f.var.key);
                    }
                    (Dim::Choice(names), toml::Value::String(v)) => assert!(names.contains(v)),
                    other => panic!("{}: {other:?}", f.var.key),
                }
            }
        }
    }
}
