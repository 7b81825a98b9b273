//! # phugoid-core
//!
//! The longitudinal flight dynamics of a conventional airplane after W. F. Phillips, "Phugoid Approximation
//! for Conventional Airplanes", *Journal of Aircraft* 37(1), 2000. Equation numbers are the paper's.
//!
//! Data flows one way:
//!
//! ```text
//! Case (SI) --Eq. (4)--> Derivatives --Eq. (1)--> exact | lanchester | classic | bloy | phillips ...
//!                          + ReferenceScales (V0, cbar) -> 1/s, period, damping ratio, time to half
//! ```
//!
//! ```
//! use phugoid_core::{Analysis, Case, Method};
//! let model = Case::mechanics_of_flight().model().unwrap();
//! let analysis = Analysis::new(&model).unwrap();
//! let exact = analysis.phugoid(Method::Exact).unwrap();
//! let approx = analysis.phugoid(Method::PhillipsLevel).unwrap();
//! let (e, a) = (exact.roots.dominant(), approx.roots.dominant());
//! assert!((a - e).norm() < 0.01 * e.norm());
//! ```

#[cfg(feature = "files")]
pub mod aircraft;
pub mod analysis;
mod applicability;
pub mod approx;
pub mod atmosphere;
pub mod batch;
pub mod case;
#[cfg(feature = "files")]
pub mod case_file;
mod coded;
pub mod damping;
pub mod derivatives;
pub mod error;
pub mod exact;
pub mod handling;
pub mod import;
pub mod longitudinal;
pub mod mode;
#[cfg(feature = "serde")]
pub mod report;
pub mod response;
pub mod sensitivity;
mod simd;
pub mod spec;
pub mod status;
pub mod suggest;
pub mod sweep;
pub mod system;
pub mod units;

pub use analysis::{Analysis, Approximation};
pub use applicability::NotApplicable;
pub use approx::{estimate, estimate_roots, Method};
pub use case::{AeroCoefficients, Airplane, Case, DragPolar, FlightCondition, Thrust};
pub use damping::{DampingSplit, PhugoidRatios};
pub use derivatives::{Derivatives, Model};
pub use error::{Error, InputError};
pub use exact::ExactSolution;
pub use mode::{AmplitudeTime, ModeCharacteristics, ModeSolution, Roots};
pub use num_complex::Complex64;
pub use spec::{Air, CaseSpec, DimensionalSpec, LiftDrag};
pub use status::Status;
pub use sweep::{Axis, Parameter, Sweep, SweepError, SweepSpec, SweepTable};
pub use system::Eigenvector;
pub use units::{PerSecond, PerTau, ReferenceScales};
