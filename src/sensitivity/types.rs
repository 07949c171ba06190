//! The sensitivity records of the result document (field names pinned by
//! docs/results.md, `sensitivity`).
use serde::Serialize;
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct InputSensitivity {
    pub path: String,
    pub value: f64,
    pub d_velocity: f64,
    pub d_frequency: f64,
    pub elasticity: f64,
}
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CurveSensitivity {
    pub set: String,
    pub derivative: String,
    pub d_velocity: f64,
    pub elasticity: f64,
}
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Sensitivity {
    pub inputs: Vec<InputSensitivity>,
    pub curves: Vec<CurveSensitivity>,
}
