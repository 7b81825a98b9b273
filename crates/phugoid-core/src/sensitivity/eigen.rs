//! The derivative of a simple eigenvalue of the full model (Eq. 1 as its special case) with respect to each
//! of its sixteen dimensionless derivatives, from the left and right eigenvectors of the generalized problem
//! `A v = lambda E v`, `w^T A = lambda w^T E` on the dynamic block `(v, alpha, q, theta)`:
//!
//! ```text
//! d lambda / d p = w^T (dA/dp - lambda dE/dp) v / (w^T E v)
//! ```
//!
//! `A` is the right-hand side of the full model (see [`crate::longitudinal::derivatives`]) and `E` its mass
//! matrix (`1 - R_z,alphadot` on the alpha row, `-R_M,alphadot` in the q row's alpha column); the positions
//! feed nothing back, so their rows and columns add nothing. Each derivative is one entry of `A` or `E`
//! (R_g and the climb angle two), so each `d lambda / d p` is one or two products `w_i v_j`.
//!
//! The eigenvectors come together, as one matrix, from the adjugate of `N = lambda E - A`: for a simple
//! eigenvalue `adj(N) = c v w^T`, so `adj(N)` holds `c v_j w_i` at `(j, i)` and `tr(E adj(N)) = c w^T E v`:
//! no eigenvector has to be chosen, scaled or extracted. `N` is sparse (its theta row is `(0, 0, -1,
//! lambda)`, its q row has no theta entry) and only its diagonal and the alpha-dot entries are complex, so
//! the adjugate is written out for that structure ([`adjugate_of`], checked against the general 4x4
//! adjugate by a test). The arithmetic is generic over [`Real`], so one straight-line code serves one point
//! (`f64`) and lanes of points in the batch, with the same bits.

use crate::exact::structured::{Extras, FullInput};
use crate::longitudinal::FullDerivatives;
use crate::simd::Real;
use num_complex::Complex64;

/// The number of derivatives a gradient has: [`crate::Derivatives::NAMES`], then
/// [`FullDerivatives::EXTRA_NAMES`].
pub const GRADIENT_LEN: usize = 16;

/// The derivatives a gradient is taken along, in its order: the eight of Eq. (1), then the full model's
/// terms.
pub fn gradient_names() -> [&'static str; GRADIENT_LEN] {
    let mut names = [""; GRADIENT_LEN];
    names[..8].copy_from_slice(&crate::Derivatives::NAMES);
    names[8..].copy_from_slice(&FullDerivatives::EXTRA_NAMES);
    names
}

/// A complex number over [`Real`] lanes.
#[derive(Clone, Copy)]
pub(crate) struct C<T> {
    pub re: T,
    pub im: T,
}

impl<T: Real> C<T> {
    #[inline(always)]
    fn real(re: T) -> Self {
        C {
            re,
            im: T::splat(0.0),
        }
    }
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        C {
            re: self.re * o.re - self.im * o.im,
            im: self.re * o.im + self.im * o.re,
        }
    }
    /// Times a real `r`.
    #[inline(always)]
    fn scale(self, r: T) -> Self {
        C {
            re: self.re * r,
            im: self.im * r,
        }
    }
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        C {
            re: self.re + o.re,
            im: self.im + o.im,
        }
    }
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        C {
            re: self.re - o.re,
            im: self.im - o.im,
        }
    }
    #[inline(always)]
    fn neg(self) -> Self {
        C {
            re: -self.re,
            im: -self.im,
        }
    }
    /// `self + r` for a real `r`.
    #[inline(always)]
    fn add_real(self, r: T) -> Self {
        C {
            re: self.re + r,
            im: self.im,
        }
    }
    #[inline(always)]
    fn norm_sqr(self) -> T {
        self.re * self.re + self.im * self.im
    }
}

/// The entries of `A` and `E` a point (or lanes of points) has, as [`crate::longitudinal::system::block`]
/// builds them before folding: the effective R_x, R_z, R_M ([`FullDerivatives::effective`]), the
/// pitch-rate terms, `1 + R_z,q`, the mass-matrix entries and the climb's sine and cosine.
pub(crate) trait GradientInput<T: Real> {
    /// `(x, z, m, r, e)`: the effective eight (Eq. 1's order), `1 + R_z,q`, `1 - R_z,alphadot`,
    /// `R_M,alphadot` and the [`Extras`] (for R_x,q and the climb).
    fn entries(&self) -> Entries<T>;
}

/// See [`GradientInput`].
#[derive(Clone, Copy)]
pub(crate) struct Entries<T> {
    x: [T; 8],
    rx_q: T,
    z: T,
    m: T,
    r: T,
    sin: T,
    cos: T,
}

impl<T: Real> GradientInput<T> for [T; 8] {
    #[inline(always)]
    fn entries(&self) -> Entries<T> {
        FullInput {
            x: *self,
            e: Extras {
                rx_q: T::splat(0.0),
                rz_q: T::splat(0.0),
                rz_alpha_dot: T::splat(0.0),
                rm_alpha_dot: T::splat(0.0),
                sin: T::splat(0.0),
                cos: T::splat(1.0),
            },
        }
        .entries()
    }
}

impl<T: Real> GradientInput<T> for FullInput<T> {
    #[inline(always)]
    fn entries(&self) -> Entries<T> {
        let e = &self.e;
        Entries {
            x: self.x,
            rx_q: e.rx_q,
            z: crate::exact::structured::plus(T::splat(1.0), e.rz_q),
            m: T::splat(1.0) - e.rz_alpha_dot,
            r: e.rm_alpha_dot,
            sin: e.sin,
            cos: e.cos,
        }
    }
}

/// `adj(lambda E - A)` (row `j`, column `i` at `[j][i]`) and `tr(E adj)`, written out for the structure of
/// `N = lambda E - A` (see the module documentation): rows
/// `(lambda - R_x, -R_x,alpha, -R_x,q, R_g C)`, `(-R_z, m lambda - R_z,alpha, -z, R_g S)`,
/// `(-R_M, -r lambda - R_M,alpha, lambda - R_M,q, 0)`, `(0, 0, -1, lambda)`, expanded on the minors of
/// rows (0, 1) and (2, 3) as the general adjugate.
#[inline(always)]
pub(crate) fn adjugate_of<T: Real>(n: &Entries<T>, l: C<T>) -> ([[C<T>; 4]; 4], C<T>) {
    let [rx, rz, rm, rg, rx_alpha, rz_alpha, rm_alpha, rm_q] = n.x;
    // Row 0 (a), row 1 (b), row 2 (c); row 3 is (0, 0, -1, lambda).
    let a0 = l.add_real(-rx);
    let (a1, a2, a3) = (-rx_alpha, -n.rx_q, rg * n.cos);
    let b0 = -rz;
    let b1 = l.scale(n.m).add_real(-rz_alpha);
    let (b2, b3) = (-n.z, rg * n.sin);
    let c0 = -rm;
    let c1 = l.scale(-n.r).add_real(-rm_alpha);
    let c2 = l.add_real(-rm_q);
    // 2x2 minors of rows (2, 3): columns (0,2), (0,3), (1,2), (1,3), (2,3) ((0,1) is zero).
    let q1 = rm;
    let q2 = l.scale(c0);
    let q3 = c1.neg();
    let q4 = c1.mul(l);
    let q5 = c2.mul(l);
    // 2x2 minors of rows (0, 1): columns (0,1), (0,2), (0,3), (1,2), (1,3), (2,3).
    let s0 = a0.mul(b1).add_real(-(b0 * a1));
    let s1 = a0.scale(b2).add_real(-(b0 * a2));
    let s2 = a0.scale(b3).add_real(-(b0 * a3));
    let s3 = b1.scale(-a2).add_real(a1 * b2);
    let s4 = b1.scale(-a3).add_real(a1 * b3);
    let s5 = a2 * b3 - b2 * a3;
    let adj = [
        [
            b1.mul(q5).sub(q4.scale(b2)).add(q3.scale(b3)),
            q5.scale(-a1).add(q4.scale(a2)).sub(q3.scale(a3)),
            s4.add(l.mul(s3)),
            c2.mul(s4).sub(c1.scale(s5)),
        ],
        [
            q5.scale(-b0).add(q2.scale(b2)).add_real(-(b3 * q1)),
            a0.mul(q5).sub(q2.scale(a2)).add_real(a3 * q1),
            s2.add(l.mul(s1)).neg(),
            C::real(c0 * s5).sub(c2.mul(s2)),
        ],
        [
            q4.scale(b0).sub(b1.mul(q2)),
            q2.scale(a1).sub(a0.mul(q4)),
            l.mul(s0),
            c1.mul(s2).sub(s4.scale(c0)),
        ],
        [
            b1.scale(q1).sub(q3.scale(b0)),
            a0.mul(q3).add_real(-(a1 * q1)),
            s0,
            s3.scale(c0).sub(c1.mul(s1)).add(c2.mul(s0)),
        ],
    ];
    let trace = adj[0][0]
        .add(adj[1][1].scale(n.m))
        .sub(adj[1][2].scale(n.r))
        .add(adj[2][2])
        .add(adj[3][3]);
    (adj, trace)
}

/// The sixteen `d lambda / d p` (order of [`gradient_names`]) at the eigenvalue `l` of the point(s) `x`,
/// with `adj` and `trace` from [`adjugate_of`], and a mask of the lanes where `l` is a simple eigenvalue
/// to working precision (`tr(E adj)` non-zero and finite; elsewhere the values are not meaningful).
#[inline(always)]
pub(crate) fn gradient_lanes<T: Real, I: GradientInput<T>>(
    x: &I,
    l: C<T>,
) -> ([C<T>; GRADIENT_LEN], T::Mask) {
    let n = x.entries();
    let (adj, trace) = adjugate_of(&n, l);
    let t2 = trace.norm_sqr();
    let simple = T::splat(0.0).lt(t2) & t2.finite();
    // w_i v_j / (w^T E v) = adj[j][i] / tr(E adj), by one reciprocal.
    let inv = C {
        re: trace.re / t2,
        im: -trace.im / t2,
    };
    let p = |i: usize, j: usize| adj[j][i].mul(inv);
    let (p03, p13, p11, p21) = (p(0, 3), p(1, 3), p(1, 1), p(2, 1));
    let rg = n.x[3];
    let (rx, rz, rm) = (p(0, 0), p(1, 0), p(2, 0));
    let grad = [
        rx,                                               // rx
        rz,                                               // rz
        rm,                                               // rm
        p03.scale(n.cos).add(p13.scale(n.sin)).neg(), // rg: A[0][3] = -R_g cos, A[1][3] = -R_g sin
        p(0, 1),                                      // rx_alpha
        p11,                                          // rz_alpha
        p21,                                          // rm_alpha
        p(2, 2),                                      // rm_q
        rx,                                           // rx_u (adds to R_x)
        rz,                                           // rz_u
        rm,                                           // rm_u
        p(0, 2),                                      // rx_q
        p(1, 2),                                      // rz_q (A[1][2] = 1 + R_z,q)
        l.mul(p11),                                   // rz_alpha_dot: E[1][1] = 1 - R_z,alphadot
        l.mul(p21),                                   // rm_alpha_dot: E[2][1] = -R_M,alphadot
        p03.scale(n.sin).sub(p13.scale(n.cos)).scale(rg), // climb_angle
    ];
    (grad, simple)
}

/// `d lambda / d p` for the sixteen derivatives (order of [`gradient_names`]), per unit tau, and the
/// eigenvalue's condition number `|w| |v| / |w^T E v|` on the dynamic block (1 for a normal matrix).
/// `None` when `lambda` is not a simple eigenvalue to working precision (`w^T E v` vanishes or is not
/// finite).
pub fn eigenvalue_gradient(
    d: &FullDerivatives,
    lambda: Complex64,
) -> Option<([Complex64; GRADIENT_LEN], f64)> {
    let x = FullInput::of(d);
    let l = C {
        re: lambda.re,
        im: lambda.im,
    };
    let (grad, simple) = gradient_lanes(&x, l);
    if !simple {
        return None;
    }
    // |adj| = |c| |v| |w| (a rank-one matrix), tr(E adj) = c w^T E v.
    let (adj, trace) = adjugate_of(&x.entries(), l);
    let norm = adj
        .iter()
        .flatten()
        .map(|z| z.norm_sqr())
        .sum::<f64>()
        .sqrt();
    Some((
        grad.map(|z| Complex64::new(z.re, z.im)),
        norm / trace.norm_sqr().sqrt(),
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::longitudinal::system::block;
    use crate::Derivatives;
    use nalgebra::Matrix4;

    /// The adjugate of a 4x4 complex matrix, by its 2x2 minors (Laplace expansion on row pairs).
    fn adjugate(m: &[[Complex64; 4]; 4]) -> [[Complex64; 4]; 4] {
        let [a, b, c, d] = m;
        // 2x2 minors of rows (0, 1) and of rows (2, 3), columns (0,1), (0,2), (0,3), (1,2), (1,3), (2,3).
        let s0 = a[0] * b[1] - b[0] * a[1];
        let s1 = a[0] * b[2] - b[0] * a[2];
        let s2 = a[0] * b[3] - b[0] * a[3];
        let s3 = a[1] * b[2] - b[1] * a[2];
        let s4 = a[1] * b[3] - b[1] * a[3];
        let s5 = a[2] * b[3] - b[2] * a[3];
        let c5 = c[2] * d[3] - d[2] * c[3];
        let c4 = c[1] * d[3] - d[1] * c[3];
        let c3 = c[1] * d[2] - d[1] * c[2];
        let c2 = c[0] * d[3] - d[0] * c[3];
        let c1 = c[0] * d[2] - d[0] * c[2];
        let c0 = c[0] * d[1] - d[0] * c[1];
        [
            [
                b[1] * c5 - b[2] * c4 + b[3] * c3,
                -a[1] * c5 + a[2] * c4 - a[3] * c3,
                d[1] * s5 - d[2] * s4 + d[3] * s3,
                -c[1] * s5 + c[2] * s4 - c[3] * s3,
            ],
            [
                -b[0] * c5 + b[2] * c2 - b[3] * c1,
                a[0] * c5 - a[2] * c2 + a[3] * c1,
                -d[0] * s5 + d[2] * s2 - d[3] * s1,
                c[0] * s5 - c[2] * s2 + c[3] * s1,
            ],
            [
                b[0] * c4 - b[1] * c2 + b[3] * c0,
                -a[0] * c4 + a[1] * c2 - a[3] * c0,
                d[0] * s4 - d[1] * s2 + d[3] * s0,
                -c[0] * s4 + c[1] * s2 - c[3] * s0,
            ],
            [
                -b[0] * c3 + b[1] * c1 - b[2] * c0,
                a[0] * c3 - a[1] * c1 + a[2] * c0,
                -d[0] * s3 + d[1] * s1 - d[2] * s0,
                c[0] * s3 - c[1] * s1 + c[2] * s0,
            ],
        ]
    }

    fn generated() -> FullDerivatives {
        FullDerivatives::from_parts(
            Derivatives::PAPER,
            [-2e-4, -3e-4, 1e-5, -1e-4, -4e-3, 6e-3, -2e-3, 0.2],
        )
    }

    /// The adjugate times the matrix is the determinant times the identity.
    #[test]
    fn adjugate_inverts() {
        // Entries from a small generator: a matrix without structure, far from singular.
        let mut seed = 0x2545_f491_4f6c_dd1d_u64;
        let mut next = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        let m: [[Complex64; 4]; 4] =
            std::array::from_fn(|_| std::array::from_fn(|_| Complex64::new(next(), next())));
        let adj = adjugate(&m);
        let a = nalgebra::Matrix4::from_fn(|i, j| m[i][j]);
        let det = a.determinant();
        let adj = nalgebra::Matrix4::from_fn(|i, j| adj[i][j]);
        let prod = adj * a;
        for i in 0..4 {
            for j in 0..4 {
                let prod = prod[(i, j)];
                let want = if i == j {
                    det
                } else {
                    Complex64::new(0.0, 0.0)
                };
                assert!(
                    (prod - want).norm() < 1e-12 * det.norm(),
                    "{i} {j} {prod} {want}"
                );
            }
        }
    }

    /// `A` and `E` of the gradient's entries, as nalgebra matrices (the rows of [`adjugate_of`]).
    fn matrices(d: &FullDerivatives) -> (Matrix4<f64>, Matrix4<f64>) {
        let n = FullInput::of(d).entries();
        let [rx, rz, rm, rg, rx_alpha, rz_alpha, rm_alpha, rm_q] = n.x;
        let a = Matrix4::new(
            rx,
            rx_alpha,
            n.rx_q,
            -rg * n.cos,
            rz,
            rz_alpha,
            n.z,
            -rg * n.sin,
            rm,
            rm_alpha,
            rm_q,
            0.0,
            0.0,
            0.0,
            1.0,
            0.0,
        );
        let mut e = Matrix4::identity();
        e[(1, 1)] = n.m;
        e[(2, 1)] = -n.r;
        (a, e)
    }

    /// The gradient's entries of `A` and `E` are the solver's matrix: `E B = A` with `B` the folded block
    /// the exact solution is the eigenvalue of, so the gradient cannot drift from the model.
    #[test]
    fn entries_are_the_models_matrix() {
        let d = generated();
        let (a, e) = matrices(&d);
        assert_eq!(e[(1, 1)], 1.0 - d.rz_alpha_dot);
        assert_eq!(e[(2, 1)], -d.rm_alpha_dot);
        let diff = (e * block(&d) - a).abs().max();
        // Rounding of the division by 1 - R_z,alphadot and its multiplication back (entries up to 1).
        assert!(diff < 1e-15, "{diff}");
    }

    /// The adjugate written out for the structure of `lambda E - A` is the general adjugate of that
    /// matrix (assembled independently by nalgebra from `A` and `E`), at the exact roots and off them, and
    /// its trace is `tr(E adj)`.
    #[test]
    fn structured_adjugate_is_the_general_one() {
        let d = generated();
        let (a, e) = matrices(&d);
        let roots = crate::longitudinal::exact::roots(&d).unwrap();
        let mut lambdas = vec![Complex64::new(0.3, -0.7), Complex64::new(-1e-3, 2e-2)];
        for r in [roots.phugoid, roots.short_period] {
            if let crate::Roots::Oscillatory(l) = r {
                lambdas.push(l.0);
            }
        }
        for l in lambdas {
            let nm: Matrix4<Complex64> =
                e.map(|x| Complex64::new(x, 0.0)) * l - a.map(|x| Complex64::new(x, 0.0));
            let rows: [[Complex64; 4]; 4] =
                std::array::from_fn(|i| std::array::from_fn(|j| nm[(i, j)]));
            let want = adjugate(&rows);
            let (got, trace) = adjugate_of(&FullInput::of(&d).entries(), C { re: l.re, im: l.im });
            let scale = want.iter().flatten().map(|z| z.norm()).fold(0.0, f64::max);
            for i in 0..4 {
                for j in 0..4 {
                    let g = Complex64::new(got[i][j].re, got[i][j].im);
                    assert!(
                        (g - want[i][j]).norm() <= 1e-14 * scale,
                        "{l} [{i}][{j}] {g} {}",
                        want[i][j]
                    );
                }
            }
            let ea = e.map(|x| Complex64::new(x, 0.0)) * Matrix4::from_fn(|i, j| want[i][j]);
            let t = Complex64::new(trace.re, trace.im);
            assert!(
                (t - ea.trace()).norm() <= 1e-14 * scale,
                "{t} {}",
                ea.trace()
            );
        }
    }
}
