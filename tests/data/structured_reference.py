"""60-digit eigenvalues of the matrix of Eq. (1) for tests/structured_reference.rs.

Reads structured_reference_inputs.csv (the eight derivatives per row, as Rust prints f64 exactly), builds
the 6x6 matrix of Eq. (1) in mpmath at 60 digits, takes all six eigenvalues with mpmath.eig (a QR method
independent of the quartic the structured solver uses), drops the two rigid-body roots (the two of
smallest modulus, zero exactly) and writes the other four, rounded to double, to structured_reference.csv.
"""
import csv
import os

import mpmath as mp

mp.mp.dps = 60
here = os.path.dirname(os.path.abspath(__file__))
rows = list(csv.reader(open(os.path.join(here, "structured_reference_inputs.csv"))))
with open(os.path.join(here, "structured_reference.csv"), "w") as out:
    out.write("# made by structured_reference.py (mpmath %s, %d digits)\n" % (mp.__version__, mp.mp.dps))
    out.write(",".join(rows[0]) + ",l1_re,l1_im,l2_re,l2_im,l3_re,l3_im,l4_re,l4_im\n")
    for row in rows[1:]:
        rx, rz, rm, rg, rxa, rza, rma, rmq = [mp.mpf(x) for x in row]
        a = mp.matrix([
            [rx, rxa, 0, 0, 0, -rg],
            [rz, rza, 1, 0, 0, 0],
            [rm, rma, rmq, 0, 0, 0],
            [1, 0, 0, 0, 0, 0],
            [0, 1, 0, 0, 0, -1],
            [0, 0, 1, 0, 0, 0],
        ])
        ev = sorted(mp.eig(a, left=False, right=False), key=abs)[2:]
        values = []
        for z in ev:
            values += [repr(float(mp.re(z))), repr(float(mp.im(z)))]
        out.write(",".join(row + values) + "\n")
