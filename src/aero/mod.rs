//! Aerodynamic matrices: per unit length (eqs. 1-3), per space-frame member
//! (eqs. 4-6), and generalized over the modes (eq. 9).

pub mod coefficients;
pub mod damping;
pub mod family_blocks;
pub mod member;
pub mod system;

pub use damping::AeroDamping;
pub use system::{AeroGroup, FlutterSystem, ModeProps, ShapeIntegrals};
