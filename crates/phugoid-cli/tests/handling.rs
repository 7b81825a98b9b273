//! Handling-qualities levels end to end: `[aircraft] class` and `[condition] category` in a case file,
//! `--category` / `--class` over them, the JSON layout of `handling_qualities`, the sweep's level columns.

use std::io::Write;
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

/// The Mechanics of Flight airplane in SI (as in tests/analyze.rs), with a class and a category.
const MOF: &str = "[aircraft]
mass = 1270.0
wing_area = 17.187
chord = 1.7087
iyy = 4067.5
class = \"I\"
[condition]
airspeed = 54.864
density = 1.2251
category = \"A\"
[aero]
cl = 0.393
cd = 0.050
cl_alpha = 4.40
cd_alpha = 0.35
cm_alpha = -0.68
cm_q = -9.95
";

fn f(v: &serde_json::Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

fn level(v: &serde_json::Value) -> u64 {
    v.as_u64().unwrap_or_else(|| panic!("not a level: {v}"))
}

#[test]
fn case_file_class_and_category_give_the_issue_layout() {
    let file = case_file(MOF);
    let path = file.path().to_str().unwrap();
    let r = json(&["analyze", path, "--format", "json"]);
    let hq = &r["handling_qualities"];
    assert_eq!(hq["category"], "A");
    assert_eq!(hq["class"], "I");
    // The phugoid: level, damping ratio (the exact mode's), clause.
    let ph = &hq["phugoid"];
    assert!((1..=4).contains(&level(&ph["level"])));
    assert_eq!(
        f(&ph["damping_ratio"]),
        f(&r["modes"]["exact"]["damping_ratio"])
    );
    assert!(ph["time_to_double_s"].is_null());
    assert!(ph["clause"].as_str().unwrap().contains("3.2.1.2"));
    // Only the chosen category.
    let sp = &hq["short_period"];
    assert!(sp["B"].is_null() && sp["C"].is_null(), "{sp}");
    let a = &sp["A"];
    let zeta = f(&r["short_period"]["damping_ratio"]);
    assert_eq!(f(&a["damping"]["value"]), zeta);
    let want_damping = if (0.35..=1.30).contains(&zeta) {
        1
    } else if (0.25..=2.0).contains(&zeta) {
        2
    } else if zeta >= 0.15 {
        3
    } else {
        4
    };
    assert_eq!(level(&a["damping"]["level"]), want_damping);
    // CAP = omega_sp^2 / (n/alpha), n/alpha = qbar S C_L,alpha / W, from the file's numbers.
    let n_alpha = 0.5 * 1.2251 * 54.864_f64.powi(2) * 17.187 * 4.40 / (1270.0 * 9.80665);
    let w2 = f(&r["short_period"]["undamped_frequency_per_s"]).powi(2);
    let cap = f(&a["cap"]["value"]);
    assert!(
        (cap - w2 / n_alpha).abs() <= 1e-12 * cap,
        "{cap} {}",
        w2 / n_alpha
    );
    assert!((1..=4).contains(&level(&a["cap"]["level"])));
    assert_eq!(
        level(&a["level"]),
        level(&a["damping"]["level"]).max(level(&a["cap"]["level"]))
    );
}

#[test]
fn flags_override_the_file_and_no_category_reports_every_one() {
    let file = case_file(MOF);
    let path = file.path().to_str().unwrap();
    let r = json(&[
        "analyze",
        path,
        "--format",
        "json",
        "--category",
        "C",
        "--class",
        "III",
    ]);
    let hq = &r["handling_qualities"];
    assert_eq!(
        (hq["category"].as_str(), hq["class"].as_str()),
        (Some("C"), Some("III"))
    );
    assert!(hq["short_period"]["A"].is_null() && hq["short_period"]["C"].is_object());
    assert_eq!(hq["short_period"]["C"]["cap"]["class_group"], "II-L, III");

    let bare = case_file(
        &MOF.replace("class = \"I\"\n", "")
            .replace("category = \"A\"\n", ""),
    );
    let r = json(&["analyze", bare.path().to_str().unwrap(), "--format", "json"]);
    let hq = &r["handling_qualities"];
    assert!(hq["category"].is_null() && hq["class"].is_null());
    for c in ["A", "B", "C"] {
        assert!(hq["short_period"][c]["damping"]["level"].is_u64(), "{c}");
    }
}

#[test]
fn bad_names_are_exit_2_with_the_field() {
    let out = phugoid(&["analyze", "--category", "D"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("--category") && err.contains("A, B, C"),
        "{err}"
    );
    let file = case_file(&MOF.replace("class = \"I\"", "class = \"V\""));
    let out = phugoid(&["analyze", file.path().to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains(":6:9:") && err.contains("aircraft.class = \"V\""),
        "{err}"
    );
}

#[test]
fn text_report_has_the_table() {
    let out = phugoid(&["analyze", "--category", "B"]);
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("Handling qualities (MIL-F-8785C"), "{text}");
    let sp_rows = text
        .lines()
        .filter(|l| l.trim_start().starts_with("short period"))
        .collect::<Vec<_>>();
    assert!(
        !sp_rows.is_empty() && sp_rows.iter().all(|l| l.contains(" B ")),
        "{sp_rows:?}"
    );
}

#[test]
fn sweep_has_the_level_columns_of_the_chosen_category() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("s.csv");
    let args = [
        "sweep",
        "--param",
        "cm_alpha",
        "--from",
        "-0.05",
        "--to",
        "-3",
        "--steps",
        "7",
        "--log",
        "--category",
        "C",
        "-q",
        "-o",
    ];
    let mut all: Vec<&str> = args.to_vec();
    all.push(csv.to_str().unwrap());
    let out = phugoid(&all);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(&csv).unwrap();
    let header: Vec<&str> = text
        .lines()
        .find(|l| !l.starts_with('#'))
        .unwrap()
        .split(',')
        .collect();
    assert!(header.contains(&"exact_phugoid_level"));
    assert!(header.contains(&"exact_short_period_level"));
    assert!(!header
        .iter()
        .any(|h| h.starts_with("exact_short_period_level_")));
    let k = header
        .iter()
        .position(|h| *h == "exact_short_period_level")
        .unwrap();
    let rows: Vec<Vec<&str>> = text
        .lines()
        .filter(|l| !l.starts_with('#'))
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    assert_eq!(rows.len(), 7);
    for r in &rows {
        let v: f64 = r[k].parse().unwrap();
        assert!([1.0, 2.0, 3.0, 4.0].contains(&v), "{}", r[k]);
    }
    // Without a category: one short-period column per category.
    let out = phugoid(&[
        "sweep", "--param", "cm_alpha", "--from", "-0.5", "--to", "-1", "--steps", "2", "-q",
    ]);
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    for c in ["A", "B", "C"] {
        assert!(
            text.contains(&format!("exact_short_period_level_{c}")),
            "{c}"
        );
    }
}

#[test]
fn sensitivities_in_json_and_the_text_ranking() {
    let file = case_file(MOF);
    let r = json(&["analyze", file.path().to_str().unwrap(), "--format", "json"]);
    let s = &r["sensitivities"];
    for key in [
        "mass",
        "wing_area",
        "chord",
        "iyy",
        "airspeed",
        "density",
        "gravity",
        "cl",
        "cd",
        "cl_alpha",
        "cd_alpha",
        "cm_alpha",
        "cm_q",
    ] {
        for mode in ["phugoid", "short_period"] {
            let e = &s[mode][key];
            assert!(
                e["eigenvalue"][0].is_f64() && e["eigenvalue_per_s"][1].is_f64(),
                "{mode} {key}: {e}"
            );
            assert!(
                e["damping_ratio"].is_f64() && e["damping_ratio_elasticity"].is_f64(),
                "{mode} {key}"
            );
        }
    }
    // The text ranks five inputs by |elasticity|, as "+10% key: zeta +x% (phillips +y%, phillips_full
    // +w%)" with x = 10 x elasticity, y and w the same of the two approximations' predictions.
    let out = phugoid(&["analyze", file.path().to_str().unwrap()]);
    let text = String::from_utf8_lossy(&out.stdout);
    let lines: Vec<&str> = text
        .lines()
        .filter(|l| l.trim_start().starts_with("+10% "))
        .collect();
    assert_eq!(lines.len(), 5, "{text}");
    let mut last = f64::INFINITY;
    for l in lines {
        let (key, rest) = l.trim_start()["+10% ".len()..]
            .split_once(": zeta ")
            .unwrap();
        let (exact, phillips) = rest.split_once(" (phillips ").unwrap();
        let pct: f64 = exact.trim_end_matches('%').parse().unwrap();
        let el = f(&s["phugoid"][key]["damping_ratio_elasticity"]);
        assert!((pct - 10.0 * el).abs() <= 0.006, "{key} {pct} {el}");
        let (phillips, full) = phillips.split_once(", phillips_full ").unwrap();
        for (name, text) in [("phillips", phillips), ("phillips_full", full)] {
            let pp: f64 = text
                .trim_end_matches("%)")
                .trim_end_matches('%')
                .parse()
                .unwrap();
            let ep = f(&s["approximations"][name]["phugoid"][key]["damping_ratio_elasticity"]);
            assert!((pp - 10.0 * ep).abs() <= 0.006, "{name} {key} {pp} {ep}");
        }
        assert!(pct.abs() <= last + 0.01);
        last = pct.abs();
    }
}
