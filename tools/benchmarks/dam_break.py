"""The scaled case of the size sweep: cases/dam_break.yaml (column 0.6 m x 0.3 m, tank 1.61 m x 1.0 m, 3 wall
layers) at a particle spacing chosen for a target number of particles."""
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
