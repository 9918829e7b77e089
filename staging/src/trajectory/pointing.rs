//! Thrust pointing laws of the escape spiral (thesis section 3.1.1, paper section VI): angular
//! pointing (thrust along theta-hat, a face kept towards Earth) and velocity pointing (thrust along v).

use super::dynamics::{PolarState, ThrustLaw, VR, VTHETA};

/// Direction of the thrust.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
pub enum PointingLaw {
    /// Along theta-hat, perpendicular to the position vector (thesis eq 3.6).
    Angular,
    /// Along the velocity vector (maximises `d epsilon/dt = F.v/m`, thesis eq 3.1).
    Velocity,
}

impl PointingLaw {
    /// All pointing laws, in FMU enumeration order (`orbit.pointing`, 1-based there).
    pub const ALL: [PointingLaw; 2] = [PointingLaw::Angular, PointingLaw::Velocity];

    /// Identifier (`angular`, `velocity`), as scenario files and the FMU name it.
    pub fn id(self) -> &'static str {
        self.name()
    }

    /// The converged scalar factor `S` for small `gamma` (paper Table 2: 0.7555 angular,
    /// 0.8082 velocity), used in paper eqs 25-29.
    pub fn scale_factor(self) -> f64 {
        match self {
            Self::Angular => 0.7555,
            Self::Velocity => 0.8082,
        }
    }

    /// Unit thrust direction `[radial, angular]` at state `y`.
    pub fn direction(self, y: &PolarState) -> [f64; 2] {
        match self {
            Self::Angular => [0.0, 1.0],
            Self::Velocity => {
                let v = y[VR].hypot(y[VTHETA]);
                if v > 0.0 { [y[VR] / v, y[VTHETA] / v] } else { [0.0, 1.0] }
            }
        }
    }

    /// Lower-case name (`"angular"`, `"velocity"`).
    pub fn name(self) -> &'static str {
        match self {
            Self::Angular => "angular",
            Self::Velocity => "velocity",
        }
    }
}

/// Constant-magnitude thrust `throttle * thrust` (N) along a pointing law.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct PointedThrust {
    /// Full thrust (N).
    pub thrust: f64,
    /// Throttle, 0..=1 (0 = coasting).
    pub throttle: f64,
    /// Pointing law.
    pub pointing: PointingLaw,
}

impl ThrustLaw for PointedThrust {
    fn thrust(&self, _t: f64, y: &PolarState) -> [f64; 2] {
        let f = self.thrust * self.throttle;
        let d = self.pointing.direction(y);
        [f * d[0], f * d[1]]
    }
}
