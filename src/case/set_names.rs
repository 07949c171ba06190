//! Named derivative sets: a structure, an angle of incidence or a stage
//! refers to a set of `derivatives` by its name.

use super::reader::{show, type_name, Problems};
use crate::error::ErrorCode;
use serde_json::Value;

/// Named derivative sets, looked up by structure fields.
pub struct SetNames<'a> {
    pub names: &'a [String],
}

impl SetNames<'_> {
    /// The set that `v` names, if it is a string naming one ([`Self::lookup`]
    /// without its problems, for the common case).
    pub fn find(&self, v: &Value) -> Option<usize> {
        let name = v.as_str()?;
        self.names.iter().position(|n| n == name)
    }

    /// Resolve a set reference (a string naming a key of `derivatives`).
    pub fn lookup(&self, p: &mut Problems, v: &Value, path: &str) -> Option<usize> {
        let Some(name) = v.as_str() else {
            p.push(
                ErrorCode::InvalidInput,
                path,
                format!(
                    "derivative set reference is {} ({}), expected the name of a set in \"derivatives\"",
                    show(v),
                    type_name(v)
                ),
            );
            return None;
        };
        let found = self.find(v);
        if found.is_none() {
            p.push(
                ErrorCode::UnknownReference,
                path,
                format!(
                    "derivative set \"{name}\" is not defined; \"derivatives\" has: {}",
                    if self.names.is_empty() {
                        "no sets".to_string()
                    } else {
                        self.names.join(", ")
                    }
                ),
            );
        }
        found
    }
}
