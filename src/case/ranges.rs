//! Accepted ranges of the quantities that several readers check (the case,
//! the suspension bridge, the derivative-curves call): one definition each.

use super::reader::{Range, MAX_MAGNITUDE};

/// Accepted deck widths B, m.
pub const DECK_WIDTH_M: Range = Range::Between(1e-3, 1e4);

/// Accepted natural frequencies of a mode, Hz.
pub const FREQUENCY_HZ: Range = Range::Between(1e-4, 1e3);

/// Largest magnitude of a mass, inertia or generalized mass.
pub const MAX_MAG: f64 = MAX_MAGNITUDE;
