//! The batch's inputs and outputs: the derivatives as columns, one mode's output slices.

use crate::error::InputError;
use crate::longitudinal::FullDerivatives;
use crate::mode::{ModeSolution, Roots};
use crate::status::Status;
use crate::system::Eigenvector;
use crate::Derivatives;
use num_complex::Complex64;

/// The eight derivatives of Eq. (1) as columns of equal length (structure of arrays), and optionally the
/// full model's new terms ([`FullDerivatives::EXTRA_NAMES`]; an absent column is zero everywhere, so with
/// none the columns are Eq. (1)'s and the batch computes exactly what it does for the paper's model).
#[derive(Debug, Clone, Copy)]
pub struct DerivativeColumns<'a> {
    /// R_x.
    pub rx: &'a [f64],
    /// R_z.
    pub rz: &'a [f64],
    /// R_M.
    pub rm: &'a [f64],
    /// R_g.
    pub rg: &'a [f64],
    /// R_x,alpha.
    pub rx_alpha: &'a [f64],
    /// R_z,alpha.
    pub rz_alpha: &'a [f64],
    /// R_M,alpha.
    pub rm_alpha: &'a [f64],
    /// R_M,q.
    pub rm_q: &'a [f64],
    /// The full model's new terms in the order of [`FullDerivatives::EXTRA_NAMES`], each absent (zero) or
    /// a column of the same length ([`DerivativeColumns::with_extras`]).
    pub extras: [Option<&'a [f64]>; 8],
}

impl<'a> DerivativeColumns<'a> {
    /// Columns in the order of [`Derivatives::NAMES`], checked to have equal lengths.
    pub fn new(columns: [&'a [f64]; 8]) -> Result<Self, InputError> {
        let n = columns[0].len();
        for (name, c) in Derivatives::NAMES.iter().zip(columns) {
            if c.len() != n {
                return Err(InputError::new(
                    format!("derivatives.{name} (length)"),
                    c.len() as f64,
                    "the same length as derivatives.rx",
                ));
            }
        }
        Ok(Self::from_columns(columns))
    }

    /// The columns as they are (no check): the one place the field order of [`Derivatives::NAMES`] is spelled.
    fn from_columns(columns: [&'a [f64]; 8]) -> Self {
        let [rx, rz, rm, rg, rx_alpha, rz_alpha, rm_alpha, rm_q] = columns;
        Self {
            rx,
            rz,
            rm,
            rg,
            rx_alpha,
            rz_alpha,
            rm_alpha,
            rm_q,
            extras: [None; 8],
        }
    }

    /// These columns with the full model's new terms (order of [`FullDerivatives::EXTRA_NAMES`], `None`
    /// for zero), checked to have the length of the others.
    pub fn with_extras(self, extras: [Option<&'a [f64]>; 8]) -> Result<Self, InputError> {
        let n = self.len();
        for (name, c) in FullDerivatives::EXTRA_NAMES.iter().zip(extras) {
            if let Some(c) = c {
                if c.len() != n {
                    return Err(InputError::new(
                        format!("derivatives.{name} (length)"),
                        c.len() as f64,
                        "the same length as derivatives.rx",
                    ));
                }
            }
        }
        Ok(Self { extras, ..self })
    }

    /// Columns of equal lengths (not checked: the caller built them so) with the full model's new terms.
    pub(crate) fn from_parts(columns: [&'a [f64]; 8], extras: [Option<&'a [f64]>; 8]) -> Self {
        Self {
            extras,
            ..Self::from_columns(columns)
        }
    }

    /// Whether any of the full model's columns is given.
    pub fn is_full(&self) -> bool {
        self.extras.iter().any(Option::is_some)
    }

    /// The columns in the order of [`Derivatives::NAMES`].
    pub fn columns(&self) -> [&'a [f64]; 8] {
        [
            self.rx,
            self.rz,
            self.rm,
            self.rg,
            self.rx_alpha,
            self.rz_alpha,
            self.rm_alpha,
            self.rm_q,
        ]
    }

    /// The first `n` points (`n <= len()`), every column sliced to exactly `n`.
    ///
    /// (Written out, not with `array::map`: the compiler then sees that every length is `n`, where through
    /// a closure it saw eight lengths, and it checked a lane group's bounds against each.)
    #[inline(always)]
    pub(crate) fn prefix(&self, n: usize) -> Self {
        let e = &self.extras;
        let extra = |k: usize| e[k].map(|c| &c[..n]);
        Self {
            rx: &self.rx[..n],
            rz: &self.rz[..n],
            rm: &self.rm[..n],
            rg: &self.rg[..n],
            rx_alpha: &self.rx_alpha[..n],
            rz_alpha: &self.rz_alpha[..n],
            rm_alpha: &self.rm_alpha[..n],
            rm_q: &self.rm_q[..n],
            extras: [
                extra(0),
                extra(1),
                extra(2),
                extra(3),
                extra(4),
                extra(5),
                extra(6),
                extra(7),
            ],
        }
    }

    /// Number of points (the length of `rx`; [`DerivativeColumns::new`] checks the others).
    pub fn len(&self) -> usize {
        self.rx.len()
    }

    /// True when there are no points.
    pub fn is_empty(&self) -> bool {
        self.rx.is_empty()
    }

    /// The derivatives of point `i` as an array in the order of [`Derivatives::NAMES`].
    #[inline(always)]
    fn array(&self, i: usize) -> [f64; 8] {
        [
            self.rx[i],
            self.rz[i],
            self.rm[i],
            self.rg[i],
            self.rx_alpha[i],
            self.rz_alpha[i],
            self.rm_alpha[i],
            self.rm_q[i],
        ]
    }

    /// The derivatives of Eq. (1) of point `i` (the full model's terms ignored). Panics if `i >= len()`.
    pub fn get(&self, i: usize) -> Derivatives {
        Derivatives::from_array(self.array(i))
    }

    /// The full model's derivatives of point `i` (absent columns zero). Panics if `i >= len()`.
    pub fn get_full(&self, i: usize) -> FullDerivatives {
        FullDerivatives::from_parts(self.get(i), self.extras.map(|c| c.map_or(0.0, |c| c[i])))
    }

    pub(super) fn check_uniform(&self) -> Result<(), InputError> {
        Self::new(self.columns())?
            .with_extras(self.extras)
            .map(|_| ())
    }

    /// Points `start..end`. Panics if `end > len()` or `start > end`.
    pub fn range(&self, start: usize, end: usize) -> Self {
        Self {
            extras: self.extras.map(|c| c.map(|c| &c[start..end])),
            ..Self::from_columns(self.columns().map(|c| &c[start..end]))
        }
    }
}

/// Where one mode's results go: slices of the same length as the inputs (the vector: six times it).
#[derive(Debug)]
pub struct ModeOutput<'a> {
    /// Real part of the dominant root, per unit tau.
    pub re: &'a mut [f64],
    /// Imaginary part of the dominant root (`> 0` oscillatory, `0` real pair), per unit tau.
    pub im: &'a mut [f64],
    /// A [`Status`] code per point (`Status as u8`).
    pub status: &'a mut [u8],
    /// Optionally the normalized eigenvector of the dominant root, 6 values per point.
    pub vector: Option<&'a mut [Complex64]>,
}

impl<'a> ModeOutput<'a> {
    pub(super) fn check(&self, n: usize, what: &str) -> Result<(), InputError> {
        let lengths = [
            ("re", self.re.len(), n),
            ("im", self.im.len(), n),
            ("status", self.status.len(), n),
            (
                "vector",
                self.vector.as_ref().map_or(6 * n, |v| v.len()),
                6 * n,
            ),
        ];
        for (name, len, expected) in lengths {
            if len != expected {
                return Err(InputError::new(
                    format!("{what}.{name} (length)"),
                    len as f64,
                    "the number of points (six per point for vector)",
                ));
            }
        }
        Ok(())
    }

    /// Cut into consecutive pieces of `chunk` points.
    pub(super) fn split(self, chunk: usize) -> Vec<ModeOutput<'a>> {
        let mut out = Vec::with_capacity(self.re.len().div_ceil(chunk.max(1)));
        let (mut re, mut im, mut st, mut vec) = (self.re, self.im, self.status, self.vector);
        while !re.is_empty() {
            let k = chunk.min(re.len());
            let (re_head, re_tail) = re.split_at_mut(k);
            let (im_head, im_tail) = im.split_at_mut(k);
            let (st_head, st_tail) = st.split_at_mut(k);
            let (v_head, v_tail) = match vec {
                Some(v) => {
                    let (h, t) = v.split_at_mut(6 * k);
                    (Some(h), Some(t))
                }
                None => (None, None),
            };
            out.push(ModeOutput {
                re: re_head,
                im: im_head,
                status: st_head,
                vector: v_head,
            });
            (re, im, st, vec) = (re_tail, im_tail, st_tail, v_tail);
        }
        out
    }

    pub(super) fn write_nan(&mut self, i: usize, code: u8) {
        self.re[i] = f64::NAN;
        self.im[i] = f64::NAN;
        self.status[i] = code;
        if let Some(v) = self.vector.as_deref_mut() {
            v[6 * i..6 * i + 6].fill(Complex64::new(f64::NAN, f64::NAN));
        }
    }

    /// The root and status of point `i`, not its vector.
    pub(super) fn write_roots(&mut self, i: usize, roots: &Roots) {
        let l = roots.dominant();
        self.re[i] = l.re;
        self.im[i] = l.im;
        self.status[i] = Status::of_roots(roots).code();
    }

    pub(super) fn write_mode(&mut self, i: usize, mode: &ModeSolution) {
        self.write_roots(i, &mode.roots);
        if let Some(v) = self.vector.as_deref_mut() {
            write_vector(&mut v[6 * i..6 * i + 6], mode.eigenvector.as_ref());
        }
    }
}

pub(super) fn write_vector(dst: &mut [Complex64], v: Option<&Eigenvector>) {
    match v {
        Some(v) => dst.copy_from_slice(v.as_slice()),
        None => dst.fill(Complex64::new(f64::NAN, f64::NAN)),
    }
}
