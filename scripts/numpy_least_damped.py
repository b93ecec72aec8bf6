#!/usr/bin/python3
"""Check a sparse run's least-damped modes against numpy's dense eigenvalues.

Reads the M.D.F. (TAPE12) that `dynalist --system-method sparse` leaves, as docs/file-formats.md
describes it (envelope, CRC-32C, payload), forms the reduced second-order system
beta^T M beta, beta^T C beta, beta^T K beta, takes every eigenvalue of its first-order form with
numpy.linalg.eig (LAPACK dgeev/zgeev) and compares the run's `least_damped` eigenvalues from its
JSON with the rightmost of them. Independent of the program: its own reader, its own reduction,
a dense solver.

  scripts/numpy_least_damped.py TAPE12 RUN.json [--tolerance 1e-7]

Prints one line per least-damped mode (the run's eigenvalue, numpy's nearest, their relative
distance, numpy's condition number of that eigenvalue and how far rounding can move it) and the
largest distance; exit 0 when it is within the tolerance and numpy's K
rightmost eigenvalues are the run's K, 1 otherwise.
"""
import argparse
import json
import struct
import sys
import time

import numpy as np


def crc32c(data):
    table = []
    for i in range(256):
        c = i
        for _ in range(8):
            c = (c >> 1) ^ 0x82F63B78 if c & 1 else c >> 1
        table.append(c)
    crc = 0xFFFFFFFF
    for b in data:
        crc = table[(crc ^ b) & 0xFF] ^ (crc >> 8)
    return crc ^ 0xFFFFFFFF


class Reader:
    def __init__(self, data):
        self.data, self.at = data, 0

    def take(self, fmt):
        values = struct.unpack_from("<" + fmt, self.data, self.at)
        self.at += struct.calcsize("<" + fmt)
        return values

    def u32(self):
        return self.take("I")[0]

    def flag(self):
        return self.take("B")[0]

    def string(self):
        n = self.u32()
        self.at += n

    def doubles(self):
        n = self.u32()
        return np.array(self.take(f"{n}d"))

    def cmatrix(self):
        rows, cols = self.take("II")
        v = np.array(self.take(f"{2 * rows * cols}d"))
        return (v[0::2] + 1j * v[1::2]).reshape((rows, cols), order="F")

    def cvector(self):
        n = self.u32()
        v = np.array(self.take(f"{2 * n}d"))
        return v[0::2] + 1j * v[1::2]

    def sparse(self):
        rows, cols, nnz = self.take("IIQ")
        entries = np.frombuffer(self.data, dtype=np.dtype([("r", "<u4"), ("c", "<u4"), ("v", "<f8")]),
                                count=nnz, offset=self.at)
        self.at += 16 * nnz
        dense = np.zeros((rows, cols))
        dense[entries["r"], entries["c"]] = entries["v"]
        return dense


def read_mdf(path):
    data = open(path, "rb").read()
    if data[:8] != b"DYNALIST" or data[8:12] != b"MDF\0":
        sys.exit(f"{path}: not an M.D.F.")
    length = struct.unpack_from("<Q", data, 16)[0]
    if len(data) != 28 + length:
        sys.exit(f"{path}: expected {28 + length} bytes, found {len(data)}")
    if crc32c(data[:24 + length]) != struct.unpack_from("<I", data, 24 + length)[0]:
        sys.exit(f"{path}: checksum mismatch")
    r = Reader(data[24:24 + length])
    r.flag()       # system
    r.string()     # title
    r.doubles()    # component names
    r.take("i")    # NUNCOT
    if r.cvector().size:
        sys.exit(f"{path}: holds modes: not the M.D.F. of a sparse run")
    r.cmatrix()    # u-vectors
    r.cmatrix()    # force projection
    r.flag()       # truncated
    r.sparse()     # PHI
    beta = r.sparse()
    m, c, k = r.sparse(), r.sparse(), r.sparse()
    return beta, m, c, k


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("tape12")
    ap.add_argument("json")
    ap.add_argument("--tolerance", type=float, default=1e-7)
    a = ap.parse_args()

    beta, m, c, k = read_mdf(a.tape12)
    mr, cr, kr = (beta.T @ x @ beta for x in (m, c, k))
    n = mr.shape[0]
    minv = np.linalg.inv(mr)
    state = np.block([[np.zeros((n, n)), np.eye(n)], [-minv @ kr, -minv @ cr]])
    t = time.perf_counter()
    every, right = np.linalg.eig(state)
    seconds = time.perf_counter() - t
    # Each eigenvalue's condition number ||x|| ||y|| / |y^H x| from the rows of V^-1 (the left
    # vectors scaled so that y^H x = 1): how far rounding of the order of eps ||A|| can move it.
    left = np.linalg.inv(right)
    kappa = np.linalg.norm(right, axis=0) * np.linalg.norm(left, axis=1)
    moved = kappa * np.finfo(float).eps * np.linalg.norm(state, 2)

    run = json.load(open(a.json))
    found = [np.complex128(complex(*mode["eigenvalue"]))
             for case in run["cases"] if case.get("ntype") == 3 for mode in case.get("least_damped", [])]
    if not found:
        sys.exit(f"{a.json}: no least-damped modes")
    worst = 0.0
    print(f"numpy.linalg.eig: state size {2 * n}, {seconds:.1f} s")
    within_conditioning = True
    for lam in found:
        j = np.argmin(np.abs(every - lam))
        nearest = every[j]
        rel = abs(nearest - lam) / max(abs(lam), 1e-300)
        worst = max(worst, rel)
        within_conditioning &= bool(abs(nearest - lam) <= 10 * moved[j])
        print(f"{lam.real: .10e} {lam.imag: .10e}   numpy {nearest.real: .10e} {nearest.imag: .10e}   "
              f"rel {rel:.1e}   kappa {kappa[j]:.1e} (rounding moves it by {moved[j]:.1e})")
    # numpy's rightmost len(found) eigenvalues must be the run's (none missed): the run's least
    # damped real part may not lie left of an eigenvalue it did not report.
    rightmost = np.sort(every.real)[::-1][len(found) - 1]
    least = min(lam.real for lam in found)
    # Real parts within the tolerance count as equal (members of one cluster).
    missed = rightmost > least + a.tolerance * abs(least)
    print(f"largest relative distance {worst:.1e} (tolerance {a.tolerance:.0e}); "
          f"numpy's {len(found)}th rightmost real part {rightmost:.10e}, the run's least {least:.10e}")
    if worst > a.tolerance and within_conditioning:
        print("every distance is within 10 kappa eps ||A||: the eigenvalues are too ill-conditioned "
              "for the tolerance; both solutions are as accurate as the conditioning allows")
    return 0 if worst <= a.tolerance and not missed else 1


if __name__ == "__main__":
    sys.exit(main())
