//! Reading a derivative table of the case format, `{"reduced_velocity":
//! [...], "H1": [...], ...}`, in the form and directions of its
//! `derivative_convention`, against one of three abscissas, rows rising or
//! falling; checked by the rules of every table
//! ([`crate::derivatives::table_rules`]) and converted to `simiu-scanlan`
//! in pkflutter's directions, rows rising in U/(NB) (docs/method.md §1,
//! "How a table is read").

use super::reader::{number_array, show, type_name, Problems, Range};
use crate::derivatives::table_rules::{self, Direction, RowCount, Step};
use crate::derivatives::{index_of, Form, Interpolation, Origin, Table, TableConvention, NAMES};
use crate::error::{join, ErrorCode};
use serde_json::Value;
use std::f64::consts::PI;

/// A table's abscissa: its key, what it is, and U/(NB) from its value.
#[derive(Debug, Clone, Copy)]
pub struct Abscissa {
    pub key: &'static str,
    pub what: &'static str,
    to_reduced_velocity: fn(f64) -> f64,
}

impl Abscissa {
    /// U/(NB) = 2π/K of a value of this abscissa.
    pub fn reduced_velocity(&self, x: f64) -> f64 {
        (self.to_reduced_velocity)(x)
    }
}

/// The three abscissas a table may have (exactly one of them).
pub const ABSCISSAS: [Abscissa; 3] = [
    Abscissa {
        key: "reduced_velocity",
        what: "reduced velocity U/(NB)",
        to_reduced_velocity: |x| x,
    },
    Abscissa {
        key: "reduced_velocity_omega",
        what: "reduced velocity U/(ωB) = 1/K",
        to_reduced_velocity: |x| 2.0 * PI * x,
    },
    Abscissa {
        key: "reduced_frequency",
        what: "reduced frequency K = Bω/U",
        to_reduced_velocity: |x| 2.0 * PI / x,
    },
];

/// Largest U/(NB) a table may reach (the largest number of the case
/// format), so that v² of the Polimi relation stays finite.
const MAX_REDUCED_VELOCITY: f64 = 1e15;

/// How the abscissas are named in messages.
const ABSCISSAS_TEXT: &str = "exactly one of \"reduced_velocity\" (U/(NB)), \"reduced_velocity_omega\" (U/(ωB) = 1/K) or \"reduced_frequency\" (K = Bω/U), a list of positive numbers, strictly increasing or strictly decreasing";

/// Whether `key` names a column of some form (Scanlan's H1…A6 or Polimi's
/// h1…p6).
fn column_of_some_form(key: &str) -> bool {
    index_of(key).is_some() || Form::Polimi.derivative_of(key).is_some()
}

/// The abscissa a table object has, if exactly one.
pub fn abscissa_of(map: &serde_json::Map<String, Value>) -> Option<Abscissa> {
    let mut found = ABSCISSAS.iter().filter(|a| map.contains_key(a.key));
    match (found.next(), found.next()) {
        (Some(a), None) => Some(*a),
        _ => None,
    }
}

/// Parse a table object given in `convention`; the result is stored in
/// `simiu-scanlan`, pkflutter's directions, rows rising in U/(NB).
pub fn read_case_table(
    p: &mut Problems,
    v: &Value,
    path: &str,
    convention: &TableConvention,
) -> Option<Table> {
    let form = convention.form;
    let Some(map) = v.as_object() else {
        p.push(ErrorCode::InvalidInput, path, format!("table is {} ({}), expected an object with its abscissa (\"reduced_velocity\", \"reduced_velocity_omega\" or \"reduced_frequency\") and derivative columns", show(v), type_name(v)));
        return None;
    };
    let before = p.total();
    for key in map.keys() {
        let k = key.as_str();
        if k == "source" || ABSCISSAS.iter().any(|a| a.key == k) || form.derivative_of(k).is_some()
        {
            continue;
        }
        if !column_of_some_form(k) {
            p.push(
                ErrorCode::UnknownField,
                join(path, key),
                format!("unknown derivative \"{key}\"; expected the abscissa (reduced_velocity, reduced_velocity_omega or reduced_frequency) and columns: H1-H6, P1-P6, A1-A6 (without the star) in the scanlan and namini1992 forms, h1-h6, a1-a6, p1-p6 in the polimi form"),
            );
            continue;
        }
        let advice = match (form, index_of(k).is_some()) {
            (Form::Namini1992, true) => format!("give the table in \"simiu-scanlan\" to use {key}"),
            (_, true) => format!("state {{\"form\": \"scanlan\"}} (or \"simiu-scanlan\") to use the Scanlan derivative {key}"),
            (_, false) => format!("state {{\"form\": \"polimi\"}} to use the Polimi coefficient {key}"),
        };
        p.push(
            ErrorCode::InvalidInput,
            join(path, key),
            format!(
                "derivative \"{key}\" is not part of the {} form of this table (its columns: {}); {advice}",
                form.as_str(),
                form.columns_text()
            ),
        );
    }
    let given: Vec<&Abscissa> = ABSCISSAS
        .iter()
        .filter(|a| map.contains_key(a.key))
        .collect();
    let abscissa = match given.as_slice() {
        [] => {
            p.push(
                ErrorCode::InvalidInput,
                join(path, "reduced_velocity"),
                format!("table needs its abscissa: {ABSCISSAS_TEXT}"),
            );
            return None;
        }
        [a] => *a,
        [a, b, ..] => {
            p.push(
                ErrorCode::InvalidInput,
                join(path, b.key),
                format!(
                    "table has two abscissas, \"{}\" and \"{}\"; expected {ABSCISSAS_TEXT}",
                    a.key, b.key
                ),
            );
            return None;
        }
    };
    let x_path = join(path, abscissa.key);
    let x = number_array(
        p,
        &map[abscissa.key],
        &x_path,
        abscissa.what,
        Range::Positive,
    )?;
    match table_rules::row_count(x.len()) {
        Some(RowCount::TooFew) => p.push(
            ErrorCode::InvalidInput,
            x_path.clone(),
            format!(
                "table has {} row(s); at least 2 values of the {} are needed to interpolate",
                x.len(),
                abscissa.what
            ),
        ),
        Some(RowCount::TooMany) => p.push(
            ErrorCode::TooLarge,
            x_path.clone(),
            format!(
                "table has {} rows; at most {}",
                x.len(),
                table_rules::MAX_ROWS
            ),
        ),
        None => {}
    }
    // (every value is positive here: number_array checked that)
    let (direction, faults) = table_rules::abscissa_faults(&x);
    for (i, fault) in faults {
        let (xi, xp) = (x[i], x[i - 1]);
        let what = abscissa.what;
        let message = match fault {
            Step::Repeats => format!("{what} {xi} at row {i} is not greater than {xp} at row {}, it repeats it (duplicate row); the rows must be strictly increasing or strictly decreasing", i - 1),
            Step::Turns(Direction::Rising) => format!("{what} {xi} at row {i} is not greater than {xp} at row {}; the rows rise from row 0 to row 1, so the table must be strictly increasing throughout (a table falling throughout is also read; mixed orders are not)", i - 1),
            Step::Turns(Direction::Falling) => format!("{what} {xi} at row {i} is not less than {xp} at row {}; the rows fall from row 0 to row 1, so the table must be strictly decreasing throughout (a table rising throughout is also read; mixed orders are not)", i - 1),
            Step::NotPositive => continue,
        };
        p.push(ErrorCode::InvalidInput, join(&x_path, i), message);
    }
    let n = x.len();
    // the stored rows rise in U/(NB): reversed when the abscissa falls in
    // U/(NB) (a falling U/(NB) or U/(ωB), a rising K)
    let reversed = (direction == Direction::Falling) == (abscissa.key != "reduced_frequency");
    let origin_row = |r: usize| if reversed { n - 1 - r } else { r };
    let rv: Vec<f64> = (0..n)
        .map(|r| abscissa.reduced_velocity(x[origin_row(r)]))
        .collect();
    if p.total() == before {
        if let Some(r) = (0..n).find(|&r| {
            !(rv[r] > 0.0 && rv[r] <= MAX_REDUCED_VELOCITY) || (r > 0 && rv[r] <= rv[r - 1])
        }) {
            let i = origin_row(r);
            p.push(
                ErrorCode::InvalidInput,
                join(&x_path, i),
                format!("{} {} at row {i} gives the reduced velocity U/(NB) = {:e}, not a positive number up to 1e15 distinct from its neighbours'; expected values whose U/(NB) is at most 1e15 and can be told apart", abscissa.what, show(&map[abscissa.key][i]), rv[r]),
            );
        }
    }
    let mut columns: [Option<Vec<f64>>; 18] = Default::default();
    let mut names = NAMES;
    let mut factors = [1.0; 18];
    for (d, slot) in columns.iter_mut().enumerate() {
        let Some(name) = form.column(d) else { continue };
        names[d] = name;
        factors[d] = convention.cell_factor(d);
        let Some(col_v) = map.get(name) else {
            continue;
        };
        let cpath = join(path, name);
        let what = match form {
            Form::Polimi => format!("Polimi coefficient {name}"),
            _ => format!("derivative {name}*"),
        };
        let Some(col) = number_array(p, col_v, &cpath, &what, Range::Between(-1e6, 1e6)) else {
            continue;
        };
        if col.len() != n {
            p.push(
                ErrorCode::InvalidInput,
                cpath,
                format!("column {name} has {} values but {} has {n}; every column needs one value per row", col.len(), abscissa.key),
            );
            continue;
        }
        *slot = Some((0..n).map(|r| col[origin_row(r)] * factors[d]).collect());
    }
    let interpolation = match form {
        Form::Polimi => Interpolation::Polimi,
        _ => Interpolation::Linear,
    };
    let origin = Origin {
        names,
        factors,
        reversed,
    };
    (p.total() == before).then(|| Table::read(rv, columns, interpolation, origin))
}
