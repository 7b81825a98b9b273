//! The physics Phillips' approximation reveals: the ratios R_s, R_d, R_p (Eqs. 35-37), the undamped
//! natural frequency (Eqs. 33, 39) and the split of phugoid damping into drag, pitch and phase damping
//! (Eqs. 40, 42, 47), with their drag-polar forms (Eqs. 41, 43-46).
//!
//! Damping here is `-Re(lambda)`: positive damps, negative drives the phugoid divergent.

use crate::applicability::{is_zero, NotApplicable, Verdict};
use crate::case::{Airplane, DragPolar, FlightCondition};
use crate::derivatives::pitch_denominator;
use crate::units::{PerSecondRate, ReferenceScales};
use crate::Derivatives;

/// The phugoid stability, pitch-damping and phase-divergence ratios (`T`: `f64`, or lanes of airplanes
/// inside the crate).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct PhugoidRatios<T = f64> {
    /// `R_s = R_M,alpha / (R_M,alpha - R_z,alpha R_M,q)`, Eq. (35).
    pub stability: T,
    /// `R_d = R_x,alpha R_M,q / (R_M,alpha - R_z,alpha R_M,q)`, Eq. (36).
    pub pitch_damping: T,
    /// `R_p = R_g R_s (R_z,alpha + R_M,q) / (R_M,alpha - R_z,alpha R_M,q)`, Eq. (37).
    pub phase_divergence: T,
}

impl PhugoidRatios {
    /// Eqs. (35)-(37). Not applicable where `R_M,alpha - R_z,alpha R_M,q = 0`.
    pub fn new(d: &Derivatives) -> Result<Self, NotApplicable> {
        let (r, why) = ratios(&d.to_array(), Ok(()));
        why.map(|()| r)
    }
}

/// [`PhugoidRatios::new`] of one airplane or lanes of them (`d` in the order of
/// [`Derivatives::to_array`]), with `why` updated.
#[inline(always)]
pub(crate) fn ratios<T: Verdict>(d: &[T; 8], why: T::Why) -> (PhugoidRatios<T>, T::Why) {
    let [_, _, _, rg, rx_alpha, rz_alpha, rm_alpha, rm_q] = *d;
    let (den, why) = checked_denominator(rz_alpha, rm_alpha, rm_q, why);
    let stability = rm_alpha / den;
    let r = PhugoidRatios {
        stability,
        pitch_damping: rx_alpha * rm_q / den,
        phase_divergence: rg * stability * (rz_alpha + rm_q) / den,
    };
    (r, why)
}

/// `R_M,alpha - R_z,alpha R_M,q`, the denominator of Eqs. (25)-(28) and (35)-(37), of one airplane or lanes
/// of them, with `why` updated where it is zero or not finite (no ratio over it exists).
#[inline(always)]
pub(crate) fn checked_denominator<T: Verdict>(
    rz_alpha: T,
    rm_alpha: T,
    rm_q: T,
    why: T::Why,
) -> (T, T::Why) {
    let den = pitch_denominator(rz_alpha, rm_alpha, rm_q);
    let why = T::unless(
        why,
        is_zero(den) | !den.finite(),
        NotApplicable::Singular("R_M,alpha - R_z,alpha R_M,q = 0"),
    );
    (den, why)
}

/// Undamped natural frequency in 1/s from Eq. (38) without damping, Eq. (39):
/// `omega_n = (2 V0 / cbar) R_g sqrt(2 R_s) = sqrt(2) (g / V0) sqrt(R_s)`.
pub fn natural_frequency_per_second(
    d: &Derivatives,
    scales: &ReferenceScales,
) -> Result<PerSecondRate, NotApplicable> {
    let r = PhugoidRatios::new(d)?;
    if r.stability < 0.0 {
        return Err(NotApplicable::NoNaturalFrequency);
    }
    Ok(scales.rate_per_second(d.rg * (2.0 * r.stability).sqrt()))
}

/// The three components of phugoid damping, `-Re(lambda)` split by origin. `T` is `f64` per unit tau, or
/// [`PerSecondRate`].
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct DampingSplit<T> {
    /// Drag damping, Eq. (40).
    pub drag: T,
    /// Pitch damping, Eq. (42).
    pub pitch: T,
    /// Phase damping, Eq. (47).
    pub phase: T,
}

impl DampingSplit<f64> {
    /// Per unit tau, from Eq. (38) (level flight, aligned speed-independent thrust):
    /// drag `R_g C_D/C_L`, pitch `R_g R_d`, phase `-R_g R_p`.
    pub fn level(d: &Derivatives, r: &PhugoidRatios, cd_over_cl: f64) -> Self {
        Self {
            drag: d.rg * cd_over_cl,
            pitch: d.rg * r.pitch_damping,
            phase: -d.rg * r.phase_divergence,
        }
    }

    /// Per unit tau, from Eq. (34), which needs no C_D/C_L: drag `-R_x/2`, pitch `-R_z R_d / 2`,
    /// phase `R_z R_p / 2`. Equal to [`DampingSplit::level`] under Eqs. (8)-(9).
    pub fn general(d: &Derivatives, r: &PhugoidRatios) -> Self {
        Self {
            drag: -0.5 * d.rx,
            pitch: -0.5 * d.rz * r.pitch_damping,
            phase: 0.5 * d.rz * r.phase_divergence,
        }
    }

    /// The total damping per unit tau.
    pub fn total(&self) -> f64 {
        self.drag + self.pitch + self.phase
    }

    /// In 1/s: Eqs. (40), (42), (47) (`(g/V0) C_D/C_L`, `(g/V0) R_d`, `-(g/V0) R_p` for the level split).
    pub fn per_second(&self, scales: &ReferenceScales) -> DampingSplit<PerSecondRate> {
        DampingSplit {
            drag: scales.rate_per_second(self.drag),
            pitch: scales.rate_per_second(self.pitch),
            phase: scales.rate_per_second(self.phase),
        }
    }
}

impl DampingSplit<PerSecondRate> {
    /// The total damping in 1/s.
    pub fn total(&self) -> PerSecondRate {
        PerSecondRate(self.drag.0 + self.pitch.0 + self.phase.0)
    }
}

/// `C_x,alpha = C_L cos(alpha) + C_L,alpha sin(alpha) + C_D sin(alpha) - C_D,alpha cos(alpha)`, Eq. (43), at
/// angle of attack `alpha` (rad); Eq. (4) uses its small-angle form `C_L - C_D,alpha`.
pub fn cx_alpha(cl: f64, cd: f64, cl_alpha: f64, cd_alpha: f64, alpha: f64) -> f64 {
    let (sin, cos) = alpha.sin_cos();
    cl * cos + cl_alpha * sin + cd * sin - cd_alpha * cos
}

/// `C_x,alpha = C_L (1 - 2 C_L,alpha / (pi e R_A))`, Eq. (45): Eq. (43) at small angle with C_D,alpha from
/// the polar, Eq. (44).
pub fn cx_alpha_polar(cl: f64, cl_alpha: f64, polar: &DragPolar) -> f64 {
    cl * (1.0 - 2.0 * cl_alpha * polar.induced_factor())
}

/// The damping split in the dimensional forms of the Discussion, for an airplane in trimmed level flight
/// with a parabolic drag polar: C_L = m g / (q A_w), Eq. (41) for drag, Eqs. (44)-(46) for pitch and
/// Eq. (47) for phase damping.
///
/// `cl_alpha`, `cm_alpha`, `cm_q` are the slopes; `C_z,alpha = -C_L,alpha - C_D` as in Eq. (4).
pub fn drag_polar_split(
    airplane: &Airplane,
    condition: &FlightCondition,
    polar: &DragPolar,
    cl_alpha: f64,
    cm_alpha: f64,
    cm_q: f64,
) -> DampingSplit<PerSecondRate> {
    let g = condition.gravity.0;
    let v0 = condition.airspeed.0;
    let rho = condition.density.0;
    let s = airplane.wing_area.0;
    let cbar = airplane.chord.0;
    let m = airplane.mass.0;
    let q_s = condition.dynamic_pressure() * s;
    let cl = m * g / q_s;
    let cd = polar.cd(cl);
    // Eq. (41).
    let drag = (g / v0)
        * (polar.cd0 * q_s / (m * g)
            + m * g / (q_s * std::f64::consts::PI * polar.oswald * polar.aspect_ratio));
    // Dimensionless mass 4m / (rho A_w cbar) and inertia 8 I_yy / (rho A_w cbar^3).
    let mass = 4.0 * m / (rho * s * cbar);
    let inertia = 8.0 * airplane.iyy.0 / (rho * s * cbar.powi(3));
    let cz_alpha = -cl_alpha - cd;
    let den = mass * cm_alpha - cz_alpha * cm_q;
    // Eq. (46), with C_x,alpha of Eq. (45).
    let pitch =
        m * g * g / (q_s * v0) * (1.0 - 2.0 * cl_alpha * polar.induced_factor()) * (cm_q / den);
    // Eq. (47).
    let stability = mass * cm_alpha / den;
    let phase =
        -g * g * cbar / (2.0 * v0.powi(3)) * stability * (inertia * cz_alpha + mass * cm_q) / den;
    DampingSplit {
        drag: PerSecondRate(drag),
        pitch: PerSecondRate(pitch),
        phase: PerSecondRate(phase),
    }
}
