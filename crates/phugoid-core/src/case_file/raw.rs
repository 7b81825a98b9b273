//! A case as written, every value optional, and the rules that turn it into the core's [`CaseSpec`].
//!
//! The same [`RawCase`] is filled from a TOML file ([`super::parse`]) or value by value from a CSV row or
//! Python keyword arguments ([`RawCase::set`]), so every reader gives the same errors for the same
//! mistakes. Only the structure is decided here (which keys are present, which exclude each other, the
//! defaults of [`KEYS`]); every physical check is the core's (`validate`).

use super::keys::{at, Group, Need, Table, KEYS};
use crate::case::{Airplane, DragPolar, Thrust};
use crate::handling::{Category, Class, Criteria};
use crate::longitudinal::{DimensionalDerivatives, ExtraCoefficients, FullDerivatives};
use crate::units::{
    KilogramSquareMeters, Kilograms, KilogramsPerCubicMeter, Meters, MetersPerSecond,
    MetersPerSecondSquared, NewtonSecondsPerMeter, Newtons, Radians, SquareMeters,
};
use crate::{
    Air, CaseSpec, Derivatives, DimensionalSpec, InputError, LiftDrag, Model, ReferenceScales,
};

/// A case as written: the value of every key of [`KEYS`] (by index) and which tables are present.
#[derive(Debug, Clone, PartialEq)]
pub struct RawCase {
    values: [Option<f64>; KEYS.len()],
    tables: [bool; Table::ALL.len()],
    /// The name keys (`aircraft.class`, `condition.category`).
    criteria: Criteria,
}

impl Default for RawCase {
    fn default() -> Self {
        Self {
            values: [None; KEYS.len()],
            tables: [false; Table::ALL.len()],
            criteria: Criteria::default(),
        }
    }
}

/// Why the structure of a case is wrong (what is present, not the values).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StructureReason {
    /// `[derivatives]` and a dimensional table are both given.
    #[error("[derivatives] and dimensional tables ([aircraft], [condition], [aero], [thrust], [control]) are both given: expected one or the other")]
    BothForms,
    /// `[dimensional_derivatives]` with `[derivatives]` or a dimensional table.
    #[error("[dimensional_derivatives] and {0} are both given: expected exactly one of [derivatives], [dimensional_derivatives], or the dimensional tables")]
    DimensionalDerivativesAnd(&'static str),
    /// Neither form.
    #[error("no case given: expected a [derivatives] table, a [dimensional_derivatives] table, or [aircraft], [condition] and [aero] tables")]
    NoCase,
    /// Two keys that exclude each other (`aircraft.mass` and `aircraft.weight`).
    #[error("{} and {} are both given: expected one of them", KEYS[*.0].field(), KEYS[*.1].field())]
    BothGiven(usize, usize),
    /// C_D or C_D,alpha together with a drag polar.
    #[error("aero.cd/aero.cd_alpha and a drag polar (aero.cd0, aero.oswald, aero.aspect_ratio) are both given: expected one or the other")]
    DragAndPolar,
}

/// Why a case cannot be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CaseError {
    /// A required value is absent (its index in [`KEYS`]).
    #[error("{} is missing: expected {}", KEYS[*.0].field(), KEYS[*.0].expected)]
    Missing(usize),
    /// A required table of a dimensional case is absent.
    #[error("table [{0}] is missing: a dimensional case needs [aircraft], [condition] and [aero]")]
    MissingTable(Table),
    /// Keys that cannot be given together, or no case at all.
    #[error(transparent)]
    Structure(#[from] StructureReason),
    /// A value outside its domain (the core's check).
    #[error(transparent)]
    Input(#[from] InputError),
}

impl CaseError {
    /// The key a [`CaseError::Missing`] names.
    pub fn missing_key(&self) -> Option<&'static super::Key> {
        match self {
            CaseError::Missing(i) => Some(&KEYS[*i]),
            _ => None,
        }
    }
}

impl RawCase {
    /// Set key `index` of [`KEYS`] (which also makes its table present).
    pub fn set(&mut self, index: usize, value: f64) {
        self.values[index] = Some(value);
        self.tables[KEYS[index].table as usize] = true;
    }

    /// Set `condition.category` (which also makes `[condition]` present).
    pub fn set_category(&mut self, category: Category) {
        self.criteria.category = Some(category);
        self.add_table(Table::Condition);
    }

    /// Set `aircraft.class` (which also makes `[aircraft]` present).
    pub fn set_class(&mut self, class: Class) {
        self.criteria.class = Some(class);
        self.add_table(Table::Aircraft);
    }

    /// The handling-qualities criteria the case names (`condition.category`, `aircraft.class`); `None`
    /// where not given.
    pub fn criteria(&self) -> Criteria {
        self.criteria
    }

    /// Mark `table` present (an empty `[thrust]` table is a thrust table without its thrust).
    pub fn add_table(&mut self, table: Table) {
        self.tables[table as usize] = true;
    }

    /// Whether `table` is present.
    pub fn has(&self, table: Table) -> bool {
        self.tables[table as usize]
    }

    /// The value of key `index`, if given.
    pub fn get(&self, index: usize) -> Option<f64> {
        self.values[index]
    }

    /// Every given value as `(key, value)`, in the order of [`KEYS`].
    pub fn given(&self) -> impl Iterator<Item = (&'static super::Key, f64)> + '_ {
        KEYS.iter()
            .zip(&self.values)
            .filter_map(|(k, v)| v.map(|v| (k, v)))
    }

    fn value(&self, table: Table, name: &str) -> Option<f64> {
        self.values[at(table, name)]
    }

    /// The value, or the key's default, or the error naming it.
    fn need(&self, table: Table, name: &str) -> Result<f64, CaseError> {
        let i = at(table, name);
        need(i, self.values[i])
    }

    /// One of two keys that exclude each other: `Ok(Ok(first))`, `Ok(Err(second))`.
    fn one_of(
        &self,
        table: Table,
        first: &str,
        second: &str,
    ) -> Result<Result<f64, f64>, CaseError> {
        let (i, j) = (at(table, first), at(table, second));
        match (self.values[i], self.values[j]) {
            (Some(_), Some(_)) => Err(StructureReason::BothGiven(i, j).into()),
            (Some(a), None) => Ok(Ok(a)),
            (None, Some(b)) => Ok(Err(b)),
            (None, None) => Err(CaseError::Missing(i)),
        }
    }

    fn any_in(&self, table: Table, group: Group) -> bool {
        table
            .keys()
            .iter()
            .any(|k| k.need == Need::InGroup(group) && self.value(table, k.name).is_some())
    }

    /// The case as the core's [`CaseSpec`], with its values checked by the core.
    pub fn to_spec(&self) -> Result<CaseSpec, CaseError> {
        let dimensional = Table::ALL
            .iter()
            .any(|t| t.is_dimensional() && self.has(*t));
        let textbook = self.has(Table::DimensionalDerivatives);
        match (self.has(Table::Derivatives), dimensional, textbook) {
            (true, true, _) => Err(StructureReason::BothForms.into()),
            (true, false, true) => {
                Err(StructureReason::DimensionalDerivativesAnd("[derivatives]").into())
            }
            (false, true, true) => Err(StructureReason::DimensionalDerivativesAnd(
                "dimensional tables ([aircraft], [condition], [aero], [thrust])",
            )
            .into()),
            (true, false, false) => self.derivatives_spec(),
            (false, true, false) => self.dimensional_spec(),
            (false, false, true) => self.dimensional_derivatives_spec(),
            (false, false, false) => Err(StructureReason::NoCase.into()),
        }
    }

    /// The elevator control derivatives of `[control]` (zero where absent), checked finite. Not part of
    /// [`CaseSpec`]: they do not change the eigenvalues; time responses read them here.
    pub fn control(&self) -> Result<crate::response::ControlDerivatives, CaseError> {
        let c = |name| self.need(Table::Control, name);
        let control = crate::response::ControlDerivatives {
            cl_de: c("cl_de")?,
            cd_de: c("cd_de")?,
            cm_de: c("cm_de")?,
        };
        control.validate()?;
        Ok(control)
    }

    fn dimensional_spec(&self) -> Result<CaseSpec, CaseError> {
        use Table::{Aero, Aircraft, Condition};
        for t in [Aircraft, Condition, Aero] {
            if !self.has(t) {
                return Err(CaseError::MissingTable(t));
            }
        }
        // Structure first (what is present), values after (the core's checks), so that a CSV header can be
        // checked once with placeholder values.
        let airspeed = self.need(Condition, "airspeed")?;
        let air = match self.one_of(Condition, "density", "altitude")? {
            Ok(rho) => Air::Density(KilogramsPerCubicMeter(rho)),
            Err(h) => Air::Altitude(Meters(h)),
        };
        let gravity = self.need(Condition, "gravity")?;
        let wing_area = SquareMeters(self.need(Aircraft, "wing_area")?);
        let chord = Meters(self.need(Aircraft, "chord")?);
        let iyy = KilogramSquareMeters(self.need(Aircraft, "iyy")?);
        let mass = self.one_of(Aircraft, "mass", "weight")?;
        let cl_alpha = self.need(Aero, "cl_alpha")?;
        let cm_alpha = self.need(Aero, "cm_alpha")?;
        let cm_q = self.need(Aero, "cm_q")?;
        let a = |name| self.need(Aero, name);
        let extra = ExtraCoefficients {
            cl_q: a("cl_q")?,
            cd_q: a("cd_q")?,
            cl_alpha_dot: a("cl_alpha_dot")?,
            cm_alpha_dot: a("cm_alpha_dot")?,
            cl_u: a("cl_u")?,
            cd_u: a("cd_u")?,
            cm_u: a("cm_u")?,
            climb_angle: Radians(self.need(Condition, "climb_angle")?),
        };
        let drag_given = self.value(Aero, "cd").is_some() || self.value(Aero, "cd_alpha").is_some();
        let lift_drag = match (drag_given, self.any_in(Aero, Group::Polar)) {
            (true, true) => return Err(StructureReason::DragAndPolar.into()),
            (false, true) => LiftDrag::Polar {
                polar: DragPolar {
                    cd0: self.need(Aero, "cd0")?,
                    oswald: self.need(Aero, "oswald")?,
                    aspect_ratio: self.need(Aero, "aspect_ratio")?,
                },
                cl: self.value(Aero, "cl"),
            },
            _ => LiftDrag::Given {
                cl: self.need(Aero, "cl")?,
                cd: self.need(Aero, "cd")?,
                cd_alpha: self.need(Aero, "cd_alpha")?,
            },
        };
        let thrust = if self.has(Table::Thrust) {
            let t = |name| self.need(Table::Thrust, name);
            Some(Thrust {
                thrust: Newtons(t("thrust")?),
                dthrust_dv: NewtonSecondsPerMeter(t("dthrust_dv")?),
                angle: Radians(t("angle")?),
                x_offset: Meters(t("x_offset")?),
                z_offset: Meters(t("z_offset")?),
            })
        } else {
            None
        };

        let airplane = match mass {
            Ok(m) => Airplane {
                mass: Kilograms(m),
                wing_area,
                chord,
                iyy,
            },
            Err(w) => Airplane::from_weight(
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
            air,
            gravity: MetersPerSecondSquared(gravity),
            lift_drag,
            cl_alpha,
            cm_alpha,
            cm_q,
            thrust,
            extra,
        };
        // The core's checks, once, so that bad values are errors here and not at evaluation.
        spec.model()?;
        Ok(CaseSpec::Dimensional(spec))
    }

    fn derivatives_spec(&self) -> Result<CaseSpec, CaseError> {
        derivatives_model(|i| self.values[i]).map(CaseSpec::Derivatives)
    }

    fn dimensional_derivatives_spec(&self) -> Result<CaseSpec, CaseError> {
        let t = |name| self.need(Table::DimensionalDerivatives, name);
        let d = DimensionalDerivatives {
            x_u: t("x_u")?,
            x_w: t("x_w")?,
            x_q: t("x_q")?,
            z_u: t("z_u")?,
            z_w: t("z_w")?,
            z_wdot: t("z_wdot")?,
            z_q: t("z_q")?,
            m_u: t("m_u")?,
            m_w: t("m_w")?,
            m_wdot: t("m_wdot")?,
            m_q: t("m_q")?,
            airspeed: MetersPerSecond(t("airspeed")?),
            chord: Meters(t("chord")?),
            gravity: MetersPerSecondSquared(t("gravity")?),
            climb_angle: Radians(t("climb_angle")?),
        };
        d.reduce()?;
        Ok(CaseSpec::DimensionalDerivatives(d))
    }
}

/// Key `i`'s value `value`, or its default, or the error naming it.
fn need(i: usize, value: Option<f64>) -> Result<f64, CaseError> {
    match (value, KEYS[i].need) {
        (Some(v), _) => Ok(v),
        (None, Need::Default(d)) => Ok(d),
        (None, _) => Err(CaseError::Missing(i)),
    }
}

/// The indices in [`KEYS`] of the `[derivatives]` keys the rule of [`derivatives_model`] reads, found by
/// name once.
pub(super) struct DerivativeKeys {
    /// In the order of [`Derivatives::NAMES`].
    pub base: [usize; 8],
    pub airspeed: usize,
    pub chord: usize,
    pub cd_over_cl: usize,
    /// In the order of [`FullDerivatives::EXTRA_NAMES`].
    pub extras: [usize; 8],
    /// `rz_alpha_dot`, one of `extras` (the mass matrix's term).
    pub rz_alpha_dot: usize,
}

impl DerivativeKeys {
    pub(super) fn get() -> &'static Self {
        use Table::Derivatives as D;
        static KEYS_OF_D: std::sync::OnceLock<DerivativeKeys> = std::sync::OnceLock::new();
        KEYS_OF_D.get_or_init(|| DerivativeKeys {
            base: Derivatives::NAMES.map(|n| at(D, n)),
            airspeed: at(D, "airspeed"),
            chord: at(D, "chord"),
            cd_over_cl: at(D, "cd_over_cl"),
            extras: FullDerivatives::EXTRA_NAMES.map(|n| at(D, n)),
            rz_alpha_dot: at(D, "rz_alpha_dot"),
        })
    }
}

/// The rule of a `[derivatives]` case: `value(i)` is the value of key `i` of [`KEYS`] (`None`: not given);
/// the eight derivatives required, the reference scales both or neither (and positive), the full model's
/// terms zero when absent, then the core's checks ([`Model::validate`]). [`RawCase::to_spec`] reads a case
/// through it, and [`super::DerivativeTable`] each row of a table's columns, so both give the same model
/// and the same error.
pub(super) fn derivatives_model(value: impl Fn(usize) -> Option<f64>) -> Result<Model, CaseError> {
    let k = DerivativeKeys::get();
    let mut d = [0.0; 8];
    for (slot, &i) in d.iter_mut().zip(&k.base) {
        *slot = need(i, value(i))?;
    }
    let scales = match (value(k.airspeed), value(k.chord)) {
        (None, None) => None,
        (Some(v), Some(c)) => Some(ReferenceScales::new(MetersPerSecond(v), Meters(c)).map_err(
            // The core names the dimensional fields; here they sit in [derivatives].
            |e| {
                let i = if e.field.ends_with("airspeed") {
                    k.airspeed
                } else {
                    k.chord
                };
                InputError::new(KEYS[i].field(), e.value, e.expected)
            },
        )?),
        (Some(_), None) => return Err(CaseError::Missing(k.chord)),
        (None, Some(_)) => return Err(CaseError::Missing(k.airspeed)),
    };
    let mut extras = [0.0; 8];
    for (slot, &i) in extras.iter_mut().zip(&k.extras) {
        *slot = need(i, value(i))?;
    }
    let model = Model {
        derivatives: Derivatives::from_array(d),
        extras,
        cd_over_cl: value(k.cd_over_cl),
        scales,
    };
    model.validate()?;
    Ok(model)
}
