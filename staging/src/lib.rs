//! # staging — mission design for stage-based propulsion
//!
//! The analytical framework of Jia-Richards & Lozano, "Analytical Framework for Staging of Space
//! Propulsion Systems" (*paper*, eqs 1-29, Tables 1-2) and of Jia-Richards' S.M. thesis (*thesis*,
//! ch. 3-4 and appendix A), together with the exact references the approximations are judged
//! against, Monte Carlo of the stage-lifetime spread, optimal stage timing, stack sizing, the system
//! margins of Oh et al. (*margins*), escape trajectories with guidance, and the time-domain
//! staged-propulsion model that the FMU exports.
//!
//! Everything takes and returns plain values in SI units; there is no I/O here.
pub mod analytic;
pub mod check;
pub mod constants;
pub mod exact;
pub mod margins;
pub mod model;
pub mod montecarlo;
pub mod sizing;
pub mod success;
pub mod timing;
pub mod trajectory;
