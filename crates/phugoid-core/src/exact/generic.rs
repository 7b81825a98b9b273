//! The generic exact solution of Eq. (1): all six eigenvalues, the phugoid and short-period pairs, their
//! eigenvectors.
//!
//! This is the generic path: nalgebra's real Schur decomposition of the balanced 6x6 matrix for the
//! eigenvalues and the null space of `A - lambda I` (complex SVD) for each eigenvector. It makes no use of the structure of
//! Eq. (1) and is the reference every faster or approximate solver is checked against.
//!
//! Identification does not rely on the order the solver returns. Eq. (1) has two rigid-body roots at zero
//! exactly (Δξ and Δζ feed nothing back); the two eigenvalues closest to zero are taken to be those. The
//! remaining four form two pairs, and the phugoid is the pair with the lower undamped natural frequency
//! `sqrt(|lambda_1 lambda_2|)`:
//! - two complex pairs: each is a conjugate pair;
//! - one complex pair and two real roots: the real roots form the other pair;
//! - four real roots: the two of smallest magnitude form the phugoid.

use super::dispatch::{Answer, Eigenvalues, Need, Tier};
use super::ExactSolution;
use crate::error::{Error, InputError};
use crate::mode::{norms, ModeSolution, Roots};
use crate::system::{normalize, system_matrix, Eigenvector};
use crate::Derivatives;
use nalgebra::{Matrix6, SMatrix, Schur};
use num_complex::Complex64;

/// Maximum QR sweeps of the Schur decomposition; far above what a 6x6 needs, a bound for pathological input.
const MAX_SCHUR_ITERATIONS: usize = 10_000;

/// The six eigenvalues of Eq. (1), unordered, by nalgebra's real Schur decomposition of the balanced
/// matrix (see [`balance`]).
pub fn eigenvalues(d: &Derivatives) -> Result<[Complex64; 6], Error> {
    schur_eigenvalues(&system_matrix(d), "the Schur decomposition of Eq. (1)")
}

/// The six eigenvalues of a 6x6 matrix `a` (Eq. 1's, or the full model's), unordered, by nalgebra's real
/// Schur decomposition of the balanced matrix (see [`balance`]).
pub fn eigenvalues_of(a: &Matrix6<f64>) -> Result<[Complex64; 6], Error> {
    schur_eigenvalues(a, "the Schur decomposition of the system matrix")
}

/// [`eigenvalues_of`], `what` naming the decomposition in the error.
fn schur_eigenvalues(a: &Matrix6<f64>, what: &'static str) -> Result<[Complex64; 6], Error> {
    let mut a = *a;
    balance(&mut a);
    let schur = Schur::try_new(a, f64::EPSILON, MAX_SCHUR_ITERATIONS)
        .ok_or(Error::NoConvergence { what })?;
    let ev = schur.complex_eigenvalues();
    Ok([ev[0], ev[1], ev[2], ev[3], ev[4], ev[5]])
}

/// Sweeps of [`balance`] at most (it converges in a few; the bound only guarantees termination).
const MAX_BALANCE_SWEEPS: usize = 64;

/// Balance `a` (the 6x6 of Eq. 1, or its 4x4 block) in place by a diagonal similarity `D^-1 A D` (Parlett
/// and Reinsch, as LAPACK's `dgebal` scaling step), `D` made of powers of two so that the scaling is exact
/// and the eigenvalues are unchanged.
///
/// Why: the Schur decomposition's backward error is about `eps |A|`, and in Eq. (1) `|A|` is set by the unit
/// entries of the kinematic rows (order 1) while the phugoid eigenvalue is of order 1e-3 or less. Without
/// balancing that leaves relative errors up to about 1e-10 in the phugoid (checked against 60-digit
/// eigenvalues in `tests/structured_reference.rs`); balanced, the rows and columns have comparable norms and
/// the error is near rounding.
pub fn balance<const N: usize>(a: &mut SMatrix<f64, N, N>) {
    const RADIX: f64 = 2.0;
    for _ in 0..MAX_BALANCE_SWEEPS {
        let mut converged = true;
        for i in 0..N {
            let (mut c, mut r) = (0.0, 0.0);
            for j in (0..N).filter(|&j| j != i) {
                c += a[(j, i)].abs();
                r += a[(i, j)].abs();
            }
            // A zero row or column (the rigid-body states) is left alone.
            if c == 0.0 || r == 0.0 {
                continue;
            }
            let total = c + r;
            let mut f = 1.0;
            while c < r / RADIX {
                f *= RADIX;
                c *= RADIX * RADIX;
            }
            while c > r * RADIX {
                f /= RADIX;
                c /= RADIX * RADIX;
            }
            if (c + r) / f < 0.95 * total {
                converged = false;
                for j in 0..N {
                    a[(i, j)] /= f;
                    a[(j, i)] *= f;
                }
            }
        }
        if converged {
            break;
        }
    }
}

/// The rigid-body pair removed and the four dynamic roots paired: `(phugoid, short_period)`.
pub fn identify_modes(eigenvalues: &[Complex64; 6]) -> (Roots, Roots) {
    let ev = sorted_by_norm(eigenvalues);
    identify_pairs([ev[2], ev[3], ev[4], ev[5]])
}

/// The six eigenvalues in increasing magnitude, equal magnitudes in their given order: the order of a
/// stable sort by `norm()` (each magnitude computed once, not once per comparison).
pub(crate) fn sorted_by_norm(eigenvalues: &[Complex64; 6]) -> [Complex64; 6] {
    sorted_with_norms(eigenvalues).0
}

/// [`sorted_by_norm`] with each eigenvalue's `norm()` in the same order, for callers that need the
/// magnitudes too (computed once).
pub(crate) fn sorted_with_norms(eigenvalues: &[Complex64; 6]) -> ([Complex64; 6], [f64; 6]) {
    let norms = norms(eigenvalues);
    let mut order = [0, 1, 2, 3, 4, 5];
    order.sort_by(|&a, &b| norms[a].total_cmp(&norms[b]));
    (order.map(|k| eigenvalues[k]), order.map(|k| norms[k]))
}

/// The four dynamic roots (those of the quartic of the 4x4 block) paired and identified as
/// [`identify_modes`] does: `(phugoid, short_period)`.
pub fn identify_pairs(dynamic: [Complex64; 4]) -> (Roots, Roots) {
    let (first, second) = pair_roots(dynamic);
    if first.undamped_frequency() <= second.undamped_frequency() {
        (first, second)
    } else {
        (second, first)
    }
}

/// Split four roots of a real quartic into two pairs (see the module documentation). No allocation: the
/// batch's second tier calls it per point.
fn pair_roots(r: [Complex64; 4]) -> (Roots, Roots) {
    let zero = Complex64::new(0.0, 0.0);
    let (mut upper, mut lower, mut real) = ([zero; 4], [zero; 4], [0.0f64; 4]);
    let (mut nu, mut nl, mut nr) = (0, 0, 0);
    for z in r {
        if z.im > 0.0 {
            upper[nu] = z;
            nu += 1;
        } else if z.im < 0.0 {
            lower[nl] = z;
            nl += 1;
        } else if z.im == 0.0 {
            real[nr] = z.re;
            nr += 1;
        }
    }
    let real = &mut real[..nr];
    real.sort_by(|a, b| a.abs().total_cmp(&b.abs()));
    let lower = &lower[..nl];
    let nearest_conjugate = |u: Complex64| {
        lower
            .iter()
            .copied()
            .min_by(|a, b| (u - a.conj()).norm().total_cmp(&(u - b.conj()).norm()))
            .unwrap_or(u.conj())
    };
    match (nu, nr) {
        (2, 0) => (
            Roots::from_pair(upper[0], nearest_conjugate(upper[0])),
            Roots::from_pair(upper[1], nearest_conjugate(upper[1])),
        ),
        (1, 2) => (
            Roots::from_pair(upper[0], nearest_conjugate(upper[0])),
            Roots::from_pair(real[0].into(), real[1].into()),
        ),
        _ => {
            // Four real roots (or, defensively, any other split): pair by magnitude.
            let mut all = r;
            all.sort_by(|a, b| a.norm().total_cmp(&b.norm()));
            (
                Roots::from_pair(all[0], all[1]),
                Roots::from_pair(all[2], all[3]),
            )
        }
    }
}

/// The eigenvector of `a` for `lambda`: the right singular vector of `A - lambda I` with the smallest
/// singular value, normalized as the paper prints (unit 2-norm, Δζ real and positive).
pub fn null_vector(a: &Matrix6<f64>, lambda: Complex64) -> Option<Eigenvector> {
    let shifted = a.map(|x| Complex64::new(x, 0.0)) - Matrix6::<Complex64>::identity() * lambda;
    let svd = shifted.try_svd(false, true, f64::EPSILON, MAX_SCHUR_ITERATIONS)?;
    let v_t = svd.v_t?;
    let k = svd.singular_values.imin();
    let v: Eigenvector = v_t.row(k).transpose().map(|z| z.conj());
    normalize(&v)
}

/// The exact solution of Eq. (1) by the generic path (the reference, and the last tier of
/// [`super::solve`]).
pub fn solve(d: &Derivatives) -> Result<ExactSolution, Error> {
    answer(d, Need::ALL).map(|a| a.into_solution(Tier::Generic))
}

/// The generic solution of a 6x6 matrix with two rigid-body columns (the positions) and a 4x4 dynamic
/// block, as [`solve`] gives it for Eq. (1)'s: the eigenvalues by [`eigenvalues_of`], the modes by
/// [`identify_modes`], both modes' null vectors, the rigid pair first.
///
/// Errors: the Schur decomposition not converging; a mode's eigenvalues not finite (an input error).
pub fn solve_matrix(a: &Matrix6<f64>) -> Result<ExactSolution, Error> {
    matrix_answer(a, eigenvalues_of(a)?, Need::ALL).map(|a| a.into_solution(Tier::Generic))
}

/// The generic tier's answer with the eigenvectors `need` asks for: the eigenvalues as the Schur
/// decomposition gives them, the modes by [`identify_modes`], a null vector per needed mode.
///
/// Errors: invalid input; the Schur decomposition not converging; a mode's eigenvalues not finite
/// (derivatives too large: an input error).
pub(crate) fn answer(d: &Derivatives, need: Need) -> Result<Answer, Error> {
    d.validate()?;
    let ev = eigenvalues(d)?;
    matrix_answer(&system_matrix(d), ev, need)
}

/// [`answer`] for the matrix `a` whose eigenvalues `ev` are.
pub(crate) fn matrix_answer(
    a: &Matrix6<f64>,
    ev: [Complex64; 6],
    need: Need,
) -> Result<Answer, Error> {
    let (phugoid, short_period) = identify_modes(&ev);
    for (roots, name) in [(phugoid, "phugoid"), (short_period, "short period")] {
        if !roots.is_finite() {
            return Err(InputError::new(
                format!("derivatives ({name} eigenvalue)"),
                roots.dominant().re,
                "derivatives small enough for finite eigenvalues",
            )
            .into());
        }
    }
    let mode = |k: usize, roots: Roots| ModeSolution {
        roots,
        eigenvector: if need.vector(k, &roots) {
            null_vector(a, roots.dominant())
        } else {
            None
        },
    };
    Ok(Answer {
        eigenvalues: Eigenvalues::Schur(ev),
        phugoid: mode(0, phugoid),
        short_period: mode(1, short_period),
    })
}
