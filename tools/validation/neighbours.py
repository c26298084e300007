"""Neighbour sums over the particles of a frame: the Wendland C2 kernel, the pairs of particles closer than a
radius, Shepard averages, nearest-neighbour distances and neighbour counts. The search is scipy's k-d tree
(scipy.spatial.cKDTree, Debian python3-scipy), so every measure costs O(N log N) rather than the O(N^2) of
comparing all pairs or the Python loops of a hand-made cell list.

Distances are recomputed as np.linalg.norm of the coordinate differences of the pairs the tree finds, so that a
measure taken here and the same measure computed pair by pair with numpy agree to the last bit per pair; sums
over pairs differ from a sum in another order only by round-off.
"""
import numpy as np
from scipy.spatial import cKDTree


def wendland_c2(r, h, dim):
    """W(r) of the Wendland C2 kernel of smoothing length h (support 2h) in 2D or 3D, normalised as in
    src/kernels/kernel.hpp."""
    q = np.asarray(r, dtype=float) / h
    norm = 7.0 / (4.0 * np.pi * h * h) if dim == 2 else 21.0 / (16.0 * np.pi * h ** 3)
    return np.where(q < 2.0, norm * (1.0 - 0.5 * q) ** 4 * (2.0 * q + 1.0), 0.0)


def pairs(x, radius):
    """Every ordered pair (i, j) of points of x with |x_i - x_j| <= radius, each pair in both orders and i == j
    included (the particle's own term of a kernel sum): index arrays i, j and the distances r_ij."""
    half = cKDTree(x).query_pairs(radius, output_type="ndarray").reshape(-1, 2)
    own = np.arange(len(x))
    i = np.concatenate([half[:, 0], half[:, 1], own])
    j = np.concatenate([half[:, 1], half[:, 0], own])
    return i, j, np.linalg.norm(x[i] - x[j], axis=1)


def shepard_average(x, p, h):
    """Shepard (normalised kernel) average of p around every point, sum_j p_j W_ij / sum_j W_ij with the Wendland
    C2 kernel of smoothing length h, over the points of x (the point itself included)."""
    i, j, r = pairs(x, 2.0 * h)
    w = wendland_c2(r, h, x.shape[1])
    return np.bincount(i, w * p[j], len(p)) / np.bincount(i, w, len(p))


def kernel_sum_at(points, x, h, volume):
    """C(r) = sum_j volume W(r - x_j) at every one of `points` (not particles themselves): the Wendland C2
    interpolant of the indicator of the particles x, each of the given volume."""
    pairs = cKDTree(points).sparse_distance_matrix(cKDTree(x), 2.0 * h, output_type="ndarray")
    return np.bincount(pairs["i"], wendland_c2(pairs["v"], h, x.shape[1]) * volume, len(points))


def nearest_distance(x, points=None):
    """For every point of x, the distance to the nearest other point of x, or with `points` given, to the nearest
    of `points`."""
    if points is None:
        # The nearest two: the point itself (distance 0) and its nearest neighbour. Of two coincident points
        # either may come first; the distance is 0 whichever is taken.
        _, k = cKDTree(x).query(x, k=2)
        return np.linalg.norm(x - x[k[:, 1]], axis=1)
    _, k = cKDTree(points).query(x, k=1)
    return np.linalg.norm(x - points[k], axis=1)


def neighbour_counts(x, radius, index):
    """For each of the points x[index], how many other points of x lie within `radius` of it."""
    index = np.asarray(index, dtype=int)
    if index.size == 0:  # the tree cannot be queried with an empty set of points
        return np.zeros(0, dtype=int)
    return cKDTree(x).query_ball_point(x[index], radius, return_length=True) - 1
