//! The standard atmosphere against the U.S. Standard Atmosphere 1976 tables.
//!
//! Reference values are the standard's printed tables (five significant digits), not this code's output:
//! its Table I by geometric altitude, and the layer base values by geopotential altitude (H = 11 km:
//! p = 22632.06 Pa, rho = 0.36392 kg/m^3; H = 20 km: p = 5474.889 Pa, rho = 0.088035 kg/m^3).

use phugoid_core::atmosphere::{geopotential, standard};
use phugoid_core::units::Meters;

fn close(what: &str, got: f64, want: f64, rel: f64) {
    assert!(
        ((got - want) / want).abs() <= rel,
        "{what}: got {got}, table {want} (relative tolerance {rel})"
    );
}

/// (geometric altitude m, temperature K, pressure Pa, density kg/m^3) from the 1976 standard's Table I.
const TABLE_GEOMETRIC: [(f64, f64, f64, f64); 6] = [
    (0.0, 288.150, 101_325.0, 1.2250),
    (1000.0, 281.651, 89_876.0, 1.1117),
    (3000.0, 268.659, 70_121.0, 0.909_25),
    (5000.0, 255.676, 54_048.0, 0.736_43),
    (11_000.0, 216.774, 22_700.0, 0.364_80),
    (20_000.0, 216.650, 5_529.3, 0.088_910),
];

#[test]
fn table_by_geometric_altitude() {
    for (z, t, p, rho) in TABLE_GEOMETRIC {
        let state = standard(geopotential(Meters(z))).unwrap();
        // Five printed digits: half a unit in the last place is at most 5e-5 relative (1e-4 for 1.1117).
        close(&format!("T at {z} m"), state.temperature, t, 2e-5);
        close(&format!("p at {z} m"), state.pressure, p, 6e-5);
        close(&format!("rho at {z} m"), state.density.0, rho, 6e-5);
    }
}

#[test]
fn layer_bases_by_geopotential_altitude() {
    let sea = standard(Meters(0.0)).unwrap();
    close("rho at 0", sea.density.0, 1.2250, 1e-5);
    let h11 = standard(Meters(11_000.0)).unwrap();
    close("T at H = 11 km", h11.temperature, 216.65, 1e-9);
    close("p at H = 11 km", h11.pressure, 22_632.06, 1e-6);
    close("rho at H = 11 km", h11.density.0, 0.363_92, 2e-5);
    let h20 = standard(Meters(20_000.0)).unwrap();
    close("p at H = 20 km", h20.pressure, 5_474.889, 1e-6);
    close("rho at H = 20 km", h20.density.0, 0.088_035, 2e-5);
}

#[test]
fn continuous_at_the_tropopause_and_ideal_gas() {
    let below = standard(Meters(11_000.0 - 1e-6)).unwrap();
    let above = standard(Meters(11_000.0 + 1e-6)).unwrap();
    close("p across 11 km", above.pressure, below.pressure, 1e-9);
    close("T across 11 km", above.temperature, below.temperature, 1e-9);
    // p = rho R T with R = R* / M0 = 8314.32 / 28.9644 (the standard's constants).
    for h in [-500.0, 0.0, 4321.0, 11_000.0, 17_500.0, 20_000.0] {
        let s = standard(Meters(h)).unwrap();
        close(
            &format!("ideal gas at {h} m"),
            s.pressure,
            s.density.0 * (8314.32 / 28.9644) * s.temperature,
            1e-9,
        );
    }
}

#[test]
fn density_falls_monotonically() {
    let mut last = f64::INFINITY;
    for k in 0..=205 {
        let h = -500.0 + 100.0 * k as f64;
        let rho = standard(Meters(h)).unwrap().density.0;
        assert!(rho < last, "density not falling at {h} m");
        last = rho;
    }
}

#[test]
fn out_of_range_is_an_error_naming_the_field() {
    for h in [-501.0, 20_000.1, f64::NAN, f64::INFINITY] {
        let err = standard(Meters(h)).unwrap_err();
        assert_eq!(err.field, "condition.altitude");
        assert!(err.to_string().contains("20000"), "{err}");
    }
}

#[test]
fn geopotential_conversion() {
    // H = r0 Z / (r0 + Z), r0 = 6356766 m: 11 km geometric is 10981.00 m geopotential.
    let h = geopotential(Meters(11_000.0)).0;
    assert!((h - 10_981.00).abs() < 0.01, "{h}");
    assert_eq!(geopotential(Meters(0.0)).0, 0.0);
}
