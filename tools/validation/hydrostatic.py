"""Water at rest in a tank (cases/hydrostatic.yaml): pressure against rho g (H - y), residual speed and particle
drift."""
import numpy as np

from . import isph_io, reference

RHO = 1000.0
G = 9.81
DEPTH = 0.5      # still-water depth H of cases/hydrostatic.yaml (m)


def measure(frame, first, dx, depth=DEPTH):
    fluid = frame["kind"] == 0
    y = frame["position"][fluid, 1]
    p = frame["pressure"][fluid]
    exact = reference.hydrostatic_pressure(y, RHO, G, depth)
    drift = np.linalg.norm(frame["position"][fluid] - first["position"][fluid], axis=1)
    return {"time": frame["time"],
            "l2": float(np.sqrt(np.sum((p - exact) ** 2) / np.sum(exact ** 2))),
            "max_speed": float(np.linalg.norm(frame["velocity"][fluid], axis=1).max()),
            "max_speed_ratio": float(np.linalg.norm(frame["velocity"][fluid], axis=1).max() / np.sqrt(G * depth)),
            "mean_drift": float(drift.mean() / dx), "max_drift": float(drift.max() / dx)}


def first_order_offset(dx, depth=DEPTH):
    """Relative L2 error of the known offset rho g dx/2 of p = 0 on the top particle row (docs/theory.md):
    (dx/2) sqrt(3) / H for a linear profile."""
    return 0.5 * dx * np.sqrt(3.0) / depth


def analyse(directory, depth=DEPTH):
    files = isph_io.frame_files(directory)
    dx = isph_io.config_number(directory, "particle_spacing")
    first = isph_io.load_frame(files[0])
    history = [measure(isph_io.load_frame(f), first, dx, depth) for f in files[1:]]
    return {"dx": dx, "depth": depth, "history": history, "final": history[-1],
            "offset": first_order_offset(dx, depth)}
