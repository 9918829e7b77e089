//! Guidance along the analytical reference (thesis 4.2.1): the Riccati solver and LQR tracking,
//! designed either on the exact Jacobian with scheduled gains ([`lqr`]) or on the thesis' printed
//! eq 4.7 with one fixed gain ([`thesis`]), [`lqr::LqrModel`] selecting between them; and model
//! predictive control with direct transcription under the thrust cone (`mpc`, behind the crate's
//! `mpc` feature: its conic solver is not part of the FMU).

pub mod care;
pub mod lqr;
#[cfg(feature = "mpc")]
pub mod mpc;
pub mod thesis;
