"""Poiseuille and Couette channel flows (cases/poiseuille.yaml, cases/couette.yaml): set-up at a given resolution,
errors against the series solutions of Morris, Fox & Zhu (1997)."""
import numpy as np

from . import isph_io, reference

L = 1.0e-3          # plate separation (m)
NU = 1.0e-6         # kinematic viscosity (m^2/s)
FORCE = 2.0e-4      # Poiseuille body force (m/s^2)
V0 = 2.5e-5         # Couette upper-plate speed (m/s)
TIMES = (0.0225, 0.045, 0.1125, 1.0)   # Morris et al.'s profile times; t = 1 s is the steady state
STEADY_TIME = 1.0
COLUMNS = 10        # particles along the period (x): the flow does not depend on x
WALL_LAYERS = 3     # ceil(2h / dx) for h = 1.3 dx and a kernel of support 2h (cubic spline, Wendland C2)
CASES = ("poiseuille", "couette")


def resolution_overrides(n_across):
    """--set arguments that run the channel case with n_across particles between the plates (dx = L / n_across),
    the period COLUMNS dx and plates WALL_LAYERS dx thick: the layout of the case files, scaled to dx."""
    dx = L / n_across
    period = COLUMNS * dx
    wall = WALL_LAYERS * dx
    return ["--set", f"particle_spacing={dx!r}",
            "--set", f"domain.max=[{period!r}, 1.5e-3]",
            "--set", f"geometry.0.min=[0.0, {-wall!r}]", "--set", f"geometry.0.max=[{period!r}, 0.0]",
            "--set", f"geometry.1.min=[0.0, {L!r}]", "--set", f"geometry.1.max=[{period!r}, {L + wall!r}]",
            "--set", f"geometry.2.max=[{period!r}, {L!r}]"]


def exact(case, y, t):
    if case == "poiseuille":
        return reference.poiseuille(y, t, FORCE, NU, L)
    if case == "couette":
        return reference.couette(y, t, V0, NU, L)
    raise ValueError(case)


def profile(directory, t):
    """(y, v_x) of the fluid particles in the frame at time t, sorted by y."""
    f = isph_io.frame_at(directory, t)
    fluid = f["kind"] == 0
    y = f["position"][fluid, 1]
    v = f["velocity"][fluid, 0]
    order = np.argsort(y)
    return y[order], v[order], f


def relative_l2(v, v_ref):
    """sqrt(sum (v - v_ref)^2 / sum v_ref^2) over the fluid particles."""
    return float(np.sqrt(np.sum((v - v_ref) ** 2) / np.sum(v_ref ** 2)))


def errors(case, directory, times=TIMES):
    """Per time: relative L2 error of v_x against the series solution at the particles' own y, the largest |v_y|
    relative to the reference's largest speed, and the largest vertical particle displacement in units of dx."""
    first = isph_io.load_frame(isph_io.frame_files(directory)[0])
    fluid0 = first["kind"] == 0
    y0 = first["position"][fluid0, 1]
    dx = float(np.min(y0)) * 2.0
    rows = []
    for t in times:
        f = isph_io.frame_at(directory, t)
        fluid = f["kind"] == 0
        y = f["position"][fluid, 1]
        v = f["velocity"][fluid]
        v_ref = exact(case, y, t)
        rows.append({"time": t,
                     "l2": relative_l2(v[:, 0], v_ref),
                     "max_vy": float(np.abs(v[:, 1]).max() / np.abs(v_ref).max()),
                     "max_dy": float(np.abs(y - y0).max() / dx)})
    return rows


def observed_orders(n_across, l2):
    """Observed orders log(e_coarse / e_fine) / log(n_fine / n_coarse) between successive resolutions."""
    return [float(np.log(l2[k] / l2[k + 1]) / np.log(n_across[k + 1] / n_across[k])) for k in range(len(l2) - 1)]
