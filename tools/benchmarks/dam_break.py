"""The dam-break cases the benchmarks run, and their fixed time step.

  2D  cases/dam_break.yaml (column 0.6 m x 0.3 m, tank 1.61 m x 1.0 m, 3 wall layers) at a particle spacing chosen
      for a target number of particles: the size sweep
  3D  cases/dam_break_3d.yaml (SPHERIC Test 2: column 1.228 m x 1 m x 0.55 m, the obstacle) at the spacings the
      case file lists (0.04 and 0.02 m)
"""
import math
import os

from . import ROOT

CASE = os.path.join(ROOT, "cases", "dam_break.yaml")
CLASSIC_CASE = os.path.join(ROOT, "cases", "dam_break_classic.yaml")
COLUMN = (0.6, 0.3)
TANK = (1.61, 1.0)
H_OVER_DX = 1.3
CFL = 0.25
GRAVITY = 9.81
FRONT_SPEED = 2.0 * math.sqrt(GRAVITY * COLUMN[1])  # Ritter's dam-break front speed, 3.43 m/s

CASE_3D = os.path.join(ROOT, "cases", "dam_break_3d.yaml")
COLUMN_HEIGHT_3D = 0.55
FRONT_SPEED_3D = 2.0 * math.sqrt(GRAVITY * COLUMN_HEIGHT_3D)  # the same rule for the 3D column, 4.65 m/s
# The 3D sizes of the size sweep: 42 892 and 204 842 particles (fluid + wall, the counts in the case file).
SPACINGS_3D = (0.04, 0.02)


def fixed_dt(dx, front_speed):
    """dt = cfl h / U, the step the CFL limit gives once the surge runs at U, rounded down to a multiple of 2^-24 s:
    then k dt and isph's running sum of dt are exact in floating point, so a run to time.end = k dt takes exactly
    k steps of dt (no shortened step to land on time.end)."""
    return math.floor(CFL * H_OVER_DX * dx / front_speed * 2**24) / 2**24


# Particle counts of the scaled dam break (the rules of docs/case-files.md, "How particles are placed")
def dam_break_counts(dx):
    tol = 1e-6
    n_fluid = math.floor(COLUMN[0] / dx + tol) * math.floor(COLUMN[1] / dx + tol)
    layers = math.ceil(2.0 * H_OVER_DX - 1e-9)  # ceil(support / dx), Wendland C2: 2h = 2.6 dx -> 3
    nx, ny = round(TANK[0] / dx), round(TANK[1] / dx)
    n_wall = 2 * layers * (nx + ny) + 4 * layers * layers
    return n_fluid, n_wall

def spacing_for(target):
    """dx = 0.3 m / k (the column height is a whole number of particles) with total particles closest to target."""
    best = None
    for k in range(4, 20000):
        dx = COLUMN[1] / k
        f, w = dam_break_counts(dx)
        err = abs(f + w - target)
        if best is None or err < best[0]:
            best = (err, dx)
        if f + w > 2 * target:
            break
    return best[1]
