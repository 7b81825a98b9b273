//! Every instruction set the processor has, forced in turn, gives the bits of the portable baseline: the
//! kernel pass, the vector pass (eight explicit AVX-512 lanes or four portable ones), the later tiers and
//! the oscillatory roots, for both modes, either store kind, either real-pair rule.

use super::*;
use crate::simd::{self, Isa};
use crate::status::Status;
use num_complex::Complex64;

/// The eight columns (Eq. (1)'s derivatives, in the order of `Derivatives::NAMES`) of `points`.
fn columns_of(points: &[[f64; 8]]) -> Vec<Vec<f64>> {
    (0..8)
        .map(|j| points.iter().map(|p| p[j]).collect())
        .collect()
}

/// Airplanes about the paper's (every derivative scaled in [1/2, 2], R_M in +-1e-4), deterministic, and
/// a few the kernel declines or that are invalid.
fn airplanes(n: usize) -> Vec<[f64; 8]> {
    let paper = [
        -0.00071, -0.00556, 0.0, 0.00278, 0.00030, -0.03151, -0.00220, -0.03212,
    ];
    let mut state = 0x9E37_79B9_7F4A_7C15u64;
    let mut uniform = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut points: Vec<[f64; 8]> = (0..n)
        .map(|_| {
            std::array::from_fn(|j| match j {
                2 => 2e-4 * uniform() - 1e-4,
                _ => paper[j] * 2f64.powf(2.0 * uniform() - 1.0),
            })
        })
        .collect();
    // Invalid (R_g = 0, a NaN), a quartic that overflows, R_z = R_M = 0 (the vector formula cancels at a
    // short-period root), a statically unstable airplane (later kernel stages).
    let special = [(3, 0.0), (6, f64::NAN), (5, 1e300), (1, 0.0), (6, 0.004)];
    for (k, (j, x)) in special.into_iter().enumerate() {
        let i = 7 + 97 * k;
        points[i][j] = x;
        if j == 1 {
            points[i][2] = 0.0;
        }
        if j == 5 {
            points[i][7] = 1e300;
        }
    }
    points
}

/// Everything an exact batch of `cols` writes, as bits, with `how` and phugoid-only or both modes.
fn run(cols: &DerivativeColumns, stores: VectorStores, real_pairs: bool, both: bool) -> Vec<u64> {
    let n = cols.len();
    let mut buffers = [(); 2].map(|_| {
        (
            vec![0.0; n],
            vec![0.0; n],
            vec![0u8; n],
            vec![Complex64::default(); 6 * n],
        )
    });
    let [(pr, pi, ps, pv), (sr, si, ss, sv)] = &mut buffers;
    let phugoid = ModeOutput {
        re: pr,
        im: pi,
        status: ps,
        vector: Some(pv),
    };
    let short_period = both.then(|| ModeOutput {
        re: sr,
        im: si,
        status: ss,
        vector: Some(sv),
    });
    let options = BatchOptions {
        vector_stores: stores,
        vectors_of_real_pairs: real_pairs,
        ..BatchOptions::single_thread()
    };
    let stats = exact_modes(cols, phugoid, short_period, &options).unwrap();
    let mut bits = vec![stats.polished as u64, stats.fallbacks as u64];
    for (re, im, status, vector) in &buffers {
        let mut roots = vec![Complex64::default(); n];
        oscillatory_roots(re, im, status, &mut roots, stores).unwrap();
        bits.extend(re.iter().chain(im).map(|x| x.to_bits()));
        bits.extend(status.iter().map(|&s| u64::from(s)));
        bits.extend(
            vector
                .iter()
                .chain(&roots)
                .flat_map(|z| [z.re.to_bits(), z.im.to_bits()]),
        );
    }
    bits
}

/// Every instruction set writes the baseline's bits for `cols` (each vector store, real pairs or not,
/// phugoid alone or both modes); returns the number of comparisons made.
fn assert_instruction_sets_agree(cols: &DerivativeColumns, what: &str) -> usize {
    let isas: Vec<Isa> = [Isa::Avx2, Isa::Avx512]
        .into_iter()
        .filter(|isa| isa.available())
        .collect();
    let mut compared = 0;
    for stores in [VectorStores::Cached, VectorStores::Streaming] {
        for real_pairs in [false, true] {
            for both in [false, true] {
                let baseline = simd::forced(Isa::Baseline, || run(cols, stores, real_pairs, both));
                for &isa in &isas {
                    let other = simd::forced(isa, || run(cols, stores, real_pairs, both));
                    assert_eq!(baseline.len(), other.len());
                    if let Some(k) = (0..baseline.len()).find(|&k| baseline[k] != other[k]) {
                        panic!("{what}: {isa:?} differs from the baseline at word {k} ({stores:?}, real pairs {real_pairs}, both {both})");
                    }
                    compared += 1;
                }
            }
        }
    }
    compared
}

/// The full model's eight extra columns (in the order of `FullDerivatives::EXTRA_NAMES`) for `points`:
/// each term a deterministic fraction of the point's own derivatives, every fifth point's pitch-rate and
/// alpha-dot terms zero (lane groups mix the reduction with the full terms), climbs over +-1.3 rad (beyond
/// pi/4 the library's sine and cosine, lane by lane), one extra term NaN (invalid).
fn full_extras(points: &[[f64; 8]]) -> Vec<Vec<f64>> {
    let mut extras: Vec<Vec<f64>> = (0..8).map(|_| Vec::with_capacity(points.len())).collect();
    for (i, p) in points.iter().enumerate() {
        let t = ((i * 7919) % 1000) as f64 / 1000.0 - 0.5;
        let structural = if i % 5 == 0 { 0.0 } else { 1.0 };
        let e = [
            0.2 * t * p[0],
            -0.1 * t * p[1],
            0.3 * t * p[2],
            structural * 0.01 * t * p[4],
            structural * (0.1 + 0.2 * t) * p[5],
            structural * 0.2 * t * p[5],
            structural * (0.3 + 0.2 * t) * p[7],
            if i % 7 == 0 { 0.0 } else { 2.6 * t },
        ];
        for (c, x) in extras.iter_mut().zip(e) {
            c.push(x);
        }
    }
    extras[6][11] = f64::NAN;
    extras
}

#[test]
fn every_instruction_set_gives_the_baseline_bits() {
    let n = 1_003;
    let points = airplanes(n);
    let columns = columns_of(&points);
    let cols = DerivativeColumns::new(std::array::from_fn(|j| &columns[j][..])).unwrap();
    let mut compared = assert_instruction_sets_agree(&cols, "Eq. (1)");
    let extras = full_extras(&points);
    let full = cols
        .with_extras(std::array::from_fn(|j| Some(&extras[j][..])))
        .unwrap();
    compared += assert_instruction_sets_agree(&full, "full model");
    // The set has real pairs, oscillatory pairs and invalid points; the later tiers are exercised.
    for cols in [&cols, &full] {
        let baseline = simd::forced(Isa::Baseline, || {
            run(cols, VectorStores::Cached, true, true)
        });
        let status = &baseline[2 + 2 * n..2 + 3 * n];
        for code in [Status::Oscillatory, Status::Real, Status::InvalidInput] {
            assert!(status.contains(&u64::from(code.code())), "{code:?}");
        }
        assert!(
            baseline[0] + baseline[1] > 0,
            "no point left the kernel tier"
        );
    }
    // On an x86-64 processor of today both SIMD paths are compared; elsewhere at least the baseline ran.
    if cfg!(target_arch = "x86_64") && Isa::Avx512.available() {
        assert_eq!(compared, 32);
    }
}

/// The exact sensitivities (both modes, the gradient over lane groups and the points it leaves to the
/// scalar rule) give the baseline's bits under every instruction set.
#[test]
fn every_instruction_set_gives_the_baseline_sensitivity_bits() {
    use crate::sensitivity::GRADIENT_LEN;
    let n = 1_003;
    let points = airplanes(n);
    let columns = columns_of(&points);
    let cols = DerivativeColumns::new(std::array::from_fn(|j| &columns[j][..])).unwrap();
    let run = || -> Vec<u64> {
        let mut bufs = [(); 2].map(|_| {
            (
                vec![0.0; n],
                vec![0.0; n],
                vec![0u8; n],
                vec![Complex64::default(); GRADIENT_LEN * n],
            )
        });
        let [(pr, pi, ps, pg), (sr, si, ss, sg)] = &mut bufs;
        exact_sensitivities(
            &cols,
            SensitivityOutput {
                mode: ModeOutput {
                    re: pr,
                    im: pi,
                    status: ps,
                    vector: None,
                },
                gradient: Some(pg),
            },
            Some(SensitivityOutput {
                mode: ModeOutput {
                    re: sr,
                    im: si,
                    status: ss,
                    vector: None,
                },
                gradient: Some(sg),
            }),
            &BatchOptions::default(),
        )
        .unwrap();
        let mut bits = Vec::new();
        for (re, im, st, g) in &bufs {
            bits.extend(re.iter().chain(im).map(|x| x.to_bits()));
            bits.extend(st.iter().map(|&s| u64::from(s)));
            bits.extend(g.iter().flat_map(|z| [z.re.to_bits(), z.im.to_bits()]));
        }
        bits
    };
    let baseline = simd::forced(Isa::Baseline, run);
    // Finite gradients at most points, NaN at the invalid ones.
    let g0 = &baseline[3 * n..3 * n + 2 * GRADIENT_LEN * n];
    assert!(
        g0.iter()
            .filter(|&&b| f64::from_bits(b).is_finite())
            .count()
            > GRADIENT_LEN * n
    );
    for isa in [Isa::Avx2, Isa::Avx512] {
        if isa.available() {
            let other = simd::forced(isa, run);
            if let Some(k) = (0..baseline.len()).find(|&k| baseline[k] != other[k]) {
                panic!("{isa:?} differs from the baseline at word {k}");
            }
        }
    }
}

/// Points where the approximations' conditions are at their edges, in the order of `Derivatives::NAMES`
/// (`rx, rz, rm, rg, rx_alpha, rz_alpha, rm_alpha, rm_q`), each a variation of the paper's airplane.
fn approximation_edges() -> Vec<[f64; 8]> {
    let paper = [
        -0.00071, -0.00556, 0.0, 0.00278, 0.00030, -0.03151, -0.00220, -0.03212,
    ];
    let with = |changes: &[(usize, f64)]| {
        let mut p = paper;
        for &(j, x) in changes {
            p[j] = x;
        }
        p
    };
    vec![
        // Eq. (6)'s R_M,alpha = 0 (either zero); Eqs. (35)-(37)'s denominator zero exactly.
        with(&[(6, 0.0)]),
        with(&[(6, -0.0)]),
        with(&[(5, -0.5), (7, -0.25), (6, 0.125)]),
        // Eq. (34)'s R_z = 0 (either zero).
        with(&[(1, 0.0)]),
        with(&[(1, -0.0)]),
        // Signed zeros where a root's real part is a product with them.
        with(&[(0, -0.0), (4, -0.0), (2, -0.0)]),
        with(&[(0, 0.0), (4, 0.0), (7, -0.0)]),
        // Statically unstable (negative R_s: positive discriminants), strongly damped (real roots).
        with(&[(6, 0.004)]),
        with(&[(0, -0.2), (6, 0.001)]),
        with(&[(7, -40.0), (4, 0.3)]),
        // Invalid: R_g zero, negative, NaN, infinite; a NaN and an infinity elsewhere.
        with(&[(3, 0.0)]),
        with(&[(3, -0.00278)]),
        with(&[(3, f64::NAN)]),
        with(&[(3, f64::INFINITY)]),
        with(&[(0, f64::NAN)]),
        with(&[(2, f64::NEG_INFINITY)]),
        // Valid inputs whose roots overflow (not applicable: non-finite result), and the largest R_g.
        with(&[(3, 1e300), (0, 1e300)]),
        with(&[(3, f64::MAX)]),
        with(&[(1, 1e-320), (0, 1e300)]),
        with(&[(5, 1e300), (7, 1e300)]),
        // Subnormal inputs.
        with(&[(3, 5e-324), (1, -5e-324)]),
        // Large R_x: with an equal speed part the effective R_x overflows (valid input, see below).
        with(&[(0, 1e308)]),
    ]
}

/// Every approximation's roots-only batch (the lane path, chunks that leave remainders, every
/// instruction set) against the scalar `estimate_roots` of each point's `Model`, bit for bit, with the
/// status `Model::validate` decides: Eq. (1)'s columns and the full model's, with and without C_D/C_L.
#[test]
fn approximation_lanes_are_the_scalar_estimates_bit_for_bit() {
    use crate::approx::{estimate_roots, Method};
    use crate::Model;
    let mut points = airplanes(1_003);
    let edges = approximation_edges();
    // Each edge point twice: in a lane group and, at the end, in the remainder run one by one.
    for (k, e) in edges.iter().enumerate() {
        points[3 + 41 * k] = *e;
    }
    points.extend(&edges);
    let n = points.len();
    let columns = columns_of(&points);
    let cols = DerivativeColumns::new(std::array::from_fn(|j| &columns[j][..])).unwrap();
    let mut extras = full_extras(&points);
    // The full model's edges: a singular mass matrix, a climb angle not finite, a speed part that makes
    // the effective R_x overflow (valid: decided by the scalar rule), R_M,u alone.
    let last = n - 1;
    extras[5][last - 1] = 1.0;
    extras[7][last - 2] = f64::NAN;
    extras[0][last] = 1e308;
    extras[0][3 + 41 * (edges.len() - 1)] = 1e308;
    extras[2][last - 3] = 0.001;
    for (j, column) in extras.iter_mut().enumerate() {
        if j != 2 {
            column[last - 3] = 0.0;
        }
    }
    let full = cols
        .with_extras(std::array::from_fn(|j| Some(&extras[j][..])))
        .unwrap();
    // C_D/C_L: mostly ordinary, some zero (either sign), above sqrt(2) (Eq. 11's real roots), not finite.
    let ratio: Vec<f64> = (0..n)
        .map(|i| match i % 53 {
            0 => 0.0,
            1 => -0.0,
            2 => 1.5,
            3 => f64::NAN,
            4 => f64::INFINITY,
            _ => 0.02 + 0.1 * ((i * 37) % 100) as f64 / 100.0,
        })
        .collect();
    let isas: Vec<Isa> = [Isa::Baseline, Isa::Avx2, Isa::Avx512]
        .into_iter()
        .filter(|isa| isa.available())
        .collect();
    let mut seen = [0usize; 5];
    let mut compared = 0;
    for (what, c) in [("Eq. (1)", &cols), ("full model", &full)] {
        for cd in [Some(&ratio[..]), None] {
            for method in Method::APPROXIMATIONS {
                let expected: Vec<(u64, u64, u8)> = (0..n)
                    .map(|i| {
                        let d = c.get_full(i);
                        let model = Model {
                            derivatives: d.base,
                            extras: d.extras(),
                            cd_over_cl: cd.map(|r| r[i]),
                            scales: None,
                        };
                        let nan = f64::NAN.to_bits();
                        if model.validate().is_err() {
                            return (nan, nan, Status::InvalidInput.code());
                        }
                        match estimate_roots(method, &model) {
                            Ok(r) => {
                                let z = r.dominant();
                                (z.re.to_bits(), z.im.to_bits(), Status::of_roots(&r).code())
                            }
                            Err(_) => (nan, nan, Status::NotApplicable.code()),
                        }
                    })
                    .collect();
                for &isa in &isas {
                    let (mut re, mut im, mut st) = (vec![0.0; n], vec![0.0; n], vec![0u8; n]);
                    let out = ModeOutput {
                        re: &mut re,
                        im: &mut im,
                        status: &mut st,
                        vector: None,
                    };
                    let options = BatchOptions {
                        chunk_size: 101,
                        ..BatchOptions::single_thread()
                    };
                    simd::forced(isa, || approx_phugoid(method, c, cd, out, &options)).unwrap();
                    for i in 0..n {
                        let got = (re[i].to_bits(), im[i].to_bits(), st[i]);
                        assert_eq!(
                            got,
                            expected[i],
                            "{what}, {method}, C_D/C_L {}, {isa:?}, point {i} ({:?})",
                            cd.is_some(),
                            c.get_full(i)
                        );
                        seen[usize::from(st[i])] += 1;
                    }
                    compared += 1;
                }
            }
        }
    }
    assert_eq!(compared, 4 * Method::APPROXIMATIONS.len() * isas.len());
    // Every status but the solver's arises.
    assert!(seen[..4].iter().all(|&k| k > 0), "{seen:?}");
    if cfg!(target_arch = "x86_64") {
        assert!(isas.contains(&Isa::Avx2));
    }
}

/// The oscillatory roots under every instruction set are the rule applied point by point (and so the
/// baseline's bits): `[re, im]` exactly where the status byte is `Status::Oscillatory`'s code, the bits of
/// `f64::NAN` elsewhere, for every byte a status can hold and values with special bits (signed zeros,
/// infinities, NaNs with payloads and signs), lengths around the block and beyond, cached and streamed, at
/// every 8-byte offset of the output against a cache line; nothing outside the output is written.
#[test]
fn oscillatory_roots_of_every_instruction_set_are_the_rule_bit_for_bit() {
    let specials = [
        0.0,
        -0.0,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::from_bits(0x7ff0_0000_0000_0001),
        f64::from_bits(0xfff8_0000_0000_0abc),
        f64::MIN_POSITIVE / 2.0,
        -1.25,
    ];
    let isas: Vec<Isa> = [Isa::Baseline, Isa::Avx2, Isa::Avx512]
        .into_iter()
        .filter(|isa| isa.available())
        .collect();
    let sentinel = f64::from_bits(0x5555_5555_5555_5555);
    let mut compared = 0;
    for n in [0, 1, 7, 8, 9, 15, 16, 17, 31, 100, 517] {
        // Every third point oscillatory (each lane of a block in turn), the others every byte in a
        // scrambled order: blocks mix both.
        let status: Vec<u8> = (0..n)
            .map(|i| match i % 3 {
                0 => Status::Oscillatory.code(),
                _ => (i * 167 % 256) as u8,
            })
            .collect();
        let re: Vec<f64> = (0..n)
            .map(|i| match i % 5 {
                0 => specials[(i / 5) % specials.len()],
                _ => 1e-3 * i as f64 - 0.2,
            })
            .collect();
        let im: Vec<f64> = (0..n)
            .map(|i| match i % 3 {
                0 => specials[(i / 3 + 3) % specials.len()],
                _ => 0.5 / (i as f64 + 1.0),
            })
            .collect();
        let expected: Vec<u64> = (0..n)
            .flat_map(|i| match status[i] == Status::Oscillatory.code() {
                true => [re[i].to_bits(), im[i].to_bits()],
                false => [f64::NAN.to_bits(); 2],
            })
            .collect();
        for stores in [VectorStores::Cached, VectorStores::Streaming] {
            let mut baseline = None;
            for &isa in &isas {
                for offset in 0..8 {
                    let mut backing = vec![sentinel; 2 * n + 16];
                    let flat = &mut backing[offset..offset + 2 * n];
                    let dst: &mut [Complex64] = bytemuck::cast_slice_mut(flat);
                    simd::forced(isa, || oscillatory_roots(&re, &im, &status, dst, stores))
                        .unwrap();
                    let bits: Vec<u64> = backing.iter().map(|x| x.to_bits()).collect();
                    let case = format!("{isa:?}, {stores:?}, n {n}, offset {offset}");
                    for (k, &b) in bits.iter().enumerate() {
                        let want = match k.checked_sub(offset) {
                            Some(j) if j < 2 * n => expected[j],
                            _ => sentinel.to_bits(),
                        };
                        assert_eq!(b, want, "{case}: word {k}");
                    }
                    let written = bits[offset..offset + 2 * n].to_vec();
                    assert_eq!(baseline.get_or_insert(written.clone()), &written, "{case}");
                    compared += 1;
                }
            }
        }
        // Every status code, and bytes that are none, arise once the set is large.
        if n >= 500 {
            for code in 0..=255u8 {
                assert!(status.contains(&code), "status byte {code}");
            }
        }
    }
    assert_eq!(compared, 11 * 2 * isas.len() * 8);
    if cfg!(target_arch = "x86_64") {
        assert!(isas.contains(&Isa::Avx2));
    }
}
