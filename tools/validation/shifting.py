"""Particle shifting (src/shifting/): does it remove clustering and voids, and does it leave the still-water and
standing-wave validations alone? Measures of particle order for the runs of tools/validation/runs.py's shifting
study (docs/validation.md, "Particle shifting")."""
import os

import numpy as np

from . import hydrostatic, isph_io, standing_wave


def concentration(frame, dx, h_over_dx=1.3):
    """For every fluid particle: the kernel sum C_i = sum_j V_j W_ij over fluid and wall particles (Wendland C2,
    the default kernel; 1 on a full regular lattice up to the lattice sum 1.0 +- 0.01), the distance to its
    nearest neighbour in units of dx, and the number of free-surface particles in its support. A cell grid of
    cells 2h wide keeps this linear in the number of particles."""
    x = frame["position"]
    h = h_over_dx * dx
    support = 2.0 * h
    volume = dx ** x.shape[1]
    alpha = 7.0 / (4.0 * np.pi * h * h)
    cell = np.floor((x - x.min(axis=0)) / support).astype(np.int64)
    stride = int(cell[:, 1].max()) + 3
    key = cell[:, 0] * stride + cell[:, 1]
    order = np.argsort(key, kind="stable")
    sorted_keys = key[order]
    surface = (frame["free_surface"] != 0) & (frame["kind"] == 0)
    fluid = np.where(frame["kind"] == 0)[0]
    c = np.zeros(len(x))
    nearest = np.full(len(x), np.inf)
    surface_neighbours = np.zeros(len(x), dtype=int)
    for ox in (-1, 0, 1):
        for oy in (-1, 0, 1):
            target = key[fluid] + ox * stride + oy
            lo = np.searchsorted(sorted_keys, target, "left")
            hi = np.searchsorted(sorted_keys, target, "right")
            for m in range(int((hi - lo).max(initial=0))):
                has = (hi - lo) > m
                i = fluid[has]
                j = order[lo[has] + m]
                r = np.linalg.norm(x[i] - x[j], axis=1)
                q = r / h
                w = np.where(q < 2.0, alpha * (1.0 - q / 2.0) ** 4 * (2.0 * q + 1.0), 0.0)
                np.add.at(c, i, volume * w)
                np.minimum.at(nearest, i, np.where(i == j, np.inf, r))
                np.add.at(surface_neighbours, i, (surface[j] & (q < 2.0)).astype(int))
    return c[fluid], nearest[fluid] / dx, surface_neighbours[fluid]


def order_measures(directory, frame_index=-1):
    """Particle order in the interior (fluid particles with no free-surface particle in their support) of one
    frame: spread of C (clustering gives C > 1, voids C < 1) and nearest-neighbour distances."""
    files = isph_io.frame_files(directory)
    dx = isph_io.config_number(directory, "particle_spacing")
    f = isph_io.load_frame(files[frame_index])
    c, nn, sn = concentration(f, dx)
    inside = sn == 0
    c, nn = c[inside], nn[inside]
    return {"time": f["time"], "n": int(inside.sum()), "C_mean": float(c.mean()), "C_std": float(c.std()),
            "C_p01": float(np.percentile(c, 1)), "C_p99": float(np.percentile(c, 99)),
            "nn_min": float(nn.min()), "nn_p01": float(np.percentile(nn, 1))}


def enabled(directory):
    """Whether shifting was on in a run, from the `shifting:` section of its config.yaml."""
    inside = False
    with open(os.path.join(directory, "config.yaml")) as f:
        for line in f:
            if not line.startswith(" "):
                inside = line.strip() == "shifting:"
            elif inside and line.strip().startswith("enabled:"):
                return line.split(":", 1)[1].strip() == "true"
    raise RuntimeError(f"{directory}/config.yaml has no shifting.enabled")


def occupied_area_growth(directory):
    """Area of the cells 2 dx wide that hold at least one fluid particle, last frame over first: a direct view of
    the fluid's volume (spray and voids inside the fluid count as occupied area too, so it is not exactly 1 for
    a run that conserves volume)."""
    files = isph_io.frame_files(directory)
    dx = isph_io.config_number(directory, "particle_spacing")

    def area(path):
        f = isph_io.load_frame(path)
        x = f["position"][f["kind"] == 0]
        return len(np.unique(np.floor(x / (2 * dx)).astype(np.int64), axis=0))
    return area(files[-1]) / area(files[0])


def standing_wave_measures(directory):
    """Period at the wall gauge (the asserted measure of the standing-wave validation) and the odd-mode amplitude
    per period."""
    res = standing_wave.analyse(directory)
    return {"T": res["T_fit"], "error": res["period_error"],
            "odd_amplitudes": [p["harmonic"] for p in res["odd"]["periods"]], "gamma": res["odd"]["gamma"]}


def hydrostatic_measures(directory, depth=0.5):
    files = isph_io.frame_files(directory)
    dx = isph_io.config_number(directory, "particle_spacing")
    m = hydrostatic.measure(isph_io.load_frame(files[-1]), isph_io.load_frame(files[0]), dx, depth)
    return m
