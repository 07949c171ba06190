//! Per-mode onsets (`modes[i].onset`): each mode's first δ = 0 crossing,
//! refined like the flutter point; the critical mode's onset is the flutter
//! point itself, the others do not depend on the sweep step.

mod common;
/// The result document of a case given as JSON.
fn analyze(v: &serde_json::Value) -> Result<serde_json::Value, pkflutter::Error> {
    pkflutter::api::analyze(v, &Default::default())
}
use serde_json::Value;

fn files() -> Vec<String> {
    let mut out = Vec::new();
    for dir in ["examples", "tests/data/validation"] {
        for e in std::fs::read_dir(common::root().join(dir)).unwrap() {
            let p = e.unwrap().path();
            if p.extension().is_some_and(|x| x == "json") {
                out.push(format!(
                    "{dir}/{}",
                    p.file_name().unwrap().to_string_lossy()
                ));
            }
        }
    }
    out.sort();
    out
}

fn numbers(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

/// Every structure of a result that has modes: main and stages.
fn structures(r: &Value) -> Vec<&Value> {
    std::iter::once(r)
        .chain(r["stages"].as_array().into_iter().flatten())
        .collect()
}

#[test]
fn onsets_bracket_the_first_crossing_and_the_critical_one_is_flutter() {
    let mut non_critical = 0;
    for file in files() {
        let r = analyze(&common::load(&file)).unwrap();
        for s in structures(&r) {
            for m in s["modes"].as_array().unwrap() {
                let u = numbers(&m["curve"]["velocity_m_s"]);
                let d = numbers(&m["curve"]["delta"]);
                let first = (1..d.len()).find(|&k| d[k - 1] < 0.0 && d[k] >= 0.0);
                let starts_unstable = d.first().is_some_and(|x| *x >= 0.0);
                let onset = &m["onset"];
                match first.filter(|_| !starts_unstable) {
                    None => assert!(onset.is_null(), "{file} {}: {onset}", m["name"]),
                    Some(k) => {
                        let v = onset["velocity_m_s"].as_f64().unwrap();
                        assert!(
                            u[k - 1] <= v && v <= u[k],
                            "{file} {}: {v} not in [{}, {}]",
                            m["name"],
                            u[k - 1],
                            u[k]
                        );
                        assert_eq!(onset["velocity_km_h"].as_f64().unwrap(), v * 3.6);
                        let f = numbers(&m["curve"]["frequency_hz"]);
                        let (lo, hi) = (f[k - 1].min(f[k]), f[k - 1].max(f[k]));
                        let fo = onset["frequency_hz"].as_f64().unwrap();
                        assert!(
                            fo > 0.9 * lo && fo < 1.1 * hi,
                            "{file}: frequency {fo} vs {lo}..{hi}"
                        );
                        if s["flutter"]["mode"] == m["name"] {
                            for key in ["velocity_m_s", "velocity_km_h", "frequency_hz"] {
                                assert_eq!(onset[key], s["flutter"][key], "{file}: {key}");
                            }
                        } else {
                            non_critical += 1;
                            if let Some(fl) = s["flutter"]["velocity_m_s"].as_f64() {
                                assert!(v >= fl, "{file}: an onset below the flutter speed");
                            }
                        }
                    }
                }
            }
        }
    }
    assert!(
        non_critical > 0,
        "some example has a non-critical mode that crosses"
    );
}

#[test]
fn onsets_do_not_depend_on_the_sweep_step() {
    let mut compared = 0;
    for file in [
        "examples/frame-deck-stages.json",
        "tests/data/validation/modal-coupled.json",
    ] {
        let case = common::load(file);
        let coarse = analyze(&case).unwrap();
        let mut fine_case = case.clone();
        let step = case["wind"]["u_step"].as_f64().unwrap();
        fine_case["wind"]["u_step"] = (step / 3.0).into();
        let fine = analyze(&fine_case).unwrap();
        for (a, b) in structures(&coarse).into_iter().zip(structures(&fine)) {
            for (ma, mb) in a["modes"]
                .as_array()
                .unwrap()
                .iter()
                .zip(b["modes"].as_array().unwrap())
            {
                let (Some(ua), Some(ub)) = (
                    ma["onset"]["velocity_m_s"].as_f64(),
                    mb["onset"]["velocity_m_s"].as_f64(),
                ) else {
                    continue;
                };
                assert!(
                    (ua - ub).abs() <= 1e-7 * ua,
                    "{file} {}: {ua} vs {ub}",
                    ma["name"]
                );
                let (fa, fb) = (
                    ma["onset"]["frequency_hz"].as_f64().unwrap(),
                    mb["onset"]["frequency_hz"].as_f64().unwrap(),
                );
                assert!(
                    (fa - fb).abs() <= 1e-6 * fa,
                    "{file} {}: {fa} vs {fb}",
                    ma["name"]
                );
                compared += 1;
            }
        }
    }
    assert!(compared >= 3, "{compared} onsets compared");
}

#[test]
fn profile_angles_report_no_modes() {
    let r = analyze(&common::load("examples/luling-like-profile.json")).unwrap();
    for p in r["profile"].as_array().unwrap() {
        assert!(p.get("modes").is_none());
    }
}
