//! Closed-form and single-mode flutter criteria beside the pK-F method.

pub mod scanlan;
pub mod selberg;
