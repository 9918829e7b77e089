//! Range checks of the crate's inputs: the workspace's one "this value is outside its range"
//! ([`units::OutOfRange`]) and its checks. Each module's error type carries it as its
//! out-of-range variant, so a check reads `positive("thrust (N)", f)?` wherever it stands.

pub use units::OutOfRange;
pub(crate) use units::{finite, non_negative, positive};
