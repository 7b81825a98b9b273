//! Where a chunk's passes read a point: Eq. (1)'s eight columns as they are, or the full model's columns
//! prepared once per chunk ([`FullChunk`]), lane-wise or one by one.

use super::DerivativeColumns;
use crate::exact::point::Point;
use crate::exact::structured::{Extras, FullInput, KernelInput, VectorInput};
use crate::longitudinal::derivatives::{plus, sin_cos, sin_cos_lanes};
use crate::longitudinal::FullDerivatives;
use crate::sensitivity::eigen::GradientInput;
use crate::simd::{self, Compiled, Lanes, Real, VectorGroup};
use crate::Derivatives;

/// How one value of a column is read for a lane group or a point.
pub(super) trait Fetch<T> {
    fn fetch(&self, column: &[f64]) -> T;
}

/// The `L` consecutive points from `.0`, as the kernel's lanes.
pub(super) struct At(pub usize);

impl<const L: usize> Fetch<Lanes<L>> for At {
    #[inline(always)]
    fn fetch(&self, column: &[f64]) -> Lanes<L> {
        Lanes::load(&column[self.0..])
    }
}

/// The consecutive points from `.0`, as a vector pass's lane group.
pub(super) struct GroupAt(pub usize);

impl<G: VectorGroup> Fetch<G> for GroupAt {
    #[inline(always)]
    fn fetch(&self, column: &[f64]) -> G {
        G::load(&column[self.0..])
    }
}

/// Gathered points (each the index of a point and the kernel iterate it resumes from).
pub(super) struct Gather<'a>(pub &'a [(usize, [f64; 2])]);

impl<const L: usize> Fetch<Lanes<L>> for Gather<'_> {
    #[inline(always)]
    fn fetch(&self, column: &[f64]) -> Lanes<L> {
        Lanes(std::array::from_fn(|l| column[self.0[l].0]))
    }
}

/// One point.
pub(super) struct One(pub usize);

impl Fetch<f64> for One {
    #[inline(always)]
    fn fetch(&self, column: &[f64]) -> f64 {
        column[self.0]
    }
}

/// A chunk's inputs as the passes read them.
pub(super) trait Source: Sync {
    /// A point, or lanes of points, as the structured solver takes it.
    type In<T: Real>: KernelInput<T> + VectorInput<T> + GradientInput<T>;
    /// A point as the later tiers take it.
    type Point: Point;
    /// Number of points.
    fn len(&self) -> usize;
    /// The input `f` reads.
    fn input<T: Real, F: Fetch<T>>(&self, f: &F) -> Self::In<T>;
    /// Point `i`.
    fn point(&self, i: usize) -> Self::Point;
}

/// Eq. (1): the eight columns as they are (today's arithmetic).
impl Source for DerivativeColumns<'_> {
    type In<T: Real> = [T; 8];
    type Point = Derivatives;
    #[inline(always)]
    fn len(&self) -> usize {
        DerivativeColumns::len(self)
    }
    #[inline(always)]
    fn input<T: Real, F: Fetch<T>>(&self, f: &F) -> [T; 8] {
        let c = self.columns();
        // Written out, not `array::from_fn`: from_fn builds the lanes in a temporary and copies them
        // (a call to memcpy per lane group), where the literal is built in place.
        [
            f.fetch(c[0]),
            f.fetch(c[1]),
            f.fetch(c[2]),
            f.fetch(c[3]),
            f.fetch(c[4]),
            f.fetch(c[5]),
            f.fetch(c[6]),
            f.fetch(c[7]),
        ]
    }
    fn point(&self, i: usize) -> Derivatives {
        self.get(i)
    }
}

/// The full model's columns of a chunk, prepared once for every pass: the effective R_x, R_z, R_M
/// ([`FullDerivatives::effective`]), the sine and cosine of the climb angle
/// ([`FullDerivatives::climb_sin_cos`]), the absent extra columns as zeros.
pub(super) struct FullChunk<'a> {
    cols: DerivativeColumns<'a>,
    /// The effective eight, in the order of [`Derivatives::NAMES`] (R_x, R_z, R_M computed, the rest
    /// borrowed).
    x: [std::borrow::Cow<'a, [f64]>; 8],
    /// R_x,q, R_z,q, R_z,alphadot, R_M,alphadot, sin gamma0, cos gamma0.
    e: [std::borrow::Cow<'a, [f64]>; 6],
}

impl<'a> FullChunk<'a> {
    /// Column by column (no per-point structs): R_x, R_z, R_M plus their speed parts where given
    /// ([`FullDerivatives::effective`]'s `plus`), the climb's sine and cosine where a climb column is given
    /// ([`FullDerivatives::climb_sin_cos`]'s [`sin_cos`], lane-wise by [`sin_cos_lanes`]), absent columns as
    /// constants; compiled for the best instruction set the processor has.
    pub(super) fn new(cols: &DerivativeColumns<'a>) -> Self {
        struct Prepare<'b, 'a>(&'b DerivativeColumns<'a>);
        impl<'a> Compiled for Prepare<'_, 'a> {
            type Out = FullChunk<'a>;
            #[inline(always)]
            fn run(self) -> FullChunk<'a> {
                prepare(self.0)
            }
        }
        simd::best(Prepare(cols))
    }
}

/// Lanes of [`sin_cos_lanes`] in [`prepare`].
const CLIMB_LANES: usize = 8;

/// [`FullChunk::new`]'s body.
#[inline(always)]
fn prepare<'a>(cols: &DerivativeColumns<'a>) -> FullChunk<'a> {
    use std::borrow::Cow;
    let n = cols.len();
    let base = cols.columns();
    let constant = |v: f64| Cow::Owned(vec![v; n]);
    // EXTRA_NAMES order: rx_u, rz_u, rm_u, rx_q, rz_q, rz_alpha_dot, rm_alpha_dot, climb_angle.
    let with_speed_part = |j: usize| -> Cow<'a, [f64]> {
        match cols.extras[j] {
            None => Cow::Borrowed(base[j]),
            Some(e) => Cow::Owned(base[j].iter().zip(e).map(|(&a, &b)| plus(a, b)).collect()),
        }
    };
    let x = std::array::from_fn(|j| match j {
        0..=2 => with_speed_part(j),
        _ => Cow::Borrowed(base[j]),
    });
    let extra = |k: usize| cols.extras[k].map_or_else(|| constant(0.0), Cow::Borrowed);
    let (sin, cos) = match cols.extras[7] {
        None => (constant(0.0), constant(1.0)),
        Some(g) => {
            let mut sin = vec![0.0; n];
            let mut cos = vec![0.0; n];
            let lanes = n - n % CLIMB_LANES;
            for i in (0..lanes).step_by(CLIMB_LANES) {
                let (s, c) = sin_cos_lanes(Lanes::<CLIMB_LANES>::load(&g[i..]));
                sin[i..i + CLIMB_LANES].copy_from_slice(&s.0);
                cos[i..i + CLIMB_LANES].copy_from_slice(&c.0);
            }
            for i in lanes..n {
                (sin[i], cos[i]) = sin_cos(g[i]);
            }
            (Cow::Owned(sin), Cow::Owned(cos))
        }
    };
    let e = [extra(3), extra(4), extra(5), extra(6), sin, cos];
    FullChunk { cols: *cols, x, e }
}

impl Source for FullChunk<'_> {
    type In<T: Real> = FullInput<T>;
    type Point = FullDerivatives;
    #[inline(always)]
    fn len(&self) -> usize {
        self.cols.len()
    }
    #[inline(always)]
    fn input<T: Real, F: Fetch<T>>(&self, f: &F) -> FullInput<T> {
        let e = &self.e;
        FullInput {
            // Written out for the reason of Eq. (1)'s `input` above.
            x: [
                f.fetch(&self.x[0]),
                f.fetch(&self.x[1]),
                f.fetch(&self.x[2]),
                f.fetch(&self.x[3]),
                f.fetch(&self.x[4]),
                f.fetch(&self.x[5]),
                f.fetch(&self.x[6]),
                f.fetch(&self.x[7]),
            ],
            e: Extras {
                rx_q: f.fetch(&e[0]),
                rz_q: f.fetch(&e[1]),
                rz_alpha_dot: f.fetch(&e[2]),
                rm_alpha_dot: f.fetch(&e[3]),
                sin: f.fetch(&e[4]),
                cos: f.fetch(&e[5]),
            },
        }
    }
    fn point(&self, i: usize) -> FullDerivatives {
        self.cols.get_full(i)
    }
}
