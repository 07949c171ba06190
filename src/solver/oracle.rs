//! Placeholder, replaced by the oracle work.
