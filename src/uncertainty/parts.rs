//! A Monte Carlo run split across machines (docs/cluster.md): each part is
//! samples START .. START+COUNT of the case's run as JSON lines
//! ([`part_lines`], `pkflutter --samples START:COUNT`), and the parts are
//! merged back into the run's samples in order ([`merge`],
//! `pkflutter --merge-samples`). Sample i depends only on the case and i
//! ([`super::monte_carlo`]), so the merged summary is that of one run, bit
//! for bit.
//!
//! Each line carries what identifies its run, so that parts of different
//! runs are never mixed silently: the case's fingerprint ([`fingerprint`]),
//! the seed, the run's sample count and pkflutter's version (another
//! version may compute another last bit).

use super::monte_carlo::spec_of;
use super::sample_json;
use crate::case::Case;
use crate::error::{Error, ErrorCode};
use crate::solver::first_crossing::FirstCrossing;
use serde_json::{json, Value};

/// The fingerprint of a case: FNV-1a (64 bits) of its JSON written
/// compactly with the keys of every object in order, so that reformatting
/// or reordering the file does not change it and any change of a value
/// does. Not a cryptographic hash: it guards against mixing up parts by
/// mistake, not against forgery (a library would add a dependency for 12
/// lines).
pub fn fingerprint(case_json: &Value) -> String {
    // serde_json's Map is a BTreeMap (no `preserve_order`): keys in order
    let text = serde_json::to_string(case_json).unwrap_or_default();
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in text.bytes() {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    format!("fnv1a64:{h:016x}")
}

/// Samples `start` .. `start + count` of the run as JSON lines, one sample
/// per line: `{"case", "seed", "samples", "version", "sample", "outcome",
/// "velocity_m_s"}` (`samples` the run's count, `sample` the index).
pub fn part_lines(
    case: &Case,
    case_json: &Value,
    start: usize,
    count: usize,
) -> Result<String, Error> {
    let spec = spec_of(case)?;
    let list = super::monte_carlo::samples(case, start, count)?;
    let id = fingerprint(case_json);
    let mut out = String::new();
    for (i, s) in list.iter().enumerate() {
        let mut line = json!({
            "case": id,
            "seed": spec.seed,
            "samples": spec.samples,
            "version": env!("CARGO_PKG_VERSION"),
            "sample": start + i,
        });
        if let (Value::Object(o), Value::Object(sample)) = (&mut line, sample_json::to_json(s)) {
            o.extend(sample);
        }
        out.push_str(&line.to_string());
        out.push('\n');
    }
    Ok(out)
}

/// Where a sample came from, for messages.
#[derive(Clone)]
struct Origin<'a> {
    part: &'a str,
    line: usize,
}

impl std::fmt::Display for Origin<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} line {}", self.part, self.line)
    }
}

/// The run's samples, in order, from `parts` (each a (name, text) of JSON
/// lines as [`part_lines`] writes them): every sample of the run exactly
/// once, each of this case (fingerprint), seed, sample count and version.
/// Anything else is refused with `invalid_input`, naming the part and line
/// (a sample given twice: both places; missing samples: their ranges).
pub fn merge(
    case: &Case,
    case_json: &Value,
    parts: &[(String, String)],
) -> Result<Vec<FirstCrossing>, Error> {
    let spec = spec_of(case)?;
    let id = fingerprint(case_json);
    let version = env!("CARGO_PKG_VERSION");
    let mut slots: Vec<Option<(FirstCrossing, Origin)>> = vec![None; spec.samples];
    let mut problems: Vec<String> = Vec::new();
    for (name, text) in parts {
        for (n, raw) in text.lines().enumerate() {
            if raw.trim().is_empty() {
                continue;
            }
            let at = Origin {
                part: name,
                line: n + 1,
            };
            match read_line(raw, &id, spec.seed, spec.samples, version) {
                Err(why) => problems.push(format!("{at}: {why}")),
                Ok((index, sample)) => match &slots[index] {
                    Some((_, first)) => problems.push(format!(
                        "{at}: sample {index} is also in {first}; each sample must be given once"
                    )),
                    None => slots[index] = Some((sample, at)),
                },
            }
            if problems.len() >= 20 {
                break;
            }
        }
    }
    let missing = missing_ranges(&slots);
    if !missing.is_empty() {
        problems.push(format!(
            "samples {} of the run's {} (uncertainty.samples) are in no part",
            missing.join(", "),
            spec.samples
        ));
    }
    if !problems.is_empty() {
        return Err(Error::one(
            ErrorCode::InvalidInput,
            "",
            format!(
                "the parts do not make up the case's Monte Carlo run: {}",
                problems.join("; ")
            ),
        ));
    }
    Ok(slots.into_iter().flatten().map(|(s, _)| s).collect())
}

/// One line: its sample's index and outcome, or why it is not of this run.
fn read_line(
    raw: &str,
    id: &str,
    seed: u64,
    total: usize,
    version: &str,
) -> Result<(usize, FirstCrossing), String> {
    let v: Value = serde_json::from_str(raw).map_err(|e| format!("not a JSON line ({e})"))?;
    let field = |k: &str| v.get(k).cloned().unwrap_or(Value::Null);
    if field("case") != json!(id) {
        return Err(format!(
            "the sample is of another case (fingerprint {}, this case's is {id})",
            field("case")
        ));
    }
    if field("seed") != json!(seed) {
        return Err(format!(
            "the sample is of seed {}, the case's is {seed}",
            field("seed")
        ));
    }
    if field("samples") != json!(total) {
        return Err(format!(
            "the sample is of a run of {} samples, the case's has {total}",
            field("samples")
        ));
    }
    if field("version") != json!(version) {
        return Err(format!(
            "the sample was computed by pkflutter {}, this is {version}: compute every part with one version",
            field("version")
        ));
    }
    let index = v
        .get("sample")
        .and_then(Value::as_u64)
        .filter(|&i| (i as usize) < total)
        .ok_or_else(|| {
            format!(
                "\"sample\" is {}, expected 0 to {}",
                field("sample"),
                total - 1
            )
        })? as usize;
    let mut sample = serde_json::Map::new();
    for k in ["outcome", "velocity_m_s"] {
        sample.insert(k.into(), field(k));
    }
    let one = sample_json::read(&Value::Array(vec![Value::Object(sample)]), "", None)
        .map_err(|e| e.problems[0].message.clone())?;
    Ok((index, one[0]))
}

/// The index ranges of the empty slots, as "a-b" or "a".
fn missing_ranges<T>(slots: &[Option<T>]) -> Vec<String> {
    let mut out = Vec::new();
    let mut i = 0;
    while i < slots.len() {
        if slots[i].is_some() {
            i += 1;
            continue;
        }
        let start = i;
        while i < slots.len() && slots[i].is_none() {
            i += 1;
        }
        out.push(if i - start == 1 {
            start.to_string()
        } else {
            format!("{start}-{}", i - 1)
        });
        if out.len() >= 10 {
            out.push("…".into());
            break;
        }
    }
    out
}
