//! Handling-qualities levels of the longitudinal modes after MIL-F-8785C (Military Specification, Flying
//! Qualities of Piloted Airplanes, 5 November 1980), whose phugoid rule MIL-STD-1797A (30 January 1990)
//! repeats as 4.2.1.1.
//!
//! Three criteria, each a table of bands ([`criteria`]) and a pure function of the measured value:
//!
//! | criterion | clause | measured |
//! |---|---|---|
//! | phugoid stability | 3.2.1.2 | damping ratio `zeta_p`, else time to double `T2` |
//! | short-period damping | 3.2.2.1.2, Table IV | `zeta_sp` |
//! | short-period frequency | 3.2.2.1.1, Figures 1-3 | `CAP = omega_sp^2 / (n/alpha)`, `omega_sp`, `n/alpha` |
//!
//! A level is 1 (satisfactory), 2 (acceptable), 3 (controllable) or 4 (worse than Level 3). Every bound is
//! inclusive, as the specification words them ("at least", "min", "max"): `zeta_p = 0.04` is Level 1.
//!
//! ```
//! use phugoid_core::handling::{self, Category, Criteria, ModeMeasures, Level};
//! use phugoid_core::{Complex64, Roots};
//! // A phugoid of 1/s roots -0.005 ± 0.12i and a short period of -2 ± 3i, n/alpha = 5 g/rad.
//! let ph = ModeMeasures::from_roots_per_second(&Roots::from_pair(
//!     Complex64::new(-0.005, 0.12), Complex64::new(-0.005, -0.12)));
//! let sp = ModeMeasures::from_roots_per_second(&Roots::from_pair(
//!     Complex64::new(-2.0, 3.0), Complex64::new(-2.0, -3.0)));
//! let hq = handling::evaluate(&ph, &sp, Some(5.0), Criteria::default()).unwrap();
//! // zeta_p = 0.005 / |lambda| = 0.0416 >= 0.04.
//! assert_eq!(hq.phugoid.level, Level::One);
//! // zeta_sp = 2 / sqrt(13) = 0.555, CAP = 13 / 5 = 2.6: Level 1 in every category.
//! assert_eq!(hq.short_period.a.unwrap().level, Level::One);
//! ```

mod columns;
pub mod criteria;
mod verdict;

pub use columns::{levels, levels_by_category, LevelColumns, ModeColumns, NOT_JUDGED};
pub use criteria::{CapBand, ClassGroup, DampingBand, ModeMeasures, PhugoidRule};
pub use verdict::{
    cap_verdict, damping_verdict, evaluate, n_alpha, n_alpha_of, phugoid_verdict, CapVerdict,
    CategoryVerdict, DampingVerdict, HandlingQualities, PhugoidVerdict, ShortPeriodVerdicts,
};

use std::fmt;
use std::str::FromStr;

/// A handling-qualities level (MIL-F-8785C 1.5), with 4 for worse than Level 3.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Level {
    /// Level 1: flying qualities clearly adequate for the mission flight phase.
    One = 1,
    /// Level 2: adequate, with some increase in pilot workload or loss of mission effectiveness.
    Two = 2,
    /// Level 3: the airplane can be controlled safely; workload excessive or effectiveness inadequate.
    Three = 3,
    /// Worse than Level 3.
    Four = 4,
}

impl Level {
    /// Levels 1-3 in order; the first whose band a value meets is its level.
    pub const BANDED: [Level; 3] = [Level::One, Level::Two, Level::Three];

    /// The number 1-4.
    pub fn number(self) -> u8 {
        self as u8
    }

    /// The worse of two levels.
    pub fn worst(self, other: Level) -> Level {
        self.max(other)
    }
}

impl fmt::Display for Level {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Level::Four => f.write_str("worse than Level 3"),
            l => write!(f, "Level {}", l.number()),
        }
    }
}

#[cfg(feature = "serde")]
impl serde::Serialize for Level {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_u8(self.number())
    }
}

/// A flight-phase category (MIL-F-8785C 1.4).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Category {
    /// Nonterminal phases needing rapid maneuvering, precision tracking or precise flight-path control.
    A,
    /// Nonterminal phases flown with gradual maneuvers, without precision tracking.
    B,
    /// Terminal phases (takeoff, approach, landing): gradual maneuvers, accurate flight-path control.
    C,
}

impl Category {
    /// A, B, C.
    pub const ALL: [Category; 3] = [Category::A, Category::B, Category::C];

    /// `"A"`, `"B"` or `"C"`.
    pub fn name(self) -> &'static str {
        match self {
            Category::A => "A",
            Category::B => "B",
            Category::C => "C",
        }
    }
}

/// An airplane class (MIL-F-8785C 1.3); class II is split into carrier-based (II-C) and land-based (II-L)
/// where the specification distinguishes them (short-period frequency, Category C).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Class {
    /// Small, light airplanes.
    I,
    /// Medium weight, low-to-medium maneuverability, basing not given.
    II,
    /// Class II, carrier-based.
    IIC,
    /// Class II, land-based.
    IIL,
    /// Large, heavy, low-to-medium maneuverability.
    III,
    /// High maneuverability.
    IV,
}

impl Class {
    /// Every class, in the order of [`Class::name`]'s spellings.
    pub const ALL: [Class; 6] = [
        Class::I,
        Class::II,
        Class::IIC,
        Class::IIL,
        Class::III,
        Class::IV,
    ];

    /// `"I"`, `"II"`, `"II-C"`, `"II-L"`, `"III"` or `"IV"`.
    pub fn name(self) -> &'static str {
        match self {
            Class::I => "I",
            Class::II => "II",
            Class::IIC => "II-C",
            Class::IIL => "II-L",
            Class::III => "III",
            Class::IV => "IV",
        }
    }
}

macro_rules! named_enum_text {
    ($ty:ty, $what:literal, $expected:literal) => {
        impl fmt::Display for $ty {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str(self.name())
            }
        }

        impl FromStr for $ty {
            type Err = UnknownName;
            fn from_str(s: &str) -> Result<Self, Self::Err> {
                <$ty>::ALL
                    .into_iter()
                    .find(|v| v.name() == s)
                    .ok_or_else(|| UnknownName {
                        what: $what,
                        name: s.to_owned(),
                        expected: $expected,
                    })
            }
        }

        #[cfg(feature = "serde")]
        impl serde::Serialize for $ty {
            fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
                s.serialize_str(self.name())
            }
        }
    };
}

named_enum_text!(Category, "flight-phase category", "one of A, B, C");
named_enum_text!(Class, "airplane class", "one of I, II, II-C, II-L, III, IV");

/// A category or class name that is not one of the specification's.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown {what} {name:?}: expected {expected}")]
pub struct UnknownName {
    /// What was being named.
    pub what: &'static str,
    /// The name given.
    pub name: String,
    /// The accepted names.
    pub expected: &'static str,
}

/// Which criteria apply: the flight-phase category (every category when `None`) and the airplane class
/// (used only by the Category C short-period frequency floors; when `None`, or plain class II, the stricter
/// floors of Classes I, II-C and IV are applied and the verdict says so).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Criteria {
    /// The flight-phase category, or every category.
    pub category: Option<Category>,
    /// The airplane class.
    pub class: Option<Class>,
}
