//! # mechanism — rigid-body model of stage ejection
//!
//! The staging and routing mechanisms of thesis chapter 2 as a rigid-body model: the stack written
//! as MJCF, the release of each fuse wire at its own time and the compression-spring push simulated
//! in MuJoCo (through mujoco-rs), cross-checked in rapier3d, with clearance between the ejected stage
//! and the spacecraft measured by parry3d.
