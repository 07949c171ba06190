//! Quasi-steady flutter derivatives from static force coefficients
//! (docs/method.md §6; Namini et al. 1992, eqs. 24-26 for the drag terms).

use super::values::Values;

/// Static coefficients referenced to the deck width B (moment to B²), slopes
/// per radian of angle of attack, at the angle of incidence considered, in the
/// usual wind-tunnel sense: lift positive UPWARD, drag downwind, moment
/// nose-up. (The self-excited lift L of eqs. 1-3 is positive downward; the
/// formulas below carry that sign change, e.g. H3* = −CL′/K².)
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QuasiSteady {
    pub cl: f64,
    pub cd: f64,
    pub cm: f64,
    pub dcl_dalpha: f64,
    pub dcd_dalpha: f64,
    pub dcm_dalpha: f64,
    /// Distance, as a fraction of B, from the elastic axis to the point whose
    /// vertical velocity sets the effective angle of attack under rotation
    /// (often 0.25). Zero switches the rotational-velocity terms H2*, P2*, A2* off.
    pub rotation_lag: f64,
}

impl QuasiSteady {
    /// Derivatives in `simiu-scanlan` at reduced frequency K > 0. The effective
    /// angle of attack is α + (ḣ + m·Bα̇)/U (h downward, m = `rotation_lag`):
    /// rotation acts like a heave velocity m·Bα̇, so H2* = m·H1*, P2* = m·P5*,
    /// A2* = m·A1*.
    pub fn derivatives(&self, k: f64) -> Values {
        let m = self.rotation_lag;
        let mut v = [0.0; 18];
        v[0] = -(self.dcl_dalpha + self.cd) / k; // H1
        v[1] = -m * (self.dcl_dalpha + self.cd) / k; // H2
        v[2] = -self.dcl_dalpha / (k * k); // H3
        v[4] = 2.0 * self.cl / k; // H5
        v[6] = -2.0 * self.cd / k; // P1
        v[7] = m * (self.dcd_dalpha - self.cl) / k; // P2
        v[8] = self.dcd_dalpha / (k * k); // P3
        v[10] = (self.dcd_dalpha - self.cl) / k; // P5
        v[12] = self.dcm_dalpha / k; // A1
        v[13] = m * self.dcm_dalpha / k; // A2
        v[14] = self.dcm_dalpha / (k * k); // A3
        v[16] = -2.0 * self.cm / k; // A5
        Values(v)
    }
}
