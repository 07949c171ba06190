//! `pkflutter --solve-for` (src/analysis/solve_for.rs, docs/solve-for.md):
//! on several cases and inputs, re-running the case with the value found
//! (through `api::analyze`) gives the target governing flutter speed to
//! 10⁻⁹ relative; an unreachable target and bad arguments exit with status
//! 2, naming the best value or the argument.

use pkflutter::analysis::solve_for::{solve_for, Target};
use pkflutter::{ErrorCode, Options};
use serde_json::Value;
use std::process::Command;

fn example(name: &str) -> Value {
    let path = format!("{}/examples/{name}", env!("CARGO_MANIFEST_DIR"));
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn options() -> Options {
    Options {
        threads: Some(1),
        ..Options::default()
    }
}

/// Solve `pointer` of `name` for `target`, then re-run the case with the
/// value: its governing speed is the target to 1e-9 relative.
fn check(name: &str, pointer: &str, target: Target) -> pkflutter::analysis::solve_for::Solved {
    let case = example(name);
    let solved = solve_for(&case, pointer, target, &options())
        .unwrap_or_else(|e| panic!("{name} {pointer}: {e}"));
    assert_eq!(solved.parameter, pointer);
    let mut again = case.clone();
    *again.pointer_mut(pointer).unwrap() = Value::from(solved.value);
    let doc = pkflutter::api::analyze(&again, &options()).unwrap();
    let u = doc["governing"]["velocity_m_s"].as_f64().unwrap();
    assert_eq!(
        u, solved.velocity_m_s,
        "{name} {pointer}: the same U_f again"
    );
    let want = match target {
        Target::Speed(s) => {
            let kmh = case["wind"]["unit"] == "km/h";
            s / if kmh { 3.6 } else { 1.0 }
        }
        Target::Margin(m) => m * doc["design_speed_m_s"].as_f64().unwrap(),
    };
    assert!(
        (u - want).abs() <= 1e-9 * want,
        "{name} {pointer}: U_f {u} against the target {want}"
    );
    if let Target::Margin(m) = target {
        let margin = doc["governing"]["margin"].as_f64().unwrap();
        assert!((margin - m).abs() <= 1e-9 * m, "{name}: margin {margin}");
        assert_eq!(solved.margin, Some(margin));
    }
    assert!(solved.iterations >= 1 && solved.iterations <= 40);
    solved
}

#[test]
fn flat_plate_section_inputs_meet_the_target_speed() {
    let flat = "flat-plate-section.json";
    let s = check(
        flat,
        "/structure/section/modes/1/frequency_hz",
        Target::Speed(70.0),
    );
    assert!(s.value < 0.278, "a lower torsion frequency flutters lower");
    check(
        flat,
        "/structure/section/modes/0/frequency_hz",
        Target::Speed(79.0),
    );
    check(flat, "/structure/section/inertia", Target::Speed(70.0));
    check(flat, "/structure/section/mass", Target::Speed(78.0));
    check(flat, "/deck_width", Target::Speed(70.0));
    check(flat, "/air_density", Target::Speed(60.0));
}

/// The Luling-like profile: the +6° angle governs, so the steps are secant
/// steps (no derivative of an angle's flutter point); margins against its
/// design speed of 241 km/h, a target speed in its unit, km/h.
#[test]
fn profile_case_where_an_angle_governs() {
    let luling = "luling-like-profile.json";
    let s = check(
        luling,
        "/structure/section/modes/2/frequency_hz",
        Target::Margin(1.0),
    );
    assert!(s.value > 1.224);
    check(luling, "/structure/section/inertia", Target::Margin(0.7));
    check(luling, "/deck_width", Target::Speed(120.0));
}

#[test]
fn modal_stage_and_bridge_cases() {
    check(
        "iabse-2a-bb3.json",
        "/structure/modal/modes/8/frequency_hz",
        Target::Speed(75.0),
    );
    // a construction stage governs
    check(
        "frame-deck-stages.json",
        "/air_density",
        Target::Speed(500.0),
    );
    // the bridge's torsional stiffness, a parameter without an exact derivative
    check(
        "suspension-bridge-parameters.json",
        "/structure/suspension_bridge/deck/gj",
        Target::Speed(30.0),
    );
}

#[test]
fn unreachable_and_bad_arguments_are_errors_at_the_pointer() {
    let flat = example("flat-plate-section.json");
    // above the wind range's 80 m/s: never
    let e = solve_for(
        &flat,
        "/structure/section/mass",
        Target::Speed(85.0),
        &options(),
    )
    .unwrap_err();
    assert_eq!(e.first().code, ErrorCode::NoConvergence);
    assert_eq!(e.first().path, "/structure/section/mass");
    assert!(e.first().message.contains("best value found"), "{e}");
    let luling = example("luling-like-profile.json");
    // air density at the end of its range (10 kg/m³) still flutters above 0.5 × 241 km/h
    let e = solve_for(&luling, "/air_density", Target::Margin(0.5), &options()).unwrap_err();
    assert!(e.first().message.contains("range ends"), "{e}");
    let bad = |p: &str, t: Target| solve_for(&flat, p, t, &options()).unwrap_err();
    let e = bad("/nothing", Target::Speed(50.0));
    assert_eq!(
        (e.first().code, e.first().path.as_str()),
        (ErrorCode::InvalidInput, "/nothing")
    );
    assert!(e.first().message.contains("--solve-for"));
    let e = bad("/name", Target::Speed(50.0));
    assert!(e.first().message.contains("not a number"), "{e}");
    let e = bad("/air_density", Target::Margin(1.0));
    assert_eq!(e.first().path, "/design_speed");
    assert!(e.first().message.contains("--margin"));
    for t in [
        Target::Margin(0.0),
        Target::Margin(-1.0),
        Target::Speed(f64::NAN),
    ] {
        assert_eq!(bad("/air_density", t).first().code, ErrorCode::InvalidInput);
    }
}

fn cli(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_pkflutter"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap();
    (
        out.status.code().unwrap(),
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    )
}

#[test]
fn cli_prints_the_value_and_exits_2_on_bad_arguments() {
    let case = "examples/luling-like-profile.json";
    let pointer = "/structure/section/modes/2/frequency_hz";
    let (code, out, err) = cli(&["--solve-for", pointer, "--margin", "1", case]);
    assert_eq!(code, 0, "{err}");
    let v: Value = serde_json::from_str(&out).unwrap();
    let keys: Vec<&str> = v.as_object().unwrap().keys().map(String::as_str).collect();
    assert_eq!(
        keys,
        ["iterations", "margin", "parameter", "value", "velocity_m_s"]
    );
    assert_eq!(v["parameter"], pointer);
    assert!((v["margin"].as_f64().unwrap() - 1.0).abs() <= 1e-9);
    // the same through --target-speed in km/h, the case's unit
    let (code, out, _) = cli(&["--solve-for", pointer, "--target-speed", "241", case]);
    assert_eq!(code, 0);
    let w: Value = serde_json::from_str(&out).unwrap();
    assert!((w["value"].as_f64().unwrap() / v["value"].as_f64().unwrap() - 1.0).abs() < 1e-6);

    let (code, out, err) = cli(&[
        "--solve-for",
        "/structure/section/mass",
        "--target-speed",
        "85",
        "examples/flat-plate-section.json",
    ]);
    assert_eq!((code, out.as_str()), (2, ""));
    assert!(err.contains("best value found"), "{err}");
    for (args, names) in [
        (vec!["--solve-for", pointer, case], "--margin"),
        (
            vec![
                "--solve-for",
                pointer,
                "--margin",
                "1",
                "--target-speed",
                "3",
                case,
            ],
            "not both",
        ),
        (
            vec!["--solve-for", pointer, "--margin", "0", case],
            "--margin",
        ),
        (
            vec!["--solve-for", pointer, "--margin", "x", case],
            "--margin",
        ),
        (
            vec!["--solve-for", pointer, "--target-speed", "-5", case],
            "--target-speed",
        ),
        (vec!["--margin", "1", case], "--solve-for"),
        (vec!["--solve-for", "/nope", "--margin", "1", case], "/nope"),
        (
            vec!["--solve-for", "/name", "--margin", "1", case],
            "not a number",
        ),
        (
            vec![
                "--solve-for",
                "/air_density",
                "--margin",
                "1",
                "examples/flat-plate-section.json",
            ],
            "design_speed",
        ),
    ] {
        let (code, _, err) = cli(&args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(err.contains(names), "{args:?}: {err}");
    }
}
