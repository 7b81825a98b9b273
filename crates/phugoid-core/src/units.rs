//! Units and reference scales.
//!
//! Eq. (1) is written in dimensionless time `tau = 2 V0 t / cbar` (Eq. 3). An eigenvalue per unit tau and
//! an eigenvalue in 1/s differ by the factor `2 V0 / cbar`, about 64 for a light airplane, so mixing them up
//! is an easy and silent mistake. [`PerTau`] and [`PerSecond`] keep them apart: the only way from one to the
//! other is through [`ReferenceScales`], which names the airspeed and chord that define tau.
//!
//! Dimensional inputs are SI newtypes (`Kilograms`, `Meters`, ...) so that a mass cannot be passed where an
//! inertia belongs.

use num_complex::Complex64;

macro_rules! si_quantity {
    ($(#[$doc:meta])* $name:ident, $unit:literal) => {
        $(#[$doc])*
        #[doc = concat!("\n\nUnit: ", $unit, ".")]
        #[derive(Debug, Clone, Copy, PartialEq, PartialOrd, Default)]
        #[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
        #[cfg_attr(feature = "serde", serde(transparent))]
        pub struct $name(pub f64);

        impl $name {
            /// The unit this quantity is expressed in, for headers and reports.
            pub const UNIT: &'static str = $unit;
            /// The raw value in SI units.
            pub fn value(self) -> f64 {
                self.0
            }
        }
    };
}

si_quantity!(/// A mass.
    Kilograms, "kg");
si_quantity!(/// A length (chord, thrust offsets).
    Meters, "m");
si_quantity!(/// An area (wing planform area).
    SquareMeters, "m^2");
si_quantity!(/// A pitching moment of inertia.
    KilogramSquareMeters, "kg m^2");
si_quantity!(/// An airspeed.
    MetersPerSecond, "m/s");
si_quantity!(/// An acceleration (gravity).
    MetersPerSecondSquared, "m/s^2");
si_quantity!(/// A density.
    KilogramsPerCubicMeter, "kg/m^3");
si_quantity!(/// A force (thrust, weight).
    Newtons, "N");
si_quantity!(/// The change of thrust with airspeed, dF_T/dV.
    NewtonSecondsPerMeter, "N s/m");
si_quantity!(/// An angle.
    Radians, "rad");
si_quantity!(/// A time.
    Seconds, "s");
si_quantity!(/// A rate or frequency (damping rate, angular frequency).
    PerSecondRate, "1/s");

/// A dimensionless eigenvalue: the rate per unit dimensionless time tau (Eq. 3).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PerTau(pub Complex64);

/// A dimensional eigenvalue in 1/s.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PerSecond(pub Complex64);

impl PerTau {
    /// The complex value per unit tau.
    pub fn value(self) -> Complex64 {
        self.0
    }
}

impl PerSecond {
    /// The complex value in 1/s.
    pub fn value(self) -> Complex64 {
        self.0
    }
}

/// The reference scales of Eqs. (2)-(3): equilibrium airspeed `V0` and mean chord `cbar`.
///
/// Dimensionless time is `tau = 2 V0 t / cbar`; lengths are made dimensionless with `cbar / 2`.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct ReferenceScales {
    /// Equilibrium airspeed V0.
    pub airspeed: MetersPerSecond,
    /// Mean chord cbar.
    pub chord: Meters,
}

impl ReferenceScales {
    /// The scales, checked: both must be finite and positive.
    pub fn new(airspeed: MetersPerSecond, chord: Meters) -> Result<Self, crate::InputError> {
        crate::error::positive("condition.airspeed", airspeed.0)?;
        crate::error::positive("aircraft.chord", chord.0)?;
        Ok(Self { airspeed, chord })
    }

    /// `cbar / (2 V0)`: seconds per unit tau (Eq. 3).
    pub fn seconds_per_tau(&self) -> f64 {
        self.chord.0 / (2.0 * self.airspeed.0)
    }

    /// `2 V0 / cbar`: converts a rate per unit tau into a rate per second.
    pub fn rate_factor(&self) -> f64 {
        2.0 * self.airspeed.0 / self.chord.0
    }

    /// A dimensionless eigenvalue in 1/s.
    pub fn per_second(&self, lambda: PerTau) -> PerSecond {
        PerSecond(lambda.0 * self.rate_factor())
    }

    /// A dimensional eigenvalue per unit tau.
    pub fn per_tau(&self, lambda: PerSecond) -> PerTau {
        PerTau(lambda.0 * self.seconds_per_tau())
    }

    /// A dimensionless rate (per unit tau) in 1/s.
    pub fn rate_per_second(&self, rate_per_tau: f64) -> PerSecondRate {
        PerSecondRate(rate_per_tau * self.rate_factor())
    }

    /// A dimensionless time (tau) in seconds.
    pub fn seconds(&self, tau: f64) -> Seconds {
        Seconds(tau * self.seconds_per_tau())
    }
}
