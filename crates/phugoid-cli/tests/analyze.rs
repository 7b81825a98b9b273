//! `phugoid analyze` end to end: the built binary, its JSON, its exit codes and messages.

use phugoid_core::Method;
use std::io::Write;
use std::process::Command;
mod common;
use common::{json, phugoid};

fn case_file(text: &str) -> tempfile::NamedTempFile {
    let mut f = tempfile::Builder::new()
        .suffix(".toml")
        .tempfile()
        .expect("temp file");
    f.write_all(text.as_bytes()).expect("write");
    f
}

/// The paper's printed derivatives, without C_D/C_L and without scales.
const PAPER_DERIVATIVES: &str = "[derivatives]
rx = -0.00071
rz = -0.00556
rm = 0.0
rg = 0.00278
rx_alpha = 0.00030
rz_alpha = -0.03151
rm_alpha = -0.00220
rm_q = -0.03212
";

/// The Mechanics of Flight airplane in SI, written out by hand (W = 2800 lbf, S = 185 ft^2, b = 33 ft,
/// Iyy = 3000 slug ft^2, rho = 0.002377 slug/ft^3, V = 180 ft/s).
const MOF: &str = "[aircraft]
mass = 1270.0
wing_area = 17.187
chord = 1.7087
iyy = 4067.5
[condition]
airspeed = 54.864
density = 1.2251
[aero]
cl = 0.393
cd = 0.050
cl_alpha = 4.40
cd_alpha = 0.35
cm_alpha = -0.68
cm_q = -9.95
";

fn pair(v: &serde_json::Value) -> (f64, f64) {
    (v[0].as_f64().unwrap(), v[1].as_f64().unwrap())
}

fn round6(x: f64) -> f64 {
    (x * 1e6).round() / 1e6
}

#[test]
fn paper_example_exact_eigenvalue_to_the_printed_digits() {
    let j = json(&["analyze", "--example", "paper", "--format", "json"]);
    let (re, im) = pair(&j["modes"]["exact"]["eigenvalue"]);
    // Printed in the Results section: exp[(-0.000258 ± 0.003242i) tau].
    assert_eq!(round6(re), -0.000258);
    assert_eq!(round6(im), 0.003242);
    // The per-second eigenvalue and period follow from tau = 2 V0 t / cbar (Eq. 3), V0 = 54.864, cbar = 1.709.
    let k = 2.0 * 54.864 / 1.709;
    let (re_s, im_s) = pair(&j["modes"]["exact"]["eigenvalue_per_s"]);
    assert!((re_s - re * k).abs() < 1e-12 && (im_s - im * k).abs() < 1e-12);
    let period = j["modes"]["exact"]["period_s"].as_f64().unwrap();
    assert!((period - 2.0 * std::f64::consts::PI / (im * k)).abs() < 1e-9);
    let half = j["modes"]["exact"]["time_to_half_s"].as_f64().unwrap();
    assert!((half - std::f64::consts::LN_2 / (-re * k)).abs() < 1e-9);
    assert!(j["modes"]["exact"].get("time_to_double_s").is_none());
    // Eq. (38) with Eq. (20): printed -0.000257 ± 0.003233i.
    let (re, im) = pair(&j["modes"]["phillips_level"]["eigenvalue"]);
    assert_eq!((round6(re), round6(im)), (-0.000257, 0.003233));
    // The exact eigenvector as the paper prints it: unit 2-norm, altitude component real and positive.
    // (Its printed digits are the core's tests; here the CLI must carry the vector through unchanged.)
    let v = j["modes"]["exact"]["eigenvector"].as_array().unwrap();
    assert_eq!(v.len(), 6);
    let norm: f64 = v
        .iter()
        .map(|z| {
            let (a, b) = pair(z);
            a * a + b * b
        })
        .sum();
    assert!((norm - 1.0).abs() < 1e-12);
    let (z_re, z_im) = pair(&v[4]);
    assert!(z_re > 0.0 && z_im == 0.0);
    // Bloy's approximation, Eqs. (6)-(7), has no angle-of-attack component.
    let bloy = j["modes"]["bloy"]["eigenvector"].as_array().unwrap();
    assert_eq!(pair(&bloy[1]), (0.0, 0.0));
    // Every method of the method table is present for this example, and a short period.
    for m in Method::ALL.map(Method::name) {
        assert!(j["modes"].get(m).is_some(), "{m} missing");
    }
    assert!(j["short_period"]["eigenvalue"].is_array());
    // Ratios of Eqs. (35)-(37) from the printed derivatives, evaluated here independently.
    let (rz_a, rm_a, rm_q, rx_a, rg) = (-0.03151, -0.00220, -0.03212, 0.00030, 0.00278);
    let den = rm_a - rz_a * rm_q;
    let rs = rm_a / den;
    let rd = rx_a * rm_q / den;
    let rp = rg * rs * (rz_a + rm_q) / den;
    let r = &j["ratios"];
    assert!((r["stability"].as_f64().unwrap() - rs).abs() < 1e-12);
    assert!((r["pitch_damping"].as_f64().unwrap() - rd).abs() < 1e-12);
    assert!((r["phase_divergence"].as_f64().unwrap() - rp).abs() < 1e-12);
    for key in ["drag", "pitch", "phase", "total"] {
        assert!(j["damping_per_s"][key].is_f64(), "damping_per_s.{key}");
    }
}

#[test]
fn methods_needing_cd_over_cl_are_absent_without_it() {
    let f = case_file(PAPER_DERIVATIVES);
    let j = json(&["analyze", f.path().to_str().unwrap(), "--format", "json"]);
    let modes = j["modes"].as_object().unwrap();
    // Eqs. (11) and (38) need C_D/C_L; every other method applies here.
    assert!(!modes.contains_key("classic"));
    assert!(!modes.contains_key("phillips_level"));
    for m in Method::ALL {
        let present = modes.contains_key(m.name());
        assert_eq!(present, !m.needs_drag_to_lift(), "{m}: present = {present}");
    }
    // No scales: nothing in seconds.
    assert!(j.get("damping_per_s").is_none());
    assert!(j["modes"]["exact"].get("period_s").is_none());
    // The same exact eigenvalue as the built-in paper example.
    let (re, im) = pair(&j["modes"]["exact"]["eigenvalue"]);
    assert_eq!((round6(re), round6(im)), (-0.000258, 0.003242));
}

#[test]
fn text_report_of_the_default_example() {
    let out = phugoid(&["analyze"]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    for needle in [
        "Exact phugoid",
        "period",
        "damping ratio",
        "time to half",
        "phillips_level",
        "Rs =",
        "Short period",
        "Damping split",
    ] {
        assert!(text.contains(needle), "{needle} missing from\n{text}");
    }
}

#[test]
fn text_report_says_not_applicable() {
    let f = case_file(PAPER_DERIVATIVES);
    let out = phugoid(&["analyze", f.path().to_str().unwrap()]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("n/a: needs C_D/C_L"), "{text}");
}

#[test]
fn dimensional_case_file_gives_the_derivatives_of_eq_4() {
    let f = case_file(MOF);
    let j = json(&["analyze", f.path().to_str().unwrap(), "--format", "json"]);
    let d = &j["derivatives"];
    // Eq. (4) evaluated here from the file's numbers.
    let (m, s, c, iyy, v, rho, g) = (1270.0, 17.187, 1.7087, 4067.5, 54.864, 1.2251, 9.80665);
    let (cl, cd, cl_a, cd_a, cm_a, cm_q) = (0.393, 0.050, 4.40, 0.35, -0.68, -9.95);
    let k = rho * s * c / (2.0 * m);
    let k_m = rho * s * c * c * c / (8.0 * iyy);
    for (name, expected) in [
        ("rx", -k * cd),
        ("rz", -k * cl),
        ("rm", 0.0),
        ("rg", g * c / (2.0 * v * v)),
        ("rx_alpha", 0.5 * k * (cl - cd_a)),
        ("rz_alpha", 0.5 * k * (-cl_a - cd)),
        ("rm_alpha", k_m * cm_a),
        ("rm_q", k_m * cm_q),
    ] {
        let got = d[name].as_f64().unwrap();
        assert!(
            (got - expected).abs() <= 1e-12 * expected.abs().max(1e-3),
            "{name} = {got}, expected {expected}"
        );
    }
    assert!((j["cd_over_cl"].as_f64().unwrap() - cd / cl).abs() < 1e-15);
}

/// Run `analyze` on `text`, expect exit code 2 and one line on stderr containing every needle.
fn expect_error(text: &str, needles: &[&str]) {
    let f = case_file(text);
    let out = phugoid(&["analyze", f.path().to_str().unwrap()]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "stderr: {err}");
    assert!(out.stdout.is_empty());
    assert_eq!(
        err.trim_end().lines().count(),
        1,
        "one line expected: {err}"
    );
    for n in needles {
        assert!(err.contains(n), "{n:?} not in {err:?}");
    }
}

#[test]
fn unknown_key() {
    expect_error(&MOF.replace("cm_q =", "cmq ="), &["cmq", ":15:1:"]);
}

#[test]
fn unknown_table() {
    expect_error(&format!("{MOF}[engine]\npower = 1.0\n"), &["engine"]);
}

#[test]
fn missing_key() {
    expect_error(
        &MOF.replace("iyy = 4067.5\n", ""),
        &["aircraft.iyy", "missing"],
    );
    expect_error(
        &PAPER_DERIVATIVES.replace("rm_q = -0.03212\n", ""),
        &["derivatives.rm_q"],
    );
}

#[test]
fn nan_value() {
    expect_error(
        &MOF.replace("cm_alpha = -0.68", "cm_alpha = nan"),
        &["aero.cm_alpha", "NaN", "finite"],
    );
    expect_error(
        &PAPER_DERIVATIVES.replace("rx = -0.00071", "rx = nan"),
        &["derivatives.rx", "NaN"],
    );
}

#[test]
fn infinite_value() {
    expect_error(
        &MOF.replace("density = 1.2251", "density = inf"),
        &["condition.density", "inf"],
    );
}

#[test]
fn negative_mass() {
    expect_error(
        &MOF.replace("mass = 1270.0", "mass = -1270.0"),
        &["aircraft.mass", "-1270", "> 0"],
    );
}

#[test]
fn zero_airspeed_and_chord() {
    expect_error(
        &MOF.replace("airspeed = 54.864", "airspeed = 0.0"),
        &["condition.airspeed", "> 0"],
    );
    expect_error(
        &MOF.replace("chord = 1.7087", "chord = -1"),
        &["aircraft.chord"],
    );
}

#[test]
fn mass_and_weight_both_given() {
    expect_error(
        &MOF.replace("mass = 1270.0", "mass = 1270.0\nweight = 12455.0"),
        &["aircraft.mass", "aircraft.weight", "both"],
    );
}

#[test]
fn string_where_a_number_belongs() {
    expect_error(
        &MOF.replace("iyy = 4067.5", "iyy = \"heavy\""),
        &["iyy", ":5:"],
    );
}

#[test]
fn not_toml() {
    expect_error("this is not a case file\n{}", &[":1:"]);
}

#[test]
fn duplicated_key() {
    expect_error(
        &MOF.replace("iyy = 4067.5", "iyy = 4067.5\niyy = 4000.0"),
        &["iyy", ":6:"],
    );
}

#[test]
fn empty_file() {
    expect_error("", &["empty"]);
}

#[test]
fn missing_file_is_exit_2() {
    let out = phugoid(&["analyze", "/nonexistent/case.toml"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("/nonexistent/case.toml"));
}

#[test]
fn drag_polar_trim_case() {
    // Polar instead of cd/cd_alpha, altitude instead of density, no cl: trimmed.
    let text = "[aircraft]
weight = 12455.0
wing_area = 17.187
chord = 1.7087
iyy = 4067.5
[condition]
airspeed = 54.864
altitude = 0.0
[aero]
cl_alpha = 4.40
cm_alpha = -0.68
cm_q = -9.95
cd0 = 0.023
oswald = 0.8
aspect_ratio = 5.89
";
    let j = json(&[
        "analyze",
        case_file(text).path().to_str().unwrap(),
        "--format",
        "json",
    ]);
    // Trim: CL = W / (rho V^2 S / 2) with the ISA sea-level density 1.225 kg/m^3.
    let cl = 12455.0 / (0.5 * 1.225 * 54.864f64.powi(2) * 17.187);
    let cd = 0.023 + cl * cl / (std::f64::consts::PI * 0.8 * 5.89);
    let got = j["cd_over_cl"].as_f64().unwrap();
    // 1.225 is the standard's sea-level density to its 4 printed figures: compare to 1e-5.
    assert!(
        (got - cd / cl).abs() < 1e-5 * (cd / cl),
        "{got} vs {}",
        cd / cl
    );
}

#[test]
fn non_oscillatory_and_divergent_phugoids_are_results() {
    // Low pitch stability: the exact phugoid is two real roots (convergent).
    let low = case_file(&MOF.replace("cm_alpha = -0.68", "cm_alpha = -0.001"));
    let j = json(&["analyze", low.path().to_str().unwrap(), "--format", "json"]);
    let exact = &j["modes"]["exact"];
    assert_eq!(exact["oscillatory"], false);
    assert_eq!(exact["divergent"], false);
    assert!(exact.get("period_s").is_none());
    let roots = exact["roots"].as_array().unwrap();
    assert_eq!(roots[0][1].as_f64().unwrap(), 0.0);
    assert_eq!(roots[1][1].as_f64().unwrap(), 0.0);
    // The eigenvalue is the dominant (larger) real root.
    let (r0, r1) = (roots[0][0].as_f64().unwrap(), roots[1][0].as_f64().unwrap());
    assert_eq!(exact["eigenvalue"][0].as_f64().unwrap(), r0.max(r1));
    assert!(exact["time_to_half_s"].as_f64().unwrap() > 0.0);
    let text =
        String::from_utf8(phugoid(&["analyze", low.path().to_str().unwrap()]).stdout).unwrap();
    assert!(text.contains("NOT oscillatory"), "{text}");

    // Statically unstable: a real pair of opposite signs, divergent, no damping ratio.
    let unstable = case_file(&MOF.replace("cm_alpha = -0.68", "cm_alpha = 0.1"));
    let out = phugoid(&[
        "analyze",
        unstable.path().to_str().unwrap(),
        "--format",
        "json",
    ]);
    assert!(
        out.status.success(),
        "a statically unstable airplane is a result, not an error"
    );
    let j: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let exact = &j["modes"]["exact"];
    assert_eq!(exact["divergent"], true);
    assert!(exact["time_to_double_s"].as_f64().unwrap() > 0.0);
    assert!(exact.get("time_to_half_s").is_none());
    assert!(exact.get("damping_ratio").is_none());
    // Eq. (33) has no real natural frequency here: the method is absent and the reason given.
    assert!(j["modes"].get("phillips_quadratic").is_none());
    assert!(j["not_applicable"]["phillips_quadratic"].is_string());
}

/// A full disk on standard output is an error with exit code 2, not a panic; a closed pipe ends quietly.
#[test]
fn full_disk_on_stdout_is_exit_2_and_closed_pipe_is_quiet() {
    let full = std::fs::OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .expect("/dev/full exists on Linux");
    let out = Command::new(env!("CARGO_BIN_EXE_phugoid"))
        .args(["analyze", "--format", "json"])
        .stdout(full)
        .output()
        .expect("the phugoid binary runs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("standard output") && !stderr.contains("panicked"),
        "{stderr}"
    );

    let mut child = Command::new(env!("CARGO_BIN_EXE_phugoid"))
        .arg("analyze")
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("the phugoid binary runs");
    drop(child.stdout.take());
    let out = child.wait_with_output().expect("it ends");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        out.status.success() && !stderr.contains("panicked"),
        "{stderr}"
    );
}

/// The `key = value` lines of a case file, read here without the core's reader.
fn case_values(path: &str) -> std::collections::HashMap<String, f64> {
    std::fs::read_to_string(path)
        .expect("case file")
        .lines()
        .filter_map(|l| l.split_once('='))
        .filter_map(|(k, v)| Some((k.trim().to_owned(), v.trim().parse().ok()?)))
        .collect()
}

/// The full model on a published airplane: the JSON names the model "full" and its exact phugoid and short
/// period (1/s) are the eigenvalues of the dimensional 4x4 matrix in (u, w, q, theta) built here from the
/// case file as the textbook equations read:
/// `u' = x_u u + x_w w + x_q q - g cos(g0) theta`,
/// `(1 - z_wdot) w' = z_u u + z_w w + (z_q + V0) q - g sin(g0) theta`,
/// `q' = m_u u + m_w w + m_wdot w' + m_q q`, `theta' = q`.
#[test]
fn analyze_full_model_case_is_the_dimensional_matrix() {
    for file in [
        "examples/cases/boeing747_cruise.toml",
        "aircraft/f-4c-approach.toml",
    ] {
        let path = format!("{}/../../{file}", env!("CARGO_MANIFEST_DIR"));
        let r = json(&["analyze", &path, "--format", "json"]);
        assert_eq!(r["model"], "full", "{file}");
        assert!(r["derivatives"]["rm_alpha_dot"].as_f64().unwrap() != 0.0);
        assert!(r["modes"]["phillips_full"]["neglects"].is_string());
        // The natural frequency and the ratios are phillips_full's, labelled so, in the JSON and the text.
        let label = "Eq. (33'), phillips_full";
        assert_eq!(r["natural_frequency_equations"], label, "{file}");
        assert_eq!(r["ratios_equations"], "Eqs. 35'-37', phillips_full");
        assert_eq!(r["damping_form"], "Eq. (34)");
        let text = String::from_utf8(phugoid(&["analyze", &path]).stdout).unwrap();
        assert!(
            text.contains(&format!("Undamped natural frequency ({label})")),
            "{text}"
        );
        let c = case_values(&path);
        let k = |n: &str| c.get(n).copied().unwrap_or(0.0);
        let (v0, g, gamma) = (k("airspeed"), k("gravity"), k("climb_angle"));
        let mw = 1.0 - k("z_wdot");
        let w_row = [
            k("z_u") / mw,
            k("z_w") / mw,
            (k("z_q") + v0) / mw,
            -g * gamma.sin() / mw,
        ];
        let a = nalgebra::Matrix4::new(
            k("x_u"),
            k("x_w"),
            k("x_q"),
            -g * gamma.cos(),
            w_row[0],
            w_row[1],
            w_row[2],
            w_row[3],
            k("m_u") + k("m_wdot") * w_row[0],
            k("m_w") + k("m_wdot") * w_row[1],
            k("m_q") + k("m_wdot") * w_row[2],
            k("m_wdot") * w_row[3],
            0.0,
            0.0,
            1.0,
            0.0,
        );
        let mut ev: Vec<(f64, f64)> = a
            .complex_eigenvalues()
            .iter()
            .filter(|z| z.im > 0.0)
            .map(|z| (z.re, z.im))
            .collect();
        ev.sort_by(|x, y| x.1.total_cmp(&y.1));
        assert_eq!(ev.len(), 2, "{file}: two oscillatory pairs");
        for (mode, want) in [
            (&r["modes"]["exact"]["eigenvalue_per_s"], ev[0]),
            (&r["short_period"]["eigenvalue_per_s"], ev[1]),
        ] {
            let got = (mode[0].as_f64().unwrap(), mode[1].as_f64().unwrap());
            let err = ((got.0 - want.0).powi(2) + (got.1 - want.1).powi(2)).sqrt()
                / (want.0.powi(2) + want.1.powi(2)).sqrt();
            assert!(err < 1e-9, "{file}: {got:?} vs nalgebra {want:?} ({err:e})");
        }
        // phillips_full's natural frequency in rad/s beside the dimensional matrix's phugoid |lambda|.
        let wn = r["natural_frequency_per_s"].as_f64().unwrap();
        let exact = (ev[0].0.powi(2) + ev[0].1.powi(2)).sqrt();
        eprintln!("{file}: Eq. (33') {wn} rad/s, exact |lambda| {exact} rad/s");
        assert!((wn - exact).abs() < 0.05 * exact, "{file}: {wn} vs {exact}");
    }
}
