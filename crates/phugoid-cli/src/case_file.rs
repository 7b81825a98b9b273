//! Case files (TOML, SI units) and CSV rows into [`phugoid_core::CaseSpec`].
//!
//! A case is either the eight dimensionless derivatives (`[derivatives]`, optionally with `cd_over_cl` and
//! the reference scales `airspeed` and `chord`), or dimensional data: `[aircraft]` (`mass` or `weight`,
//! `wing_area`, `chord`, `iyy`), `[condition]` (`airspeed`, `density` or `altitude`, optional `gravity`),
//! `[aero]` (`cl, cd, cl_alpha, cd_alpha, cm_alpha, cm_q`, or a drag polar `cd0, oswald, aspect_ratio` in
//! place of `cd` and `cd_alpha`, with `cl` then optional: without it C_L comes from trim) and optional
//! `[thrust]` (`thrust, dthrust_dv, angle, x_offset, z_offset`).
//!
//! The same [`RawCase`] is filled from a TOML file (tables as above, unknown keys rejected) or from a CSV row
//! (bare key names as column names), so both readers give the same errors for the same mistakes. This module
//! only sorts inputs into the core's types; every physical check is the core's (`validate`).

use phugoid_core::case::{Airplane, DragPolar, Thrust, STANDARD_GRAVITY};
use phugoid_core::units::{
    KilogramSquareMeters, Kilograms, KilogramsPerCubicMeter, Meters, MetersPerSecond,
    MetersPerSecondSquared, NewtonSecondsPerMeter, Newtons, Radians, SquareMeters,
};
use phugoid_core::{
    Air, CaseSpec, Derivatives, DimensionalSpec, InputError, LiftDrag, Model, ReferenceScales,
};
use serde::Deserialize;
use std::fmt;
use std::path::Path;

/// `[derivatives]`: the eight derivatives of Eq. (1), optional C_D/C_L and optional reference scales.
#[derive(Debug, Default, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawDerivatives {
    pub rx: Option<f64>,
    pub rz: Option<f64>,
    pub rm: Option<f64>,
    pub rg: Option<f64>,
    pub rx_alpha: Option<f64>,
    pub rz_alpha: Option<f64>,
    pub rm_alpha: Option<f64>,
    pub rm_q: Option<f64>,
    pub cd_over_cl: Option<f64>,
    /// V0, m/s (with `chord`: the scales that turn per-tau results into seconds).
    pub airspeed: Option<f64>,
    /// cbar, m.
    pub chord: Option<f64>,
}

/// `[aircraft]`.
#[derive(Debug, Default, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawAircraft {
    /// kg.
    pub mass: Option<f64>,
    /// N.
    pub weight: Option<f64>,
    /// m^2.
    pub wing_area: Option<f64>,
    /// m.
    pub chord: Option<f64>,
    /// kg m^2.
    pub iyy: Option<f64>,
}

/// `[condition]`.
#[derive(Debug, Default, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawCondition {
    /// m/s.
    pub airspeed: Option<f64>,
    /// kg/m^3.
    pub density: Option<f64>,
    /// m (geopotential, International Standard Atmosphere).
    pub altitude: Option<f64>,
    /// m/s^2.
    pub gravity: Option<f64>,
}

/// `[aero]`: slopes per radian, `cm_q` per unit `q cbar / 2V0`.
#[derive(Debug, Default, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawAero {
    pub cl: Option<f64>,
    pub cd: Option<f64>,
    pub cl_alpha: Option<f64>,
    pub cd_alpha: Option<f64>,
    pub cm_alpha: Option<f64>,
    pub cm_q: Option<f64>,
    pub cd0: Option<f64>,
    pub oswald: Option<f64>,
    pub aspect_ratio: Option<f64>,
}

/// `[thrust]`: N, N s/m, rad, m, m.
#[derive(Debug, Default, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawThrust {
    pub thrust: Option<f64>,
    pub dthrust_dv: Option<f64>,
    pub angle: Option<f64>,
    pub x_offset: Option<f64>,
    pub z_offset: Option<f64>,
}

/// A case as written, every value optional so that a missing one is reported by its dotted name.
#[derive(Debug, Default, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawCase {
    pub derivatives: Option<RawDerivatives>,
    pub aircraft: Option<RawAircraft>,
    pub condition: Option<RawCondition>,
    pub aero: Option<RawAero>,
    pub thrust: Option<RawThrust>,
}

/// Why a case cannot be built.
#[derive(Debug, Clone, PartialEq)]
pub enum CaseError {
    /// A required value is absent (its dotted name).
    Missing(&'static str, &'static str),
    /// A required table of a dimensional case is absent (its name).
    MissingTable(&'static str),
    /// Two values that exclude each other are both given (or a required table is absent).
    Structure(String),
    /// A value outside its domain (the core's check).
    Input(InputError),
}

impl fmt::Display for CaseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CaseError::Missing(field, expected) => {
                write!(f, "{field} is missing: expected {expected}")
            }
            CaseError::MissingTable(name) => write!(
                f,
                "table [{name}] is missing: a dimensional case needs [aircraft], [condition] and [aero]"
            ),
            CaseError::Structure(msg) => f.write_str(msg),
            CaseError::Input(e) => write!(f, "{e}"),
        }
    }
}

impl From<InputError> for CaseError {
    fn from(e: InputError) -> Self {
        CaseError::Input(e)
    }
}

fn need(value: Option<f64>, field: &'static str, unit: &'static str) -> Result<f64, CaseError> {
    value.ok_or(CaseError::Missing(field, unit))
}

impl RawCase {
    /// The case as the core's [`CaseSpec`], with its values checked by the core.
    pub fn to_spec(&self) -> Result<CaseSpec, CaseError> {
        let dimensional = self.aircraft.is_some()
            || self.condition.is_some()
            || self.aero.is_some()
            || self.thrust.is_some();
        match (&self.derivatives, dimensional) {
            (Some(_), true) => Err(CaseError::Structure(
                "[derivatives] and dimensional tables ([aircraft], [condition], [aero], [thrust]) are both given: expected one or the other".into(),
            )),
            (Some(d), false) => derivatives_spec(d),
            (None, true) => self.dimensional_spec(),
            (None, false) => Err(CaseError::Structure(
                "no case given: expected a [derivatives] table, or [aircraft], [condition] and [aero] tables".into(),
            )),
        }
    }

    fn dimensional_spec(&self) -> Result<CaseSpec, CaseError> {
        let table = |present: bool, name: &'static str| {
            if present {
                Ok(())
            } else {
                Err(CaseError::MissingTable(name))
            }
        };
        table(self.aircraft.is_some(), "aircraft")?;
        table(self.condition.is_some(), "condition")?;
        table(self.aero.is_some(), "aero")?;
        let ac = self.aircraft.clone().unwrap_or_default();
        let cond = self.condition.clone().unwrap_or_default();
        let aero = self.aero.clone().unwrap_or_default();

        // Structure first (what is present), values after (the core's checks), so that a CSV header can be
        // checked once with placeholder values.
        let airspeed = need(cond.airspeed, "condition.airspeed", "a number in m/s")?;
        let air_value =
            match (cond.density, cond.altitude) {
                (Some(_), Some(_)) => return Err(CaseError::Structure(
                    "condition.density and condition.altitude are both given: expected one of them"
                        .into(),
                )),
                (Some(rho), None) => Air::Density(KilogramsPerCubicMeter(rho)),
                (None, Some(h)) => Air::Altitude(Meters(h)),
                (None, None) => {
                    return Err(CaseError::Missing(
                        "condition.density",
                        "a density in kg/m^3 (or condition.altitude in m)",
                    ))
                }
            };
        let gravity = cond.gravity.unwrap_or(STANDARD_GRAVITY);
        let wing_area = need(ac.wing_area, "aircraft.wing_area", "a number in m^2")?;
        let chord = need(ac.chord, "aircraft.chord", "a number in m")?;
        let iyy = need(ac.iyy, "aircraft.iyy", "a number in kg m^2")?;
        enum MassInput {
            Mass(f64),
            Weight(f64),
        }
        let mass_input = match (ac.mass, ac.weight) {
            (Some(_), Some(_)) => {
                return Err(CaseError::Structure(
                    "aircraft.mass and aircraft.weight are both given: expected one of them".into(),
                ))
            }
            (Some(m), None) => MassInput::Mass(m),
            (None, Some(w)) => MassInput::Weight(w),
            (None, None) => {
                return Err(CaseError::Missing(
                    "aircraft.mass",
                    "a mass in kg (or aircraft.weight in N)",
                ))
            }
        };
        let cl_alpha = need(aero.cl_alpha, "aero.cl_alpha", "a number per radian")?;
        let cm_alpha = need(aero.cm_alpha, "aero.cm_alpha", "a number per radian")?;
        let cm_q = need(aero.cm_q, "aero.cm_q", "a number")?;
        let polar_given =
            aero.cd0.is_some() || aero.oswald.is_some() || aero.aspect_ratio.is_some();
        let drag_given = aero.cd.is_some() || aero.cd_alpha.is_some();
        let lift_drag = match (drag_given, polar_given) {
            (true, true) => {
                return Err(CaseError::Structure(
                    "aero.cd/aero.cd_alpha and a drag polar (aero.cd0, aero.oswald, aero.aspect_ratio) are both given: expected one or the other".into(),
                ))
            }
            (false, true) => LiftDrag::Polar {
                polar: DragPolar {
                    cd0: need(aero.cd0, "aero.cd0", "a number (drag polar)")?,
                    oswald: need(aero.oswald, "aero.oswald", "a number (drag polar)")?,
                    aspect_ratio: need(aero.aspect_ratio, "aero.aspect_ratio", "a number (drag polar)")?,
                },
                cl: aero.cl,
            },
            _ => LiftDrag::Given {
                cl: need(aero.cl, "aero.cl", "a number (or a drag polar cd0, oswald, aspect_ratio to trim)")?,
                cd: need(aero.cd, "aero.cd", "a number (or a drag polar cd0, oswald, aspect_ratio)")?,
                cd_alpha: need(aero.cd_alpha, "aero.cd_alpha", "a number per radian")?,
            },
        };
        let thrust = match &self.thrust {
            None => None,
            Some(t) => Some(Thrust {
                thrust: Newtons(need(t.thrust, "thrust.thrust", "a number in N")?),
                dthrust_dv: NewtonSecondsPerMeter(t.dthrust_dv.unwrap_or(0.0)),
                angle: Radians(t.angle.unwrap_or(0.0)),
                x_offset: Meters(t.x_offset.unwrap_or(0.0)),
                z_offset: Meters(t.z_offset.unwrap_or(0.0)),
            }),
        };

        let (wing_area, chord, iyy) = (
            SquareMeters(wing_area),
            Meters(chord),
            KilogramSquareMeters(iyy),
        );
        let airplane = match mass_input {
            MassInput::Mass(m) => Airplane {
                mass: Kilograms(m),
                wing_area,
                chord,
                iyy,
            },
            MassInput::Weight(w) => Airplane::from_weight(
                Newtons(w),
                MetersPerSecondSquared(gravity),
                wing_area,
                chord,
                iyy,
            )?,
        };
        let spec = DimensionalSpec {
            airplane,
            airspeed: MetersPerSecond(airspeed),
            air: air_value,
            gravity: MetersPerSecondSquared(gravity),
            lift_drag,
            cl_alpha,
            cm_alpha,
            cm_q,
            thrust,
        };
        // The core's checks, once, so that bad values are errors here and not at evaluation.
        spec.case()?;
        Ok(CaseSpec::Dimensional(spec))
    }
}

fn derivatives_spec(d: &RawDerivatives) -> Result<CaseSpec, CaseError> {
    const N: &str = "a number (dimensionless)";
    let derivatives = Derivatives {
        rx: need(d.rx, "derivatives.rx", N)?,
        rz: need(d.rz, "derivatives.rz", N)?,
        rm: need(d.rm, "derivatives.rm", N)?,
        rg: need(d.rg, "derivatives.rg", N)?,
        rx_alpha: need(d.rx_alpha, "derivatives.rx_alpha", N)?,
        rz_alpha: need(d.rz_alpha, "derivatives.rz_alpha", N)?,
        rm_alpha: need(d.rm_alpha, "derivatives.rm_alpha", N)?,
        rm_q: need(d.rm_q, "derivatives.rm_q", N)?,
    };
    let scales = match (d.airspeed, d.chord) {
        (None, None) => None,
        (Some(v), Some(c)) => Some((v, c)),
        (Some(_), None) => {
            return Err(CaseError::Missing(
                "derivatives.chord",
                "a number in m (derivatives.airspeed is given; the scales need both)",
            ))
        }
        (None, Some(_)) => {
            return Err(CaseError::Missing(
                "derivatives.airspeed",
                "a number in m/s (derivatives.chord is given; the scales need both)",
            ))
        }
    };
    let scales = match scales {
        None => None,
        Some((v, c)) => Some(ReferenceScales::new(MetersPerSecond(v), Meters(c)).map_err(
            // The core names the dimensional fields; here they sit in [derivatives].
            |e| {
                let field = if e.field.ends_with("airspeed") {
                    "derivatives.airspeed"
                } else {
                    "derivatives.chord"
                };
                InputError::new(field, e.value, e.expected)
            },
        )?),
    };
    let model = Model {
        derivatives,
        cd_over_cl: d.cd_over_cl,
        scales,
    };
    model.validate()?;
    Ok(CaseSpec::Derivatives(model))
}

/// Parse a case file's text. `name` prefixes messages (the file name).
pub fn parse(text: &str, name: &str) -> Result<CaseSpec, String> {
    let raw: RawCase = toml::from_str(text).map_err(|e| toml_error(&e, text, name))?;
    raw.to_spec().map_err(|e| format!("{name}: {e}"))
}

/// Read and parse a case file.
pub fn read(path: &Path) -> Result<CaseSpec, String> {
    let name = path.display().to_string();
    let bytes = std::fs::read(path).map_err(|e| format!("cannot read {name}: {e}"))?;
    let text = String::from_utf8(bytes).map_err(|e| {
        format!(
            "{name}: not UTF-8 text (byte {}): expected a TOML case file",
            e.utf8_error().valid_up_to()
        )
    })?;
    // A byte-order mark is not TOML but editors write it; accept it.
    let text = text.strip_prefix('\u{feff}').unwrap_or(&text);
    if text.trim().is_empty() {
        return Err(format!(
            "{name}: the file is empty: expected a TOML case file with [derivatives] or [aircraft], [condition], [aero]"
        ));
    }
    parse(text, &name)
}

/// One line for a TOML error: file, line and column (1-based), the message, the offending line.
fn toml_error(e: &toml::de::Error, text: &str, name: &str) -> String {
    let message = e
        .message()
        .trim()
        .replace('\n', " ")
        .replace("expected f64", "expected a number");
    match e.span() {
        Some(span) => {
            let start = span.start.min(text.len());
            let before = &text[..start];
            let line = before.matches('\n').count() + 1;
            let line_start = before.rfind('\n').map_or(0, |i| i + 1);
            let column = text[line_start..start].chars().count() + 1;
            let source = text[line_start..].lines().next().unwrap_or("").trim();
            format!("{name}:{line}:{column}: {message} (in `{source}`)")
        }
        None => format!("{name}: {message}"),
    }
}

/// Every key a CSV column may carry in a dimensional table (bare names, as in the case file), with the
/// table it belongs to.
pub const DIMENSIONAL_COLUMNS: [(&str, &str); 23] = [
    ("aircraft", "mass"),
    ("aircraft", "weight"),
    ("aircraft", "wing_area"),
    ("aircraft", "chord"),
    ("aircraft", "iyy"),
    ("condition", "airspeed"),
    ("condition", "density"),
    ("condition", "altitude"),
    ("condition", "gravity"),
    ("aero", "cl"),
    ("aero", "cd"),
    ("aero", "cl_alpha"),
    ("aero", "cd_alpha"),
    ("aero", "cm_alpha"),
    ("aero", "cm_q"),
    ("aero", "cd0"),
    ("aero", "oswald"),
    ("aero", "aspect_ratio"),
    ("thrust", "thrust"),
    ("thrust", "dthrust_dv"),
    ("thrust", "angle"),
    ("thrust", "x_offset"),
    ("thrust", "z_offset"),
];

/// Keys of a derivative-form CSV (bare names).
pub const DERIVATIVE_COLUMNS: [&str; 11] = [
    "rx",
    "rz",
    "rm",
    "rg",
    "rx_alpha",
    "rz_alpha",
    "rm_alpha",
    "rm_q",
    "cd_over_cl",
    "airspeed",
    "chord",
];

/// Which form a CSV table is in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Form {
    /// Derivative names as columns.
    Derivatives,
    /// Dimensional names as columns.
    Dimensional,
}

impl Form {
    /// The form of a header: derivatives when any of the eight derivative names is a column.
    pub fn of_header<'a>(mut names: impl Iterator<Item = &'a str>) -> Self {
        if names.any(|n| Derivatives::NAMES.contains(&n)) {
            Form::Derivatives
        } else {
            Form::Dimensional
        }
    }

    /// The setter index of a column name in this form, `None` for a column carried through untouched.
    pub fn slot(self, name: &str) -> Option<usize> {
        match self {
            Form::Derivatives => DERIVATIVE_COLUMNS.iter().position(|c| *c == name),
            Form::Dimensional => DIMENSIONAL_COLUMNS.iter().position(|(_, c)| *c == name),
        }
    }
}

impl RawCase {
    /// Set the value of `slot` of `form` (see [`Form::slot`]).
    pub fn set(&mut self, form: Form, slot: usize, value: f64) {
        let v = Some(value);
        match form {
            Form::Derivatives => {
                let d = self.derivatives.get_or_insert_with(Default::default);
                match slot {
                    0 => d.rx = v,
                    1 => d.rz = v,
                    2 => d.rm = v,
                    3 => d.rg = v,
                    4 => d.rx_alpha = v,
                    5 => d.rz_alpha = v,
                    6 => d.rm_alpha = v,
                    7 => d.rm_q = v,
                    8 => d.cd_over_cl = v,
                    9 => d.airspeed = v,
                    _ => d.chord = v,
                }
            }
            Form::Dimensional => {
                let (table, key) = DIMENSIONAL_COLUMNS[slot.min(DIMENSIONAL_COLUMNS.len() - 1)];
                match table {
                    "aircraft" => {
                        let t = self.aircraft.get_or_insert_with(Default::default);
                        match key {
                            "mass" => t.mass = v,
                            "weight" => t.weight = v,
                            "wing_area" => t.wing_area = v,
                            "chord" => t.chord = v,
                            _ => t.iyy = v,
                        }
                    }
                    "condition" => {
                        let t = self.condition.get_or_insert_with(Default::default);
                        match key {
                            "airspeed" => t.airspeed = v,
                            "density" => t.density = v,
                            "altitude" => t.altitude = v,
                            _ => t.gravity = v,
                        }
                    }
                    "aero" => {
                        let t = self.aero.get_or_insert_with(Default::default);
                        match key {
                            "cl" => t.cl = v,
                            "cd" => t.cd = v,
                            "cl_alpha" => t.cl_alpha = v,
                            "cd_alpha" => t.cd_alpha = v,
                            "cm_alpha" => t.cm_alpha = v,
                            "cm_q" => t.cm_q = v,
                            "cd0" => t.cd0 = v,
                            "oswald" => t.oswald = v,
                            _ => t.aspect_ratio = v,
                        }
                    }
                    _ => {
                        let t = self.thrust.get_or_insert_with(Default::default);
                        match key {
                            "thrust" => t.thrust = v,
                            "dthrust_dv" => t.dthrust_dv = v,
                            "angle" => t.angle = v,
                            "x_offset" => t.x_offset = v,
                            _ => t.z_offset = v,
                        }
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const MOF: &str = r#"
[aircraft]
weight = 12454.9
wing_area = 17.187
chord = 1.7087
iyy = 4067.5
[condition]
airspeed = 54.864
density = 1.2251
[aero]
cl = 0.393
cd = 0.05
cl_alpha = 4.4
cd_alpha = 0.35
cm_alpha = -0.68
cm_q = -9.95
"#;

    #[test]
    fn dimensional_case_parses() {
        let spec = parse(MOF, "t").unwrap();
        assert!(matches!(spec, CaseSpec::Dimensional(_)));
        assert!(spec.model().is_ok());
    }

    #[test]
    fn integers_are_numbers() {
        let text = MOF.replace("airspeed = 54.864", "airspeed = 55");
        assert!(parse(&text, "t").is_ok());
    }

    #[test]
    fn mass_and_weight_conflict() {
        let text = MOF.replace("weight = 12454.9", "weight = 12454.9\nmass = 1270");
        let e = parse(&text, "t").unwrap_err();
        assert!(
            e.contains("aircraft.mass") && e.contains("aircraft.weight"),
            "{e}"
        );
    }

    #[test]
    fn unknown_key_has_line_and_column() {
        let text = MOF.replace("cm_q = -9.95", "cm_qq = -9.95");
        let e = parse(&text, "t").unwrap_err();
        assert!(e.contains("cm_qq") && e.starts_with("t:16:1:"), "{e}");
    }

    #[test]
    fn polar_without_cl_trims() {
        let text = MOF
            .replace("cl = 0.393\n", "")
            .replace(
                "cd = 0.05\n",
                "cd0 = 0.03\noswald = 0.8\naspect_ratio = 6.0\n",
            )
            .replace("cd_alpha = 0.35\n", "");
        let spec = parse(&text, "t").unwrap();
        match spec {
            CaseSpec::Dimensional(d) => {
                assert!(matches!(d.lift_drag, LiftDrag::Polar { cl: None, .. }))
            }
            _ => panic!("dimensional expected"),
        }
    }
}
