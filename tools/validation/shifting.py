"""Particle shifting (src/shifting/): does it remove clustering and voids, and does it leave the still-water and
standing-wave validations alone? Measures of particle order for the runs of tools/validation/runs.py's shifting
study (docs/validation.md, "Particle shifting")."""
import numpy as np

from . import hydrostatic, isph_io, neighbours, standing_wave


def concentration(frame, dx, h_over_dx=1.3):
    """For every fluid particle: the kernel sum C_i = sum_j V_j W_ij over fluid and wall particles (Wendland C2,
    the default kernel; 1 on a full regular lattice up to the lattice sum 1.0 +- 0.01), the distance to its
    nearest neighbour in units of dx, and the number of free-surface particles in its support (itself
    included)."""
    x = frame["position"]
    h = h_over_dx * dx
    fluid = np.where(frame["kind"] == 0)[0]
    surface = (frame["free_surface"] != 0) & (frame["kind"] == 0)
    i, j, r = neighbours.pairs(x, 2.0 * h)
    # Only the sums of fluid particles are wanted; their neighbours j may be fluid or wall.
    keep = frame["kind"][i] == 0
    i, j, r = i[keep], j[keep], r[keep]
    n = len(x)
    c = np.bincount(i, dx ** x.shape[1] * neighbours.wendland_c2(r, h, x.shape[1]), n)
    surface_neighbours = np.bincount(i, surface[j] & (r / h < 2.0), n).astype(int)
    nearest = neighbours.nearest_distance(x)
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
    """Whether shifting was on in a run: shifting.enabled of its config.yaml."""
    return isph_io.config_value(directory, "shifting.enabled") is True


GRID_OFFSETS = 8   # per axis: the occupied area is averaged over 8 x 8 (2D) positions of the 2 dx grid


def occupied_area_growth(directory):
    """Area of the cells 2 dx wide that hold at least one fluid particle, last frame over first: a direct view of
    the fluid's volume (spray, voids inside the fluid and the cells a ragged surface cuts count as occupied area
    too, so it is not exactly 1 for a run that conserves volume). Each frame's area is the mean over the grid
    shifted by k 2 dx / 8 along each axis: with one grid the initial block, whose sides lie on cell faces, has no
    partly filled cell while every later frame has them, and a film one or two particles thick fills one or two
    rows of cells depending on where the faces lie (the bore: 2004 to 2079 cells over the offsets at t = 0, 1974 to
    2229 in the last frame; one grid gave 2004 and 2003)."""
    files = isph_io.frame_files(directory)
    dx = isph_io.config_number(directory, "particle_spacing")

    def area(path):
        f = isph_io.load_frame(path)
        x = f["position"][f["kind"] == 0]
        steps = np.arange(GRID_OFFSETS) * 2 * dx / GRID_OFFSETS
        offsets = np.stack(np.meshgrid(*[steps] * x.shape[1], indexing="ij"), axis=-1).reshape(-1, x.shape[1])
        return np.mean([len(np.unique(np.floor((x + o) / (2 * dx)).astype(np.int64), axis=0)) for o in offsets])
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
