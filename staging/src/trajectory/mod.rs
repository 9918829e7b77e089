//! Escape trajectories, guidance and orbit-plane changes for stage-based low-thrust propulsion.
//!
//! - [`integrator`]: adaptive Dormand-Prince 8(5,3) with dense output, exact stop times and event
//!   location; `Clone` state, reused by the FMU model's embedded orbit.
//! - [`dynamics`]: planar two-body motion with thrust and mass flow (thesis 3.3-3.7, 4.34).
//! - [`pointing`]: angular and velocity pointing (thesis 3.1.1).
//! - [`escape`]: escape spirals with staging events and escape detection (paper section VI).
//! - [`s_factor`]: the escape-time scalar factor of paper Table 2 (eqs 24-26).
//! - [`reference`]: analytical reference trajectory (thesis A.12-A.15), feed-forward thrust
//!   (4.39-4.44) and thrust reduction factor C (4.46-4.51).
//! - [`inclination`]: inclination change approximation A.31 against 3-D propagation.
//! - [`guidance`]: Riccati solver and LQR tracking with thrust saturation (thesis 4.2-4.10).
//! - [`navigation`]: the extended Kalman filter on eq 4.34 with the optical measurements of eq
//!   4.36 (thesis 4.2.2), and runs that fly a thrust law on its estimate.

pub mod dynamics;
pub mod error;
pub mod escape;
pub mod guidance;
pub mod inclination;
pub mod integrator;
pub mod navigation;
pub mod pointing;
pub mod reference;
pub mod s_factor;
mod tableau;

pub use dynamics::{MU_EARTH, PlanarDynamics, PolarState, R_GEO, ThrustLaw};
pub use error::TrajectoryError;
pub use escape::{EscapeProblem, EscapeResult, PropulsionModel, Staging, propagate_escape};
pub use integrator::{Crossing, Dop853, Event, OdeSystem, Stats, Stop, Tolerances};
pub use pointing::{PointedThrust, PointingLaw};
