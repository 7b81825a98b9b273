//! The reports of `phugoid analyze`: the text a flight-dynamics engineer reads at a glance, and the JSON
//! object (the core's [`Report`]). Both are built from a core [`Analysis`]; nothing here solves anything. The only
//! arithmetic is presentation: relative errors of an approximation against the exact result and
//! percentages of the damping split.

use phugoid_core::case_file::{keys, Key, Table, Units};
use phugoid_core::handling::{Category, ClassGroup};
use phugoid_core::import::Provenance;
use phugoid_core::mode::AmplitudeTime;
use phugoid_core::report::{HandlingInputs, HandlingReport, Report};
use phugoid_core::sensitivity::{ModeSensitivities, Sensitivities};
use phugoid_core::{Analysis, Complex64, Method, ModeSolution, Roots};
use std::fmt::Write;

/// Where the analysed model came from, for the report's title.
pub struct Source {
    /// One line naming the case.
    pub title: String,
    /// Extra lines (e.g. the resolved dimensional case: trimmed C_L, density from altitude).
    pub details: Vec<String>,
    /// n/alpha and the criteria of the handling-qualities verdict.
    pub handling: HandlingInputs,
    /// The exact modes' sensitivities to the case's inputs (the core's), when they can be computed.
    pub sensitivities: Option<Sensitivities>,
    /// The units the text report prints dimensional inputs in (the JSON report is SI).
    pub units: Units,
    /// Where the case's keys came from, when it is more than a case file (an import, overrides).
    pub provenance: Option<Provenance>,
}

/// `si` (the value of `key`, SI and per radian) in `units` with its unit: `180.0 ft/s`.
pub fn quantity(units: Units, key: &Key, si: f64, digits: i32) -> String {
    let v = sig(units.from_si(key, si), digits);
    match units.unit(key) {
        "" => v,
        unit => format!("{v} {unit}"),
    }
}

/// The provenance of a case: every key with its value, origin and source, what the import does not give,
/// the import's notes.
fn provenance_block(out: &mut String, p: &Provenance, units: Units) {
    let _ = writeln!(
        out,
        "\nCase keys and where they came from (an imported key is given, converted, derived or assumed)"
    );
    for k in &p.keys {
        let value = k
            .key
            .split_once('.')
            .and_then(|(t, n)| keys::find(Table::from_name(t)?, n))
            .map_or_else(|| sig(k.value, 6), |key| quantity(units, key, k.value, 6));
        let _ = writeln!(
            out,
            "  {:<22} {:>22}  {:<9}  {}",
            k.key, value, k.origin, k.source
        );
    }
    if !p.not_given.is_empty() {
        let _ = writeln!(out, "Not given by the import");
        for g in &p.not_given {
            let _ = writeln!(out, "  {}: {}", g.key, g.reason);
        }
    }
    if !p.notes.is_empty() {
        let _ = writeln!(out, "Notes");
        for n in &p.notes {
            let _ = writeln!(out, "  {n}");
        }
    }
}

// ---------------------------------------------------------------------------------------------------------
// Formatting helpers (pure presentation).

pub use phugoid_report::format::sig;
use phugoid_report::format::{complex_rel_percent, decimals_for, rel_percent};

/// `re ± im i` with 4 significant digits of the larger part, both parts to the same decimals (as the paper
/// prints its eigenvalues, e.g. `-0.000258 ± 0.003242i`).
fn pair(z: Complex64) -> String {
    let d = decimals_for(&[z.re, z.im], 4);
    if z.im == 0.0 {
        format!("{:.*}", d, z.re)
    } else {
        format!("{:.*} ± {:.*}i", d, z.re, d, z.im.abs())
    }
}

/// The roots of a mode in words: `re ± im i` or `real: a, b`.
fn roots_text(roots: &Roots, scale: f64) -> String {
    match roots {
        Roots::Oscillatory(l) => pair(l.0 * scale),
        Roots::Real([a, b]) => {
            let d = decimals_for(&[a * scale, b * scale], 4);
            format!("real {:.*}, {:.*}", d, a * scale, d, b * scale)
        }
    }
}

fn stability_words(roots: &Roots) -> &'static str {
    match (roots.is_oscillatory(), roots.is_divergent()) {
        (true, false) => "oscillatory, convergent",
        (true, true) => "oscillatory, DIVERGENT",
        (false, false) => "NOT oscillatory (two real roots), convergent",
        (false, true) => "NOT oscillatory (two real roots), DIVERGENT",
    }
}

// ---------------------------------------------------------------------------------------------------------
// Text report.

/// Lines describing one mode (exact phugoid or short period): eigenvalue per tau and 1/s, period,
/// damping ratio, time to half or double, and its class.
fn mode_block(out: &mut String, analysis: &Analysis, mode: &ModeSolution) {
    let _ = writeln!(
        out,
        "  eigenvalue      {}  per tau",
        roots_text(&mode.roots, 1.0)
    );
    if let Some(s) = analysis.scales() {
        let _ = writeln!(
            out,
            "                  {}  1/s",
            roots_text(&mode.roots, s.rate_factor())
        );
    }
    if let Some(c) = analysis.characteristics(mode) {
        if let Some(p) = c.period {
            let _ = writeln!(out, "  period          {} s", sig(p.0, 4));
        }
        let _ = writeln!(
            out,
            "  frequency       {} rad/s undamped, {} rad/s damped",
            sig(c.undamped_frequency.0, 4),
            sig(c.damped_frequency.0, 4)
        );
        match c.damping_ratio {
            Some(z) => {
                let _ = writeln!(out, "  damping ratio   {}", sig(z, 4));
            }
            None => {
                let _ = writeln!(
                    out,
                    "  damping ratio   undefined (real roots of opposite sign)"
                );
            }
        }
        match c.amplitude_time {
            Some(AmplitudeTime::Half(t)) => {
                let _ = writeln!(out, "  time to half    {} s", sig(t.0, 4));
            }
            Some(AmplitudeTime::Double(t)) => {
                let _ = writeln!(out, "  time to double  {} s", sig(t.0, 4));
            }
            None => {
                let _ = writeln!(out, "  amplitude       neutral (zero real part)");
            }
        }
    } else if let Some(z) = mode.roots.damping_ratio() {
        let _ = writeln!(out, "  damping ratio   {}", sig(z, 4));
    }
    let _ = writeln!(out, "  {}", stability_words(&mode.roots));
}

/// The text report of one analysis.
pub fn text(analysis: &Analysis, source: &Source) -> String {
    let mut out = String::new();
    let m = &analysis.model;
    let _ = writeln!(out, "Phugoid analysis: {}", source.title);
    for line in &source.details {
        let _ = writeln!(out, "  {line}");
    }
    match m.scales {
        Some(s) => {
            let shown = |table, name, si: f64, digits| {
                keys::find(table, name).map_or_else(
                    || sig(si, digits),
                    |key| quantity(source.units, key, si, digits),
                )
            };
            let _ = writeln!(
                out,
                "  V0 = {}, cbar = {}; 1 tau = cbar/2V0 = {} s",
                shown(Table::Condition, "airspeed", s.airspeed.0, 5),
                shown(Table::Aircraft, "chord", s.chord.0, 4),
                sig(s.seconds_per_tau(), 4)
            );
        }
        None => {
            let _ = writeln!(
                out,
                "  no airspeed and chord given: results per unit tau only"
            );
        }
    }
    match m.cd_over_cl {
        Some(r) => {
            let _ = writeln!(out, "  C_D/C_L = {}", sig(r, 4));
        }
        None => {
            let _ = writeln!(
                out,
                "  C_D/C_L not given: classic (Eq. 11) and phillips_level (Eq. 38) do not apply"
            );
        }
    }

    if m.kind() == phugoid_core::longitudinal::ModelKind::Full {
        let _ = writeln!(
            out,
            "  model: full (alpha-dot, pitch-rate forces, speed derivatives, climb); the paper's \
             approximations see R_x, R_z, R_M with their speed parts and neglect the other new terms"
        );
    }

    if let Some(p) = &source.provenance {
        provenance_block(&mut out, p, source.units);
    }

    let exact = &analysis.exact.phugoid;
    let _ = writeln!(out, "\nExact phugoid (Eq. 1)");
    mode_block(&mut out, analysis, exact);

    // Approximations beside the exact result.
    let _ = writeln!(out, "\nApproximations (error relative to exact)");
    // Literal cells keep the header aligned with the row format below.
    #[allow(clippy::write_literal)]
    let _ = writeln!(
        out,
        "  {:<19} {:<26} {:>9} {:>9} {:>8} {:>9} {:>8}  {}",
        "method", "eigenvalue per tau", "|err|", "period s", "err", "zeta", "err", "equations"
    );
    let exact_period = analysis
        .characteristics(exact)
        .and_then(|c| c.period.map(|p| p.0));
    let exact_zeta = exact.roots.damping_ratio();
    for a in &analysis.approximations {
        let name = a.method.name();
        let eqs = a.method.equations();
        match &a.result {
            Err(why) => {
                let _ = writeln!(out, "  {name:<19} n/a: {why}");
            }
            Ok(sol) => match sol.roots {
                Roots::Real([a, b]) => {
                    let roots = format!("real {}, {}", sig(a, 3), sig(b, 3));
                    let zeta = sol.roots.damping_ratio();
                    let z_err = match (zeta, exact_zeta) {
                        (Some(z), Some(ze)) => rel_percent(z, ze),
                        _ => "-".into(),
                    };
                    let _ = writeln!(
                        out,
                        "  {name:<19} {roots:<26} {:>9} {:>9} {:>8} {:>9} {:>8}  {eqs}  (not oscillatory)",
                        "-",
                        "-",
                        "-",
                        zeta.map_or("-".into(), |z| sig(z, 3)),
                        z_err
                    );
                }
                Roots::Oscillatory(l) => {
                    let err_l = match exact.roots {
                        Roots::Oscillatory(e) => complex_rel_percent(l.0, e.0),
                        Roots::Real(_) => "-".into(),
                    };
                    let period = analysis
                        .characteristics(sol)
                        .and_then(|c| c.period.map(|p| p.0));
                    let (period_s, period_err) = match (period, exact_period) {
                        (Some(p), Some(pe)) => (sig(p, 4), rel_percent(p, pe)),
                        (Some(p), None) => (sig(p, 4), "-".into()),
                        _ => ("-".into(), "-".into()),
                    };
                    let zeta = sol.roots.damping_ratio();
                    let (z_s, z_err) = match (zeta, exact_zeta) {
                        (Some(z), Some(ze)) => (sig(z, 3), rel_percent(z, ze)),
                        (Some(z), None) => (sig(z, 3), "-".into()),
                        _ => ("-".into(), "-".into()),
                    };
                    let _ = writeln!(
                        out,
                        "  {name:<19} {:<26} {:>9} {:>9} {:>8} {:>9} {:>8}  {eqs}",
                        pair(l.0),
                        err_l,
                        period_s,
                        period_err,
                        z_s,
                        z_err
                    );
                }
            },
        }
    }

    // Ratios and damping split.
    let _ = writeln!(out);
    let equations = phugoid_core::analysis::equations(m);
    let (ratio_equations, form) = (equations.ratios, equations.split);
    match &analysis.ratios {
        Ok(r) => {
            let _ = writeln!(
                out,
                "Ratios ({ratio_equations})  Rs = {}  Rd = {}  Rp = {}",
                sig(r.stability, 4),
                sig(r.pitch_damping, 4),
                sig(r.phase_divergence, 4)
            );
        }
        Err(why) => {
            let _ = writeln!(out, "Ratios ({ratio_equations})  n/a: {why}");
        }
    }
    let natural = phugoid_core::analysis::natural_frequency(m);
    let exact_wn = exact.roots.undamped_frequency();
    match natural.per_tau {
        Some(w) => {
            let sec = natural
                .per_second
                .map_or(String::new(), |v| format!(", {} rad/s", sig(v, 4)));
            let _ = writeln!(
                out,
                "Undamped natural frequency ({})  {} per tau{sec}  (exact: {} per tau)",
                equations.natural_frequency,
                sig(w, 4),
                sig(exact_wn, 4)
            );
        }
        None => {
            let _ = writeln!(
                out,
                "Undamped natural frequency ({})  n/a: not real  (exact: {} per tau)",
                equations.natural_frequency,
                sig(exact_wn, 4)
            );
        }
    }
    if let Ok(split) = &analysis.damping {
        let total = split.total();
        let pct = |x: f64| {
            if total != 0.0 {
                format!("{:>6.1}%", 100.0 * x / total)
            } else {
                String::new()
            }
        };
        let per_s = analysis.damping_per_second();
        let _ = writeln!(
            out,
            "Damping split, -Re(lambda) (Eqs. 40, 42, 47; {form}; positive damps)"
        );
        let rows = [
            ("drag", split.drag, per_s.map(|d| d.drag.0)),
            ("pitch", split.pitch, per_s.map(|d| d.pitch.0)),
            ("phase", split.phase, per_s.map(|d| d.phase.0)),
            ("total", total, per_s.map(|d| d.total().0)),
        ];
        for (label, tau, sec) in rows {
            let sec = sec.map_or(String::new(), |v| format!("{:>12} 1/s", sig(v, 4)));
            let _ = writeln!(
                out,
                "  {label:<6} {:>12} per tau {sec}  {}",
                sig(tau, 4),
                pct(tau)
            );
        }
        let _ = writeln!(
            out,
            "  exact  {:>12} per tau  (-Re of the exact phugoid, for comparison)",
            sig(-exact.roots.dominant().re, 4)
        );
    }

    let _ = writeln!(out, "\nShort period (Eq. 1)");
    mode_block(&mut out, analysis, &analysis.exact.short_period);

    if let Some(hq) = HandlingReport::new(analysis, &source.handling) {
        handling_table(&mut out, &hq);
    }
    if let Some(s) = &source.sensitivities {
        sensitivity_lines(&mut out, s);
    }

    let _ = writeln!(out, "\nDerivatives (Eq. 4, dimensionless)");
    let d = m.derivatives.to_array();
    let names = [
        "Rx", "Rz", "RM", "Rg", "Rx,alpha", "Rz,alpha", "RM,alpha", "RM,q",
    ];
    for row in 0..2 {
        let mut line = String::from(" ");
        for k in 0..4 {
            let i = row * 4 + k;
            let _ = write!(line, " {:>8} = {:<12}", names[i], sig(d[i], 4));
        }
        let _ = writeln!(out, "{}", line.trim_end());
    }
    if m.kind() == phugoid_core::longitudinal::ModelKind::Full {
        let mut line = String::from(" ");
        for (k, (name, v)) in phugoid_core::longitudinal::FullDerivatives::EXTRA_NAMES
            .iter()
            .zip(m.extras)
            .enumerate()
        {
            let _ = write!(line, " {:>12} = {:<10}", name, sig(v, 4));
            if k % 4 == 3 {
                let _ = writeln!(out, "{}", line.trim_end());
                line = String::from(" ");
            }
        }
    }
    out
}

/// The handling-qualities table: one row per mode, criterion and category (the verdicts' fields and their
/// levels' `Display`), then the notes the verdicts carry.
fn handling_table(out: &mut String, hq: &HandlingReport) {
    let _ = writeln!(out, "\nHandling qualities (MIL-F-8785C, exact modes)");
    let row = |out: &mut String,
               mode: &str,
               criterion: &str,
               cat: &str,
               value: String,
               level: String,
               clause: &str| {
        let _ = writeln!(
            out,
            "  {mode:<13} {criterion:<15} {cat:<8} {value:>12}  {level:<19} {clause}"
        );
    };
    row(
        out,
        "mode",
        "criterion",
        "category",
        "value".into(),
        "level".into(),
        "clause",
    );
    let ph = &hq.verdicts.phugoid;
    let (criterion, value) = match (ph.damping_ratio, ph.time_to_double_s) {
        (_, Some(t)) => ("time to double", format!("{} s", sig(t, 4))),
        (Some(z), None) => ("damping ratio", sig(z, 4)),
        (None, None) => ("-", "-".into()),
    };
    row(
        out,
        "phugoid",
        criterion,
        "all",
        value,
        ph.level.to_string(),
        ph.clause,
    );
    let mut notes = Vec::new();
    for category in Category::ALL {
        let Some(v) = hq.verdicts.short_period.get(category) else {
            continue;
        };
        let d = &v.damping;
        let value = d.value.map_or("-".into(), |z| sig(z, 4));
        row(
            out,
            "short period",
            "damping ratio",
            category.name(),
            value,
            d.level.to_string(),
            d.clause,
        );
        if let Some(c) = &v.cap {
            let value = c.value.map_or("-".into(), |x| sig(x, 4));
            row(
                out,
                "short period",
                "CAP",
                category.name(),
                value,
                c.level.to_string(),
                c.clause,
            );
            if let (Category::C, Some(group)) = (category, c.class_group) {
                let how = if ClassGroup::of(hq.class).1 {
                    "the class's"
                } else {
                    "no class II-C/II-L given: the stricter"
                };
                notes.push(format!(
                    "category C: {how} Figure 3 floors of Classes {} applied",
                    group.name()
                ));
            }
        }
    }
    if let Some(why) = &hq.cap_omitted {
        notes.push(format!("no CAP: {why}"));
    }
    for n in notes {
        let _ = writeln!(out, "  {n}");
    }
}

/// The five inputs that move the exact phugoid's damping ratio most (the core's ranking by elasticity), as
/// the change a +10% change of each gives (to first order), with what `phillips` (Eq. 34) and
/// `phillips_full` (Eq. 34 with the full model's ratios) predict beside it where they apply.
fn sensitivity_lines(out: &mut String, s: &Sensitivities) {
    let beside: Vec<(Method, &ModeSensitivities)> = [Method::Phillips, Method::PhillipsFull]
        .into_iter()
        .filter_map(|m| s.approximation(m).map(|p| (m, p)))
        .collect();
    let names: Vec<String> = beside
        .iter()
        .map(|(m, _)| match m {
            Method::Phillips => "phillips (Eq. 34)".to_string(),
            _ => format!("{} (Eq. 34 with the full model's ratios)", m.name()),
        })
        .collect();
    let _ = writeln!(
        out,
        "\nPhugoid damping sensitivity (exact, to first order; every other input held{})",
        if beside.is_empty() {
            String::new()
        } else {
            format!("; in parentheses what {} predict", names.join(" and "))
        }
    );
    let ranked = s.phugoid.ranked_by_damping(5);
    if ranked.is_empty() {
        let _ = writeln!(
            out,
            "  none: the phugoid is at a double root (distance {}), where zeta is not differentiable",
            sig(s.phugoid.double_root_distance, 3)
        );
    }
    for (key, elasticity) in ranked {
        let predicted: Vec<String> = beside
            .iter()
            .map(|(m, p)| match p.damping_ratio_elasticity(key) {
                Some(e) => format!("{} {:+.2}%", m.name(), 10.0 * e),
                None => format!("{}: none", m.name()),
            })
            .collect();
        let beside = if predicted.is_empty() {
            String::new()
        } else {
            format!(" ({})", predicted.join(", "))
        };
        let _ = writeln!(out, "  +10% {key}: zeta {:+.2}%{beside}", 10.0 * elasticity);
    }
}

/// The JSON report of one analysis (pretty-printed): the core's [`Report`], the same object Python's
/// `Analysis.to_dict()` returns.
pub fn json(analysis: &Analysis, source: &Source) -> Result<String, serde_json::Error> {
    let mut report = Report::with_handling(analysis, Some(&source.title), &source.handling)
        .with_provenance(source.provenance.clone());
    report.sensitivities = source.sensitivities.clone();
    serde_json::to_string_pretty(&report)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pair_prints_like_the_paper() {
        assert_eq!(
            pair(Complex64::new(-0.000258, 0.003242)),
            "-0.000258 ± 0.003242i"
        );
    }

    #[test]
    fn sig_digits() {
        assert_eq!(sig(30.1849, 4), "30.18");
        assert_eq!(sig(0.07934, 3), "0.0793");
        assert_eq!(sig(1.5e-6, 3), "1.50e-6");
    }

    #[test]
    fn relative_errors() {
        assert_eq!(rel_percent(1.1, 1.0), "+10.00%");
        assert_eq!(rel_percent(0.9, -1.0), "+190.00%");
        assert_eq!(
            complex_rel_percent(Complex64::new(0.0, 1.01), Complex64::new(0.0, 1.0)),
            "1.000%"
        );
    }
}
