//! Closed-form and single-mode flutter criteria beside the pK-F method.

pub mod scanlan;
/// Test support: built only with the `oracle` feature (tests and benches).
#[cfg(feature = "oracle")]
pub mod selberg;
