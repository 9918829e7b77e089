//! Guidance along the analytical reference: the Riccati solver and LQR tracking (thesis 4.2.1),
//! designed either on the exact Jacobian with scheduled gains ([`lqr`]) or on the thesis' printed
//! eq 4.7 with one fixed gain ([`thesis`]); [`lqr::LqrModel`] selects between them.
//! MPC and EKF navigation are later work.

pub mod care;
pub mod lqr;
pub mod thesis;
