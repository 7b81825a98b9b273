//! The closed-form phugoid approximations, one file per family, and the [`Method`] names shared by the
//! CLI, JSON, CSV and Python.
//!
//! Everything known about a method (its name, equations, description, whether it needs C_D/C_L, how it is
//! computed) is one row of the method table below; [`Method::ALL`], [`Method::APPROXIMATIONS`], the names
//! parsed and printed, [`estimate`] and [`estimate_roots`] are read from it. Adding a method is a variant of
//! [`Method`], its row, and the function that computes it.

pub mod bloy;
pub mod classic;
pub mod phillips;

pub use crate::applicability::NotApplicable;
use crate::applicability::Verdict;
use crate::damping;
use crate::exact::structured::{Extras, FullInput};
use crate::longitudinal::phillips_full;
use crate::mode::{ModeSolution, PairLanes, Roots};
use crate::Model;
use std::fmt;
use std::str::FromStr;

/// A way to obtain the phugoid. The names (see [`Method::name`]) are the same everywhere; what each is, is
/// [`Method::description`] and [`Method::equations`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Method {
    /// The eigenvalues of Eq. (1).
    Exact,
    /// Lanchester's undamped frequency, Eq. (11) without drag.
    Lanchester,
    /// The classic constant-angle-of-attack approximation, Eqs. (11)-(12).
    Classic,
    /// Bloy's approximation, Eqs. (6)-(7).
    Bloy,
    /// Phillips' approximation, Eqs. (34), (20).
    Phillips,
    /// Phillips' approximation for level flight, Eqs. (38), (20).
    PhillipsLevel,
    /// Phillips' quadratic, Eqs. (22), (16)-(17), (33), (20).
    PhillipsQuadratic,
    /// Phillips' approximation re-derived for the full model (alpha-dot, pitch-rate forces, speed
    /// derivatives, climb): Eq. (34) with the ratios of `docs/phillips-full.md`.
    PhillipsFull,
}

/// The full model's terms that a paper approximation does not see: it is evaluated on the effective
/// derivatives (R_x, R_z, R_M with their speed parts), so these are neglected.
const PAPER_NEGLECTS: &str =
    "R_x,q, R_z,q, R_z,alphadot, R_M,alphadot and the climb angle (evaluated on \
    R_x, R_z, R_M with their speed parts)";

/// One row of the method table.
struct Entry {
    method: Method,
    name: &'static str,
    equations: &'static str,
    description: &'static str,
    needs_drag_to_lift: bool,
    /// True when the method takes the full model's terms; false for the paper's approximations, which
    /// [`estimate`] evaluates on [`Model::effective`].
    full_model: bool,
    /// The full model's terms the method neglects, for reports ("" for none).
    neglects: &'static str,
    /// The phugoid with its eigenvector (where the method gives one).
    estimate: fn(&Model) -> Result<ModeSolution, NotApplicable>,
    /// The phugoid roots alone, at a fraction of `estimate`'s cost; the same roots and "not applicable" cases.
    roots: fn(&Model) -> Result<Roots, NotApplicable>,
}

/// Every method, exact first, in the order of [`Method`]'s variants (checked at compile time below).
const TABLE: &[Entry] = &[
    Entry {
        method: Method::Exact,
        name: "exact",
        equations: "Eq. (1)",
        description: "The eigenvalues of Eq. (1)",
        needs_drag_to_lift: false,
        full_model: true,
        neglects: "",
        estimate: exact_phugoid,
        roots: |m| Ok(exact_phugoid(m)?.roots),
    },
    Entry {
        method: Method::Lanchester,
        name: "lanchester",
        equations: "Eq. (11), drag neglected",
        description: "Lanchester's undamped frequency `sqrt(2) R_g` (the imaginary part of Eq. 11 without drag)",
        needs_drag_to_lift: false,
        full_model: false,
        neglects: PAPER_NEGLECTS,
        estimate: |m| Ok(classic::lanchester(&m.derivatives)),
        roots: |m| lane_roots(Method::Lanchester, m),
    },
    Entry {
        method: Method::Classic,
        name: "classic",
        equations: "Eqs. (11)-(12)",
        description: "The classic constant-angle-of-attack approximation, Eqs. (11)-(12)",
        needs_drag_to_lift: true,
        full_model: false,
        neglects: PAPER_NEGLECTS,
        estimate: |m| Ok(classic::classic(&m.derivatives, drag_to_lift(m)?)),
        roots: |m| lane_roots(Method::Classic, m),
    },
    Entry {
        method: Method::Bloy,
        name: "bloy",
        equations: "Eqs. (6)-(7)",
        description: "Bloy's approximation, Eqs. (6)-(7)",
        needs_drag_to_lift: false,
        full_model: false,
        neglects: PAPER_NEGLECTS,
        estimate: |m| bloy::bloy(&m.derivatives),
        roots: |m| lane_roots(Method::Bloy, m),
    },
    Entry {
        method: Method::Phillips,
        name: "phillips",
        equations: "Eqs. (34), (20)",
        description: "Phillips' approximation, Eq. (34), with the eigenvector of Eq. (20)",
        needs_drag_to_lift: false,
        full_model: false,
        neglects: PAPER_NEGLECTS,
        estimate: |m| phillips::phillips(&m.derivatives),
        roots: |m| lane_roots(Method::Phillips, m),
    },
    Entry {
        method: Method::PhillipsLevel,
        name: "phillips_level",
        equations: "Eqs. (38), (20)",
        description: "Phillips' approximation for level flight with speed-independent aligned thrust, Eq. (38), \
                      with Eq. (20)",
        needs_drag_to_lift: true,
        full_model: false,
        neglects: PAPER_NEGLECTS,
        estimate: |m| phillips::phillips_level(&m.derivatives, drag_to_lift(m)?),
        roots: |m| lane_roots(Method::PhillipsLevel, m),
    },
    Entry {
        method: Method::PhillipsQuadratic,
        name: "phillips_quadratic",
        equations: "Eqs. (22), (16)-(17), (33), (20)",
        description: "The quadratic of Eq. (22) with the complex coefficients of Eqs. (16)-(17) and Eq. (33), \
                      with Eq. (20)",
        needs_drag_to_lift: false,
        full_model: false,
        neglects: PAPER_NEGLECTS,
        estimate: |m| phillips::phillips_quadratic(&m.derivatives),
        roots: |m| lane_roots(Method::PhillipsQuadratic, m),
    },
    Entry {
        method: Method::PhillipsFull,
        name: "phillips_full",
        equations: "Eqs. (34), (20) for the full model",
        description: "Phillips' approximation re-derived for the full model (alpha-dot, pitch-rate forces, \
                      speed derivatives, climb); Eq. (34) where every new term is zero",
        needs_drag_to_lift: false,
        full_model: true,
        neglects: phillips_full::NEGLECTS,
        estimate: |m| phillips_full::phillips_full(&m.full()),
        roots: |m| lane_roots(Method::PhillipsFull, m),
    },
];

/// The table's rows are in variant order, exact first: [`Method::entry`] indexes by the discriminant and
/// [`Method::APPROXIMATIONS`] is every row after the first.
const _: () = {
    let mut i = 0;
    while i < TABLE.len() {
        assert!(
            TABLE[i].method as usize == i,
            "method table out of variant order"
        );
        i += 1;
    }
    assert!(matches!(TABLE[0].method, Method::Exact));
};

impl Method {
    /// Every method, exact first.
    pub const ALL: [Method; TABLE.len()] = {
        let mut all = [Method::Exact; TABLE.len()];
        let mut i = 0;
        while i < all.len() {
            all[i] = TABLE[i].method;
            i += 1;
        }
        all
    };

    /// The approximations (every method but `exact`).
    pub const APPROXIMATIONS: [Method; TABLE.len() - 1] = {
        let mut approx = [Method::Exact; TABLE.len() - 1];
        let mut i = 0;
        while i < approx.len() {
            approx[i] = TABLE[i + 1].method;
            i += 1;
        }
        approx
    };

    /// The methods of a result table asked for as `asked`: `exact` first (always: a table's flags and checks
    /// read it), then the approximations in `asked`, in the method table's order (repeats and order of
    /// `asked` do not matter).
    pub fn table_columns(asked: &[Method]) -> Vec<Method> {
        std::iter::once(Method::Exact)
            .chain(
                Method::APPROXIMATIONS
                    .into_iter()
                    .filter(|m| asked.contains(m)),
            )
            .collect()
    }

    fn entry(self) -> &'static Entry {
        &TABLE[self as usize]
    }

    /// The name used in the CLI, JSON, CSV and Python.
    pub fn name(self) -> &'static str {
        self.entry().name
    }

    /// The paper's equations behind the method.
    pub fn equations(self) -> &'static str {
        self.entry().equations
    }

    /// What the method is, in a sentence.
    pub fn description(self) -> &'static str {
        self.entry().description
    }

    /// True when the method needs C_D/C_L (Eqs. 11 and 38).
    pub fn needs_drag_to_lift(self) -> bool {
        self.entry().needs_drag_to_lift
    }

    /// The full model's terms the method neglects ("" for `exact`).
    pub fn neglects(self) -> &'static str {
        self.entry().neglects
    }
}

impl fmt::Display for Method {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// An unknown method name.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("method = {name:?}: expected one of {}", Method::ALL.map(Method::name).join(", "))]
pub struct UnknownMethod {
    /// The name given.
    pub name: String,
}

impl FromStr for Method {
    type Err = UnknownMethod;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Method::ALL
            .into_iter()
            .find(|m| m.name() == s)
            .ok_or_else(|| UnknownMethod { name: s.to_owned() })
    }
}

/// A method is written as its name, as everywhere else.
#[cfg(feature = "serde")]
impl serde::Serialize for Method {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.name())
    }
}

#[cfg(feature = "serde")]
impl<'de> serde::Deserialize<'de> for Method {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let name = String::deserialize(d)?;
        name.parse().map_err(serde::de::Error::custom)
    }
}

/// The phugoid by `method` (any approximation; `Method::Exact` is answered by
/// [`crate::longitudinal::exact::solve`] and here gives the same). The paper's approximations are evaluated
/// on [`Model::effective`].
pub fn estimate(method: Method, model: &Model) -> Result<ModeSolution, NotApplicable> {
    let e = method.entry();
    let solution = if e.full_model {
        (e.estimate)(model)?
    } else {
        (e.estimate)(&model.effective())?
    };
    finite(solution.roots)?;
    Ok(solution)
}

/// The phugoid roots by `method`, without the eigenvector: what a sweep or a vectorized call that reports
/// eigenvalues needs, at a fraction of [`estimate`]'s cost. Same roots, same "not applicable" cases.
pub fn estimate_roots(method: Method, model: &Model) -> Result<Roots, NotApplicable> {
    let e = method.entry();
    let roots = if e.full_model {
        (e.roots)(model)?
    } else {
        (e.roots)(&model.effective())?
    };
    finite(roots)?;
    Ok(roots)
}

/// The closed form of `method` for one airplane or lanes of them (`None` for `exact`): `x` the derivatives the method
/// sees (for the paper's methods the effective ones, [`Model::effective`]; for `phillips_full`
/// [`crate::longitudinal::FullDerivatives::effective`]), `e` and `rm_u` the full model's other terms (read
/// by `phillips_full` alone), `cd_over_cl` C_D/C_L where known. The pair and whether (for one airplane:
/// why not) the method applies, before the finiteness of the roots ([`estimate_roots`]).
///
/// This is what [`estimate_roots`] computes for these methods (through [`lane_roots`]) and what the batch
/// computes over lane groups: one formula for both.
#[inline(always)]
pub(crate) fn lane_pair<T: Verdict>(
    method: Method,
    x: &[T; 8],
    e: &Extras<T>,
    rm_u: T,
    cd_over_cl: Option<T>,
) -> Option<(PairLanes<T>, T::Why)> {
    let why = T::applies();
    let rg = x[3];
    Some(match method {
        Method::Lanchester => (classic::lanchester_pair(rg), why),
        Method::Classic => {
            let (r, why) = drag_ratio(cd_over_cl, why);
            (classic::classic_pair(rg, r), why)
        }
        Method::Bloy => bloy::pair(x, why),
        Method::Phillips => {
            let (r, why) = damping::ratios(x, why);
            phillips::eq34_pair(x, &r, why)
        }
        Method::PhillipsLevel => {
            let (c, why) = drag_ratio(cd_over_cl, why);
            let (r, why) = damping::ratios(x, why);
            (phillips::eq38_pair(rg, c, &r), why)
        }
        Method::PhillipsQuadratic => phillips::quadratic_pair(x, why),
        Method::PhillipsFull => phillips_full::pair(x, e, rm_u, why),
        Method::Exact => return None,
    })
}

/// C_D/C_L for Eqs. (11) and (38); where it is not known the method does not apply, before anything else.
#[inline(always)]
fn drag_ratio<T: Verdict>(cd_over_cl: Option<T>, why: T::Why) -> (T, T::Why) {
    match cd_over_cl {
        Some(r) => (r, why),
        None => {
            let zero = T::splat(0.0);
            let all = zero.le(zero);
            (
                T::splat(f64::NAN),
                T::unless(why, all, NotApplicable::NeedsDragToLift),
            )
        }
    }
}

/// Whether [`lane_pair`] has a lane form of `method`.
pub(crate) fn has_lane_form(method: Method) -> bool {
    lane_pair::<f64>(method, &[0.0; 8], &Extras::zero(), 0.0, None).is_some()
}

/// [`lane_pair`] of one model: the roots of a method [`has_lane_form`], before their finiteness.
fn lane_roots(method: Method, model: &Model) -> Result<Roots, NotApplicable> {
    let f = FullInput::of(&model.full());
    match lane_pair(method, &f.x, &f.e, model.extras[2], model.cd_over_cl) {
        Some((pair, why)) => why.map(|()| pair.roots()),
        None => Err(NotApplicable::Singular("no closed form over lanes")),
    }
}

fn drag_to_lift(model: &Model) -> Result<f64, NotApplicable> {
    model.cd_over_cl.ok_or(NotApplicable::NeedsDragToLift)
}

fn exact_phugoid(model: &Model) -> Result<ModeSolution, NotApplicable> {
    crate::longitudinal::exact::solve(&model.full())
        .map(|s| s.phugoid)
        .map_err(|_| NotApplicable::Singular("exact solver failed"))
}

fn finite(roots: Roots) -> Result<(), NotApplicable> {
    if roots.is_finite() {
        Ok(())
    } else {
        Err(NotApplicable::Singular("non-finite result"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_parse_back_and_are_distinct() {
        for (i, m) in Method::ALL.into_iter().enumerate() {
            assert_eq!(m.name().parse::<Method>(), Ok(m));
            assert_eq!(m.to_string(), m.name());
            assert!(Method::ALL[..i].iter().all(|o| o.name() != m.name()));
        }
        let e = "philips".parse::<Method>().unwrap_err().to_string();
        assert!(
            e.starts_with("method = \"philips\": expected one of exact, lanchester,"),
            "{e}"
        );
        assert!(
            e.ends_with(Method::ALL[Method::ALL.len() - 1].name()),
            "{e}"
        );
    }

    #[test]
    fn approximations_are_all_but_exact() {
        assert_eq!(Method::APPROXIMATIONS[..], Method::ALL[1..]);
        assert_eq!(Method::ALL[0], Method::Exact);
    }
}
