//! The International Standard Atmosphere (U.S. Standard Atmosphere 1976) to 20 km geopotential altitude:
//! the troposphere (lapse rate -6.5 K/km to 11 km) and the isothermal lower stratosphere (216.65 K to 20 km).

use crate::error::InputError;
use crate::units::{KilogramsPerCubicMeter, Meters};

/// Sea-level temperature, K.
pub const T0: f64 = 288.15;
/// Sea-level pressure, Pa.
pub const P0: f64 = 101_325.0;
/// Specific gas constant of air, J/(kg K): R* / M0 with the 1976 standard's R* = 8314.32 J/(kmol K) and
/// M0 = 28.9644 kg/kmol (287.0531; with it the layer bases come out as the standard prints them, e.g.
/// 22632.06 Pa at 11 km and 5474.889 Pa at 20 km).
pub const R_AIR: f64 = 8314.32 / 28.9644;
/// Standard gravity used by the standard, m/s^2.
pub const G0: f64 = 9.80665;
/// Tropospheric lapse rate, K/m.
pub const LAPSE: f64 = -0.0065;
/// Tropopause geopotential altitude, m.
pub const TROPOPAUSE: f64 = 11_000.0;
/// Highest altitude covered here, m.
pub const CEILING: f64 = 20_000.0;

/// Temperature (K), pressure (Pa) and density at a geopotential altitude.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AtmosphereState {
    /// Temperature, K.
    pub temperature: f64,
    /// Pressure, Pa.
    pub pressure: f64,
    /// Density.
    pub density: KilogramsPerCubicMeter,
}

/// The standard atmosphere at geopotential `altitude`, from -500 m to 20 km.
pub fn standard(altitude: Meters) -> Result<AtmosphereState, InputError> {
    let h = altitude.0;
    if !(h.is_finite() && (-500.0..=CEILING).contains(&h)) {
        return Err(InputError::new(
            "condition.altitude",
            h,
            "a geopotential altitude from -500 m to 20000 m",
        ));
    }
    let (temperature, pressure) = if h <= TROPOPAUSE {
        let t = T0 + LAPSE * h;
        (t, P0 * (t / T0).powf(-G0 / (LAPSE * R_AIR)))
    } else {
        let t11 = T0 + LAPSE * TROPOPAUSE;
        let p11 = P0 * (t11 / T0).powf(-G0 / (LAPSE * R_AIR));
        (t11, p11 * (-G0 * (h - TROPOPAUSE) / (R_AIR * t11)).exp())
    };
    Ok(AtmosphereState {
        temperature,
        pressure,
        density: KilogramsPerCubicMeter(pressure / (R_AIR * temperature)),
    })
}

/// The effective Earth radius r0 of the 1976 standard, m, relating geometric and geopotential altitude.
pub const EARTH_RADIUS: f64 = 6_356_766.0;

/// Geopotential altitude `H = r0 Z / (r0 + Z)` of a geometric altitude `Z` (U.S. Standard Atmosphere 1976,
/// Eq. 18). The standard's tables are printed against geometric altitude; [`standard`] takes geopotential
/// altitude (the two differ by 19 m at 11 km and 63 m at 20 km).
pub fn geopotential(geometric: Meters) -> Meters {
    Meters(EARTH_RADIUS * geometric.0 / (EARTH_RADIUS + geometric.0))
}
