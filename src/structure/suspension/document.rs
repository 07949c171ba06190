//! The computed modes as JSON: the result's `structure_modes` and the
//! equivalent `modal` structure that `pkflutter --modes` prints.

use super::{BridgeModes, Family};
use serde_json::{json, Map, Value};

impl BridgeModes {
    /// The result's `structure_modes`: stations, the dead-load cable
    /// tension, Irvine's λ² and each mode (name, family, frequency,
    /// generalized mass, deck shape under `heave`, `torsion` or `sway`).
    pub fn to_json(&self) -> Value {
        let modes: Vec<Value> = self
            .modes
            .iter()
            .map(|m| {
                let mut o = Map::new();
                o.insert("name".into(), json!(m.name));
                o.insert("family".into(), json!(m.family.as_str()));
                o.insert("frequency_hz".into(), json!(m.frequency_hz));
                o.insert("generalized_mass".into(), json!(m.generalized_mass));
                o.insert(BridgeModes::shape_key(m.family).into(), json!(m.shape));
                Value::Object(o)
            })
            .collect();
        json!({
            "stations": self.stations,
            "cable_tension_n": self.cable_tension,
            "irvine_lambda2": self.irvine_lambda2,
            "modes": modes,
        })
    }

    /// The equivalent `modal` structure object (the inside of
    /// `{"modal": ...}`) with derivative set `set_name` and every mode's
    /// `damping_ratio`; read back, it gives the same modal model exactly
    /// (shapes and generalized masses round-trip through JSON).
    pub fn modal_json(&self, set_name: &str, damping_ratio: f64) -> Value {
        let modes: Vec<Value> = self
            .modes
            .iter()
            .map(|m| {
                let mut o = Map::new();
                o.insert("name".into(), json!(m.name));
                o.insert("frequency_hz".into(), json!(m.frequency_hz));
                o.insert("damping_ratio".into(), json!(damping_ratio));
                o.insert("generalized_mass".into(), json!(m.generalized_mass));
                o.insert(BridgeModes::shape_key(m.family).into(), json!(m.shape));
                Value::Object(o)
            })
            .collect();
        json!({ "stations": self.stations, "derivatives": set_name, "modes": modes })
    }

    /// The modes of one family.
    pub fn family(&self, f: Family) -> impl Iterator<Item = &super::BridgeMode> {
        self.modes.iter().filter(move |m| m.family == f)
    }
}
