//! [`track::follow`] against a direct transcription of its rule (every magnitude computed, every split
//! and ordering compared), bit for bit: the pass skips magnitudes only where they cannot change the choice.

use super::track::follow;
use crate::exact;
use crate::mode::Roots;
use num_complex::Complex64;

/// The rule as the module documentation states it, with no magnitude skipped.
fn follow_reference(history: &[Roots], ev: &[Complex64; 6]) -> (Roots, Roots) {
    let Some(last) = history.last() else {
        return exact::identify_modes(ev);
    };
    let l = last.both();
    let prediction = match history.len() {
        n if n >= 2 && history[n - 2].is_oscillatory() == last.is_oscillatory() => {
            let p = history[n - 2].both();
            [2.0 * l[0] - p[0], 2.0 * l[1] - p[1]]
        }
        _ => l,
    };
    let mut sorted = *ev;
    sorted.sort_by(|a, b| a.norm().total_cmp(&b.norm()));
    let r = [sorted[2], sorted[3], sorted[4], sorted[5]];
    let tol = 1e-9 * r.iter().map(|z| z.norm()).fold(0.0, f64::max);
    let admissible = |a: Complex64, b: Complex64| {
        let conjugate = (a - b.conj()).norm() <= tol && (a.im.abs() > tol || b.im.abs() > tol);
        conjugate || (a.im.abs() <= tol && b.im.abs() <= tol)
    };
    let distance = |p: [Complex64; 2]| {
        let direct = (p[0] - prediction[0]).norm() + (p[1] - prediction[1]).norm();
        let swapped = (p[0] - prediction[1]).norm() + (p[1] - prediction[0]).norm();
        direct.min(swapped)
    };
    let as_roots = |p: [Complex64; 2]| {
        let t = 1e-9 * p[0].norm().max(p[1].norm());
        if p[0].im.abs() <= t && p[1].im.abs() <= t {
            Roots::from_pair(Complex64::new(p[0].re, 0.0), Complex64::new(p[1].re, 0.0))
        } else {
            Roots::from_pair(p[0], p[1])
        }
    };
    let mut best: Option<(f64, [Complex64; 2], [Complex64; 2])> = None;
    for s in [[0, 1, 2, 3], [0, 2, 1, 3], [0, 3, 1, 2]] {
        let a = [r[s[0]], r[s[1]]];
        let b = [r[s[2]], r[s[3]]];
        if !(admissible(a[0], a[1]) && admissible(b[0], b[1])) {
            continue;
        }
        for (p, q) in [(a, b), (b, a)] {
            let d = distance(p);
            if best.as_ref().is_none_or(|(bd, _, _)| d < *bd) {
                best = Some((d, p, q));
            }
        }
    }
    match best {
        Some((_, p, q)) => (as_roots(p), as_roots(q)),
        None => exact::identify_modes(ev),
    }
}

/// A small deterministic generator (xorshift64*), uniform in [0, 1).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
}

/// A pair of roots: complex conjugates (with a rounding-sized mismatch sometimes), a real pair, or a
/// double root.
fn pair(rng: &mut Rng, scale: f64) -> [Complex64; 2] {
    let re = rng.range(-1.0, 1.0) * scale;
    match (rng.next() * 4.0) as u32 {
        0 => [
            Complex64::new(re, 0.0),
            Complex64::new(rng.range(-1.0, 1.0) * scale, 0.0),
        ],
        1 => [Complex64::new(re, 0.0), Complex64::new(re, 0.0)],
        2 => {
            let im = rng.range(0.0, 1.0) * scale;
            let e = 1e-13 * scale;
            [Complex64::new(re, im), Complex64::new(re + e, -im + e)]
        }
        _ => {
            let im = rng.range(0.0, 1.0) * scale;
            [Complex64::new(re, im), Complex64::new(re, -im)]
        }
    }
}

fn same(a: &(Roots, Roots), b: &(Roots, Roots)) -> bool {
    format!("{a:?}") == format!("{b:?}")
}

#[test]
fn follow_chooses_as_the_full_rule_on_random_and_tied_spectra() {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let mut checked = 0;
    for case in 0..20_000 {
        // Rigid-body pair near zero, then two mode pairs whose scales are apart, close, or equal.
        let small = [
            Complex64::new(rng.range(-1.0, 1.0) * 1e-8, 0.0),
            Complex64::new(rng.range(-1.0, 1.0) * 1e-8, 0.0),
        ];
        let s1 = rng.range(0.01, 1.0);
        let s2 = match case % 3 {
            0 => s1 * rng.range(2.0, 100.0),
            1 => s1 * rng.range(0.9, 1.1),
            _ => s1,
        };
        let p = pair(&mut rng, s1);
        let q = if case % 7 == 0 {
            // Equal pairs: every candidate ties.
            p
        } else {
            pair(&mut rng, s2)
        };
        let ev = [small[0], q[0], p[1], small[1], p[0], q[1]];
        // Histories: one point, two of the same kind, two of different kinds; the previous pair near
        // either mode, or exactly between them (equal distances).
        let near = |rng: &mut Rng, z: [Complex64; 2]| {
            let e = rng.range(-1.0, 1.0) * 1e-3;
            Roots::from_pair(z[0] * (1.0 + e), z[1] * (1.0 + e))
        };
        let mid = Roots::from_pair(0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1]));
        let histories = [
            vec![near(&mut rng, p)],
            vec![near(&mut rng, q)],
            vec![mid],
            vec![near(&mut rng, p), near(&mut rng, p)],
            vec![near(&mut rng, q), mid],
            vec![Roots::Real([-0.1 * s1, 0.2 * s1]), near(&mut rng, p)],
        ];
        for h in &histories {
            let got = follow(h, &ev);
            let want = follow_reference(h, &ev);
            assert!(
                same(&got, &want),
                "case {case}: {ev:?} after {h:?}: {got:?} != {want:?}"
            );
            checked += 1;
        }
    }
    assert_eq!(checked, 120_000);
}
