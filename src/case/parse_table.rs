//! Reading a derivative table of the case format,
//! `{"reduced_velocity": [...], "H1": [...], ...}`, checked by the rules of
//! every table ([`crate::derivatives::table_rules`]) and converted to
//! `simiu-scanlan` (docs/method.md §1).

use super::reader::{number_array, show, type_name, Problems, Range};
use crate::derivatives::table_rules::{self, Order, RowCount};
use crate::derivatives::{index_of, Convention, Table, NAMES};
use crate::error::{join, ErrorCode};
use serde_json::Value;

/// Parse a table object `{"reduced_velocity": [...], "H1": [...], ...}` given
/// in `convention`; the result is stored in `simiu-scanlan`.
pub fn parse_table(
    p: &mut Problems,
    v: &Value,
    path: &str,
    convention: Convention,
) -> Option<Table> {
    let mut allowed: Vec<&str> = vec!["reduced_velocity", "source"];
    allowed.extend(NAMES.iter());
    let Some(map) = v.as_object() else {
        p.push(ErrorCode::InvalidInput, path, format!("table is {} ({}), expected an object with \"reduced_velocity\" and derivative columns", show(v), type_name(v)));
        return None;
    };
    let before = p.total();
    for key in map.keys() {
        if !allowed.contains(&key.as_str()) {
            p.push(
                ErrorCode::UnknownField,
                join(path, key),
                format!("unknown derivative \"{key}\"; expected reduced_velocity and any of H1-H6, P1-P6, A1-A6 (without the star)"),
            );
        } else if index_of(key).is_some() && !convention.defines(key) {
            p.push(
                ErrorCode::InvalidInput,
                join(path, key),
                format!("derivative {key} is not part of the {} convention (the paper's nine: H1-H3, P1-P3, A1-A3); give the table in \"simiu-scanlan\" to use {key}", convention.as_str()),
            );
        }
    }
    let rv_path = join(path, "reduced_velocity");
    let Some(rv_v) = map.get("reduced_velocity") else {
        p.push(
            ErrorCode::MissingField,
            rv_path,
            "table needs \"reduced_velocity\" (U/(NB)), an increasing list of positive numbers",
        );
        return None;
    };
    let rv = number_array(
        p,
        rv_v,
        &rv_path,
        "reduced velocity U/(NB)",
        Range::Positive,
    )?;
    match table_rules::row_count(rv.len()) {
        Some(RowCount::TooFew) => p.push(
            ErrorCode::InvalidInput,
            rv_path.clone(),
            format!(
                "table has {} row(s); at least 2 reduced velocities are needed to interpolate",
                rv.len()
            ),
        ),
        Some(RowCount::TooMany) => p.push(
            ErrorCode::TooLarge,
            rv_path.clone(),
            format!(
                "table has {} rows; at most {}",
                rv.len(),
                table_rules::MAX_ROWS
            ),
        ),
        None => {}
    }
    // (every value is positive here: number_array checked that)
    for (i, fault) in table_rules::reduced_velocity_faults(&rv) {
        let duplicate = if fault == Order::Repeats {
            " (duplicate row)"
        } else {
            ""
        };
        p.push(
            ErrorCode::InvalidInput,
            join(&rv_path, i),
            format!(
                "reduced velocity {} at row {i} is not greater than {} at row {}; the table must be strictly increasing{duplicate}",
                rv[i], rv[i - 1], i - 1,
            ),
        );
    }
    let mut columns: [Option<Vec<f64>>; 18] = Default::default();
    let factor = convention.to_simiu_scanlan();
    for (idx, name) in NAMES.iter().enumerate() {
        let Some(col_v) = map.get(*name) else {
            continue;
        };
        let cpath = join(path, name);
        let Some(col) = number_array(
            p,
            col_v,
            &cpath,
            &format!("derivative {name}*"),
            Range::Between(-1e6, 1e6),
        ) else {
            continue;
        };
        if col.len() != rv.len() {
            p.push(
                ErrorCode::InvalidInput,
                cpath,
                format!("column {name} has {} values but reduced_velocity has {}; every column needs one value per row", col.len(), rv.len()),
            );
            continue;
        }
        if convention.defines(name) {
            columns[idx] = Some(col.iter().map(|x| x * factor).collect());
        }
    }
    (p.total() == before).then(|| Table::new(rv, columns))
}
