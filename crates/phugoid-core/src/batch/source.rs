//! Where a chunk's passes read a point: Eq. (1)'s eight columns as they are, or the full model's columns
//! ([`FullChunk`]), lane-wise or one by one.

use super::DerivativeColumns;
use crate::exact::point::Point;
use crate::exact::structured::{plus, Extras, FullInput, KernelInput, Prepared, VectorInput};
use crate::longitudinal::derivatives::sin_cos_lanes;
use crate::longitudinal::FullDerivatives;
use crate::sensitivity::eigen::GradientInput;
use crate::simd::{LaneMask, Lanes, Real, VectorGroup};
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
///
/// Why each column is sliced to exactly the group's points: over a [`Source::prefix`], whose columns all
/// have the same length, the compiler then finds the columns' bounds checks the same one and makes it
/// once per group (sliced from `.0` on, it checked each column twice).
pub(super) struct GroupAt(pub usize);

impl<G: VectorGroup> Fetch<G> for GroupAt {
    #[inline(always)]
    fn fetch(&self, column: &[f64]) -> G {
        G::load(&column[self.0..self.0 + G::POINTS])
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

/// A lane group's fetch read in parts: the part of its lanes from `start` on.
pub(super) trait Part {
    fn part(&self, start: usize) -> Self;
}

impl Part for At {
    #[inline(always)]
    fn part(&self, start: usize) -> Self {
        At(self.0 + start)
    }
}

impl Part for Gather<'_> {
    #[inline(always)]
    fn part(&self, start: usize) -> Self {
        Gather(&self.0[start..])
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
    /// A lane group as the kernel pass takes it.
    type KernelIn<const L: usize>: KernelInput<Lanes<L>>;
    /// Number of points.
    fn len(&self) -> usize;
    /// The first `n` points (`n <= len()`), every column sliced to exactly `n`: what a loop over lane
    /// groups reads, so that each group's bounds check is one ([`GroupAt`]).
    fn prefix(&self, n: usize) -> Self;
    /// The input `f` reads.
    fn input<T: Real, F: Fetch<T>>(&self, f: &F) -> Self::In<T>;
    /// The kernel pass's input for the lane group `f` reads.
    fn kernel_input<const L: usize, F>(&self, f: &F) -> Self::KernelIn<L>
    where
        F: Part + Fetch<Lanes<L>> + Fetch<Lanes<PREPARED_LANES>>;
    /// Point `i`.
    fn point(&self, i: usize) -> Self::Point;
}

/// Eq. (1): the eight columns as they are (today's arithmetic).
impl Source for DerivativeColumns<'_> {
    type In<T: Real> = [T; 8];
    type KernelIn<const L: usize> = [Lanes<L>; 8];
    type Point = Derivatives;
    #[inline(always)]
    fn len(&self) -> usize {
        DerivativeColumns::len(self)
    }
    #[inline(always)]
    fn prefix(&self, n: usize) -> Self {
        DerivativeColumns::prefix(self, n)
    }
    /// The eight inputs themselves: the kernel forms Eq. (1)'s quartic in registers.
    #[inline(always)]
    fn kernel_input<const L: usize, F>(&self, f: &F) -> [Lanes<L>; 8]
    where
        F: Part + Fetch<Lanes<L>> + Fetch<Lanes<PREPARED_LANES>>,
    {
        self.input(f)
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

/// Points whose full-model quartic is formed side by side ahead of the kernel ([`Source::kernel_input`]).
///
/// Why fewer than the kernel's lane group: the fourteen inputs of a group of 16, two AVX-512 registers
/// each, do not fit the registers beside the quartic's temporaries (a third of the kernel's samples were
/// on spilled operands); a group of 8 does.
pub(super) const PREPARED_LANES: usize = 8;

/// The full model's columns of a chunk, read as they are: each point's effective R_x, R_z, R_M
/// ([`FullDerivatives::effective`]'s [`plus`]) and the sine and cosine of its climb angle
/// ([`FullDerivatives::climb_sin_cos`], lane-wise by [`sin_cos_lanes`]) are formed where the
/// point is read, an absent column as its constant.
///
/// Why not prepared once per chunk: writing prepared columns and reading them back cost more than forming
/// them in registers again in each pass.
pub(super) struct FullChunk<'a>(DerivativeColumns<'a>);

impl<'a> FullChunk<'a> {
    pub(super) fn new(cols: &DerivativeColumns<'a>) -> Self {
        Self(*cols)
    }
}

impl Source for FullChunk<'_> {
    type In<T: Real> = FullInput<T>;
    type KernelIn<const L: usize> = Prepared<Lanes<L>>;
    type Point = FullDerivatives;
    #[inline(always)]
    fn len(&self) -> usize {
        self.0.len()
    }
    #[inline(always)]
    fn prefix(&self, n: usize) -> Self {
        Self(self.0.prefix(n))
    }
    /// The quartic and validity of the lane group, formed [`PREPARED_LANES`] points at a time.
    #[inline(always)]
    fn kernel_input<const L: usize, F>(&self, f: &F) -> Prepared<Lanes<L>>
    where
        F: Part + Fetch<Lanes<L>> + Fetch<Lanes<PREPARED_LANES>>,
    {
        const { assert!(L.is_multiple_of(PREPARED_LANES)) };
        let mut c = [Lanes([0.0; L]); 4];
        let mut valid = LaneMask([0; L]);
        for start in (0..L).step_by(PREPARED_LANES) {
            let x: FullInput<Lanes<PREPARED_LANES>> = self.input(&f.part(start));
            let part = start..start + PREPARED_LANES;
            for (ck, qk) in c.iter_mut().zip(x.quartic()) {
                ck.0[part.clone()].copy_from_slice(&qk.0);
            }
            valid.0[part].copy_from_slice(&x.valid().0);
        }
        Prepared { c, valid }
    }
    #[inline(always)]
    fn input<T: Real, F: Fetch<T>>(&self, f: &F) -> FullInput<T> {
        let c = self.0.columns();
        // EXTRA_NAMES order: rx_u, rz_u, rm_u, rx_q, rz_q, rz_alpha_dot, rm_alpha_dot, climb_angle.
        let e = &self.0.extras;
        let (sin, cos) = match e[7] {
            None => (T::splat(0.0), T::splat(1.0)),
            Some(g) => sin_cos_lanes(f.fetch(g)),
        };
        FullInput {
            // Written out for the reason of Eq. (1)'s `input` above.
            x: [
                with_speed_part(f, c[0], e[0]),
                with_speed_part(f, c[1], e[1]),
                with_speed_part(f, c[2], e[2]),
                f.fetch(c[3]),
                f.fetch(c[4]),
                f.fetch(c[5]),
                f.fetch(c[6]),
                f.fetch(c[7]),
            ],
            e: Extras {
                rx_q: fetch_or_zero(f, e[3]),
                rz_q: fetch_or_zero(f, e[4]),
                rz_alpha_dot: fetch_or_zero(f, e[5]),
                rm_alpha_dot: fetch_or_zero(f, e[6]),
                sin,
                cos,
            },
        }
    }
    fn point(&self, i: usize) -> FullDerivatives {
        self.0.get_full(i)
    }
}

/// A derivative with its speed part added where that column is given ([`FullDerivatives::effective`]).
// Functions, not closures: a closure returning lanes is not inlined, and its result is copied.
#[inline(always)]
fn with_speed_part<T: Real, F: Fetch<T>>(f: &F, base: &[f64], speed: Option<&[f64]>) -> T {
    match speed {
        None => f.fetch(base),
        Some(u) => plus(f.fetch(base), f.fetch(u)),
    }
}

/// An extra term, zero where its column is absent.
#[inline(always)]
fn fetch_or_zero<T: Real, F: Fetch<T>>(f: &F, column: Option<&[f64]>) -> T {
    match column {
        None => T::splat(0.0),
        Some(x) => f.fetch(x),
    }
}
