//! What makes a derivative table valid, wherever it came from: a table of
//! the case format (JSON, read in `case::parse_table::read_case_table`) or text pasted from a
//! spreadsheet (`io::table_text`). The rules are here once; each reader says
//! in its own words where the fault is (a JSON pointer and row index, or a
//! line and a cell).
//!
//! The rules are those [`super::Table`] relies on: at least [`MIN_ROWS`]
//! and at most [`MAX_ROWS`] rows, reduced velocities U/(NB) positive and
//! strictly increasing (linear interpolation between rows, step 7 of Namini
//! et al. 1992), every column one value per row.

/// Fewest rows: two are needed to interpolate.
pub const MIN_ROWS: usize = 2;

/// Most rows of one table (a limit that keeps a run interactive).
pub const MAX_ROWS: usize = 1_000;

/// What is wrong with the number of rows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RowCount {
    TooFew,
    TooMany,
}

/// The fault of `rows` rows, if any.
pub fn row_count(rows: usize) -> Option<RowCount> {
    if rows < MIN_ROWS {
        Some(RowCount::TooFew)
    } else if rows > MAX_ROWS {
        Some(RowCount::TooMany)
    } else {
        None
    }
}

/// What is wrong with one reduced velocity.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Order {
    /// Zero or negative.
    NotPositive,
    /// Equal to the value before it (a duplicate row).
    Repeats,
    /// Less than the value before it (the table is not sorted).
    Decreases,
}

/// The faults of a column of reduced velocities, in order: (index in
/// `values`, fault). Each value is compared with the one just before it,
/// whatever that one's own fault.
pub fn reduced_velocity_faults(values: &[f64]) -> Vec<(usize, Order)> {
    let mut faults = Vec::new();
    for (i, &v) in values.iter().enumerate() {
        let fault = if v <= 0.0 {
            Some(Order::NotPositive)
        } else {
            match i.checked_sub(1).map(|j| values[j]) {
                Some(prev) if v == prev => Some(Order::Repeats),
                Some(prev) if v < prev => Some(Order::Decreases),
                _ => None,
            }
        };
        if let Some(f) = fault {
            faults.push((i, f));
        }
    }
    faults
}

/// Which way the rows of a table run.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Direction {
    Rising,
    Falling,
}

/// What is wrong with one abscissa value of a table whose rows may rise
/// or fall (the case format's `reduced_velocity`, `reduced_velocity_omega`
/// or `reduced_frequency`): the first two distinct rows set the direction,
/// every row must go on that way.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Step {
    /// Zero or negative.
    NotPositive,
    /// Equal to the value before it (a duplicate row).
    Repeats,
    /// Against the direction of the rows before it (mixed order).
    Turns(Direction),
}

/// The direction of `values` (from its first two rows; rising when they
/// are fewer or equal) and the faults, in order: (index, fault). Each value
/// is compared with the one just before it.
pub fn abscissa_faults(values: &[f64]) -> (Direction, Vec<(usize, Step)>) {
    let direction = match values {
        [a, b, ..] if b < a => Direction::Falling,
        _ => Direction::Rising,
    };
    let mut faults = Vec::new();
    for (i, &v) in values.iter().enumerate() {
        let fault = if v <= 0.0 {
            Some(Step::NotPositive)
        } else {
            match i.checked_sub(1).map(|j| values[j]) {
                Some(prev) if v == prev => Some(Step::Repeats),
                Some(prev) if (v < prev) != (direction == Direction::Falling) => {
                    Some(Step::Turns(direction))
                }
                _ => None,
            }
        };
        if let Some(f) = fault {
            faults.push((i, f));
        }
    }
    (direction, faults)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_between_two_and_a_thousand() {
        assert_eq!(row_count(0), Some(RowCount::TooFew));
        assert_eq!(row_count(1), Some(RowCount::TooFew));
        assert_eq!(row_count(2), None);
        assert_eq!(row_count(MAX_ROWS), None);
        assert_eq!(row_count(MAX_ROWS + 1), Some(RowCount::TooMany));
    }

    #[test]
    fn rows_rise_or_fall_but_not_both() {
        assert_eq!(
            abscissa_faults(&[2.0, 4.0, 6.0]),
            (Direction::Rising, vec![])
        );
        assert_eq!(
            abscissa_faults(&[6.0, 4.0, 2.0]),
            (Direction::Falling, vec![])
        );
        assert_eq!(
            abscissa_faults(&[6.0, 4.0, 5.0, 5.0, -1.0]),
            (
                Direction::Falling,
                vec![
                    (2, Step::Turns(Direction::Falling)),
                    (3, Step::Repeats),
                    (4, Step::NotPositive)
                ]
            )
        );
        assert_eq!(
            abscissa_faults(&[2.0, 4.0, 3.0]),
            (Direction::Rising, vec![(2, Step::Turns(Direction::Rising))])
        );
    }

    #[test]
    fn each_value_is_held_against_the_one_before() {
        assert!(reduced_velocity_faults(&[2.0, 4.0, 6.0]).is_empty());
        assert_eq!(
            reduced_velocity_faults(&[0.0, -1.0, 1.0, 1.0, 0.5]),
            vec![
                (0, Order::NotPositive),
                (1, Order::NotPositive),
                (3, Order::Repeats),
                (4, Order::Decreases)
            ]
        );
    }
}
