//! Guidance along the analytical reference: the Riccati solver and LQR tracking (thesis 4.2.1).
//! MPC and EKF navigation are later work.

pub mod care;
pub mod lqr;
