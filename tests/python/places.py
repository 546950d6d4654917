"""Comparing people's places drawn by dbugsim with those recomputed here with numpy."""
import numpy as np


def same_places(ours, numpys):
    """True if the two lists of (start, goal) pairs agree to within a few ulps of 10 m.

    numpy's float64 sin and cos are its own SIMD code on a machine with AVX-512 (and glibc's
    elsewhere); they differ from glibc's, which dbugsim calls, in the last bit of some angles.
    CrowdNav's own cases differ from machine to machine in the same way.
    """
    a, b = np.asarray(ours, dtype=float), np.asarray(numpys, dtype=float)
    return a.shape == b.shape and bool(np.all(np.abs(a - b) <= 8 * np.finfo(float).eps * 10))
