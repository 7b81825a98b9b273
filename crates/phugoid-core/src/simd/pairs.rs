//! Pairs of columns interleaved where a byte column holds a code, NaN elsewhere: the loop of the batch's
//! oscillatory roots (`[re, im]` where the status is oscillatory), with an explicit AVX2 form.

use super::{best, BlockWriter, Compiled};

/// Points per block: two cache lines of output.
pub(super) const BLOCK: usize = 8;

/// `flat[2 i..2 i + 2] = [re[i], im[i]]` where `status[i] == code`, `[NaN, NaN]` (the bits of `f64::NAN`)
/// elsewhere; whole blocks with streaming stores if `stream`. Every instruction set gives the same bits:
/// the values are selected, never computed. Panics unless `im`, `status` have the length of `re` and
/// `flat` twice it.
pub(crate) fn select_pairs(
    re: &[f64],
    im: &[f64],
    status: &[u8],
    code: u8,
    flat: &mut [f64],
    stream: bool,
) {
    let n = re.len();
    assert!(im.len() == n && status.len() == n && flat.len() == 2 * n);
    let full = n - n % BLOCK;
    let (blocks, tail) = flat.split_at_mut(2 * full);
    for (i, pair) in (full..n).zip(tail.chunks_exact_mut(2)) {
        pair.copy_from_slice(&if status[i] == code {
            [re[i], im[i]]
        } else {
            [f64::NAN; 2]
        });
    }
    let blocks = PairBlocks {
        re: &re[..full],
        im: &im[..full],
        status: &status[..full],
        code,
        flat: blocks,
        stream,
    };
    #[cfg(target_arch = "x86_64")]
    if super::current() == super::Isa::Avx2 {
        if let Some(token) = super::avx2::Avx2::detect() {
            return token.select_pairs(blocks);
        }
    }
    // The baseline and AVX-512: the portable loop, compiled for the best of them.
    best(blocks)
}

/// The whole blocks of a [`select_pairs`] call: `re`, `im`, `status` of [`BLOCK`]-point blocks, and the
/// output `flat` they fill (twice as long), streamed if `stream`. The one job both instruction sets' loops
/// are given.
pub(super) struct PairBlocks<'a> {
    pub(super) re: &'a [f64],
    pub(super) im: &'a [f64],
    pub(super) status: &'a [u8],
    pub(super) code: u8,
    pub(super) flat: &'a mut [f64],
    pub(super) stream: bool,
}

/// The portable loop over plain `f64`s: blocks of two cache lines, selected branch-free through bit masks
/// (a branch per point, or stores of single values that the line's loads then wait for, cost more than the
/// rest of the loop).
impl Compiled for PairBlocks<'_> {
    type Out = ();
    #[inline(always)]
    fn run(self) {
        let Self {
            re,
            im,
            status,
            code,
            flat,
            stream,
        } = self;
        let mut written = BlockWriter::new(flat, stream);
        let nan = f64::NAN.to_bits();
        for i0 in (0..re.len()).step_by(BLOCK) {
            let mut line = [0.0; 2 * BLOCK];
            for l in 0..BLOCK {
                let keep = u64::from(status[i0 + l] == code).wrapping_neg();
                line[2 * l] = f64::from_bits((re[i0 + l].to_bits() & keep) | (nan & !keep));
                line[2 * l + 1] = f64::from_bits((im[i0 + l].to_bits() & keep) | (nan & !keep));
            }
            written.push_block(&line);
        }
        written.finish();
    }
}
