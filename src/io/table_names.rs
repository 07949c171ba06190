//! The column names of a pasted derivative table ([`super::table_text`]):
//! which header cell is the abscissa (and which of the three), which is a
//! derivative, and in which form the derivatives are named.
//!
//! The abscissa is one of the three keys of the case format
//! (docs/case-format.md, "Derivative sets"; docs/method.md, "Conventions"):
//!
//! | key | quantity | headers (case-insensitive) |
//! | --- | --- | --- |
//! | `reduced_velocity` | U/(NB), N in Hz | `U/NB`, `U/(NB)`, `U/(N B)`, `U/fB`, `U/(fB)`, `U/(f B)`, `Ur`, `Vr`, `reduced velocity` (also `_`, `-`) |
//! | `reduced_velocity_omega` | U/(ωB) = 1/K, ω in rad/s | `U/ωB`, `U/(ωB)`, `U/(ω B)`, `U/wB`, `U/(wB)`, `U/(w B)`, `1/K`, `reduced_velocity_omega` |
//! | `reduced_frequency` | K = Bω/U | `K`, `reduced frequency` (also `_`, `-`) |
//!
//! B is the full deck width. A lower-case `k` (or `1/k`) is refused: it is
//! as often ωb/U with the half width b = B/2, twice smaller than K.
//!
//! Derivatives: in the Scanlan forms (`scanlan`, `namini1992`) `H1`..`H6`,
//! `P1`..`P6`, `A1`..`A6`; in the Politecnico di Milano form (`polimi`,
//! Zasso 1996) `h1`..`h6`, `p1`..`p6`, `a1`..`a6`. Either is written with
//! any case and `*`, `_` or `star` as in `A2*`, `A_2`, `A*2`, `A2star`,
//! `A2^*`; the form the user states decides which names the table gets.

use crate::derivatives::index_of;

/// The abscissa of a derivative table: the reduced quantity its rows are
/// tabulated at.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Abscissa {
    /// U/(NB), N the frequency in Hz (`reduced_velocity`).
    ReducedVelocity,
    /// U/(ωB) = 1/K, ω in rad/s (`reduced_velocity_omega`).
    ReducedVelocityOmega,
    /// K = Bω/U (`reduced_frequency`).
    ReducedFrequency,
}

impl Abscissa {
    pub const ALL: [Abscissa; 3] = [
        Abscissa::ReducedVelocity,
        Abscissa::ReducedVelocityOmega,
        Abscissa::ReducedFrequency,
    ];

    /// The key of the case format, e.g. `"reduced_frequency"`.
    pub fn key(self) -> &'static str {
        match self {
            Abscissa::ReducedVelocity => "reduced_velocity",
            Abscissa::ReducedVelocityOmega => "reduced_velocity_omega",
            Abscissa::ReducedFrequency => "reduced_frequency",
        }
    }

    /// The abscissa of a case-format key.
    pub fn from_key(key: &str) -> Option<Self> {
        Abscissa::ALL.into_iter().find(|a| a.key() == key)
    }

    /// What the quantity is, for messages.
    pub fn quantity(self) -> &'static str {
        match self {
            Abscissa::ReducedVelocity => "reduced velocity U/(NB)",
            Abscissa::ReducedVelocityOmega => "reduced velocity U/(ωB)",
            Abscissa::ReducedFrequency => "reduced frequency K = Bω/U",
        }
    }

    /// Accepted header spellings (lower case, inner whitespace collapsed).
    fn names(self) -> &'static [&'static str] {
        match self {
            Abscissa::ReducedVelocity => &[
                "u/nb",
                "u/(nb)",
                "u/(n b)",
                "u/fb",
                "u/(fb)",
                "u/(f b)",
                "ur",
                "vr",
                "reduced velocity",
                "reduced_velocity",
                "reduced-velocity",
            ],
            Abscissa::ReducedVelocityOmega => &[
                "u/ωb",
                "u/(ωb)",
                "u/(ω b)",
                "u/wb",
                "u/(wb)",
                "u/(w b)",
                "1/k",
                "reduced_velocity_omega",
            ],
            Abscissa::ReducedFrequency => &[
                "k",
                "reduced frequency",
                "reduced_frequency",
                "reduced-frequency",
            ],
        }
    }
}

/// The form the derivatives of a table are written in, as far as their
/// names go: the Scanlan forms name them `H1`..`A6`, the Politecnico di
/// Milano form `h1`..`a6`.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub enum TableForm {
    /// Simiu & Scanlan (1996): `H1`..`H6`, `P1`..`P6`, `A1`..`A6`.
    #[default]
    Scanlan,
    /// Namini et al. (1992): the same names (the case reader holds it to
    /// its nine).
    Namini1992,
    /// Politecnico di Milano (Zasso 1996): `h1`..`h6`, `p1`..`p6`,
    /// `a1`..`a6`.
    Polimi,
}

impl TableForm {
    pub const ALL: [TableForm; 3] = [TableForm::Scanlan, TableForm::Namini1992, TableForm::Polimi];

    /// `"scanlan"`, `"namini1992"` or `"polimi"` (the `form` of a
    /// `derivative_convention` object).
    pub fn as_str(self) -> &'static str {
        match self {
            TableForm::Scanlan => "scanlan",
            TableForm::Namini1992 => "namini1992",
            TableForm::Polimi => "polimi",
        }
    }

    pub fn parse(s: &str) -> Option<Self> {
        TableForm::ALL.into_iter().find(|f| f.as_str() == s)
    }

    /// How its derivative columns are named, for messages.
    pub fn derivative_names(self) -> &'static str {
        match self {
            TableForm::Polimi => "h1..h6, p1..p6, a1..a6",
            _ => "H1..H6, P1..P6, A1..A6",
        }
    }
}

/// What a header cell names.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Column {
    Abscissa(Abscissa),
    /// The derivative's name in the table's form: `"A2"`, or `"a2"` in the
    /// polimi form.
    Derivative(String),
}

/// Whether a header is a lower-case `k` or `1/k` (refused: see the module
/// documentation).
pub fn is_ambiguous_k(header: &str) -> bool {
    matches!(collapse(header).as_str(), "k" | "1/k")
}

fn collapse(header: &str) -> String {
    header.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// What a header cell names in a table of `form`; `None` if not recognised
/// (also for the ambiguous `k`, see [`is_ambiguous_k`]).
pub fn column(header: &str, form: TableForm) -> Option<Column> {
    if is_ambiguous_k(header) {
        return None;
    }
    let lower = collapse(header).to_lowercase();
    if lower.is_empty() {
        return None;
    }
    if let Some(a) = Abscissa::ALL
        .into_iter()
        .find(|a| a.names().contains(&lower.as_str()))
    {
        return Some(Column::Abscissa(a));
    }
    let name = derivative_name(&lower)?;
    Some(Column::Derivative(match form {
        TableForm::Polimi => name.to_ascii_lowercase(),
        _ => name,
    }))
}

/// Canonical name of a column header, as the key of the case format: the
/// abscissa's key (`"reduced_velocity"` for `U/NB`, `"reduced_frequency"`
/// for `K`, ...), `"A2"` for `A2`, `a2*`, `A_2`, `A2star`, `A*2`, ... (or
/// `"a2"` in the polimi form); `None` if not recognised.
pub fn canonical_name(header: &str, form: TableForm) -> Option<String> {
    column(header, form).map(|c| match c {
        Column::Abscissa(a) => a.key().to_string(),
        Column::Derivative(d) => d,
    })
}

/// `"a2*"` → `"A2"` (input lower-cased and trimmed).
fn derivative_name(lower: &str) -> Option<String> {
    let mut chars = lower.chars();
    let letter = match chars.next()? {
        'h' => 'H',
        'p' => 'P',
        'a' => 'A',
        _ => return None,
    };
    let rest = chars.as_str();
    let (star_before, rest) = if let Some(r) = rest.strip_prefix('*') {
        (true, r)
    } else if let Some(r) = rest.strip_prefix('_') {
        (false, r)
    } else {
        (false, rest)
    };
    let mut chars = rest.chars();
    let digit = chars.next()?;
    if !('1'..='6').contains(&digit) {
        return None;
    }
    let suffix = chars.as_str();
    let suffix_ok = if star_before {
        suffix.is_empty()
    } else {
        matches!(suffix, "" | "*" | "star" | "^*")
    };
    if !suffix_ok {
        return None;
    }
    let name = format!("{letter}{digit}");
    index_of(&name).map(|_| name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn abscissa_names() {
        for (headers, want) in [
            (
                &[
                    "U/NB",
                    "u/nb",
                    "U/(NB)",
                    "U/(N B)",
                    "u/(n  b)",
                    "U/(fB)",
                    "U/fB",
                    "u/(f b)",
                    " Ur ",
                    "VR",
                    "reduced velocity",
                    "Reduced  Velocity",
                    "reduced_velocity",
                    "Reduced-Velocity",
                ][..],
                "reduced_velocity",
            ),
            (
                &[
                    "U/(ωB)",
                    "U/ωB",
                    "U/(ω B)",
                    "U/(wB)",
                    "u/wb",
                    "U/(W B)",
                    "1/K",
                    "reduced_velocity_omega",
                ][..],
                "reduced_velocity_omega",
            ),
            (
                &[
                    "K",
                    " K ",
                    "reduced frequency",
                    "Reduced_Frequency",
                    "reduced-frequency",
                ][..],
                "reduced_frequency",
            ),
        ] {
            for h in headers {
                for form in TableForm::ALL {
                    assert_eq!(canonical_name(h, form).as_deref(), Some(want), "{h}");
                }
            }
        }
    }

    #[test]
    fn abscissa_keys_round_trip() {
        for a in Abscissa::ALL {
            assert_eq!(Abscissa::from_key(a.key()), Some(a));
            // the key itself is a header too
            assert_eq!(
                column(a.key(), TableForm::Scanlan),
                Some(Column::Abscissa(a))
            );
        }
        assert_eq!(Abscissa::from_key("K"), None);
    }

    #[test]
    fn lower_case_k_is_refused() {
        for h in ["k", " k ", "1/k"] {
            assert!(is_ambiguous_k(h), "{h}");
            assert_eq!(canonical_name(h, TableForm::Scanlan), None, "{h}");
        }
        assert!(!is_ambiguous_k("K"));
        assert!(!is_ambiguous_k("1/K"));
    }

    #[test]
    fn derivative_names_by_form() {
        for (h, scanlan, polimi) in [
            ("H1", "H1", "h1"),
            ("H1*", "H1", "h1"),
            ("h1*", "H1", "h1"),
            ("H_1", "H1", "h1"),
            ("H_1*", "H1", "h1"),
            ("H1star", "H1", "h1"),
            ("H1STAR", "H1", "h1"),
            ("H*1", "H1", "h1"),
            ("H1^*", "H1", "h1"),
            ("A2*", "A2", "a2"),
            (" a6 ", "A6", "a6"),
            ("P3*", "P3", "p3"),
            ("p_5", "P5", "p5"),
            ("A*4", "A4", "a4"),
        ] {
            assert_eq!(
                canonical_name(h, TableForm::Scanlan).as_deref(),
                Some(scanlan),
                "{h}"
            );
            assert_eq!(
                canonical_name(h, TableForm::Namini1992).as_deref(),
                Some(scanlan),
                "{h}"
            );
            assert_eq!(
                canonical_name(h, TableForm::Polimi).as_deref(),
                Some(polimi),
                "{h}"
            );
        }
    }

    #[test]
    fn unknown_names() {
        for h in [
            "", "  ", "H", "H0", "H7", "H12", "B1", "Q2*", "H1**", "H*1*", "H_*1", "H 1", "U/N",
            "U", "velocity", "k", "H1 star", "A2x", "*A2", "U/(NB", "1/K*", "KK", "ω", "U/B",
        ] {
            for form in TableForm::ALL {
                assert_eq!(canonical_name(h, form), None, "{h:?}");
            }
        }
    }

    #[test]
    fn forms_by_name() {
        for f in TableForm::ALL {
            assert_eq!(TableForm::parse(f.as_str()), Some(f));
        }
        assert_eq!(TableForm::parse("simiu-scanlan"), None);
        assert_eq!(TableForm::parse("Polimi"), None);
    }
}
