#!/usr/bin/python3
"""Checks of the fast (coarse or short) versions of the validation cases, used by ctest
(tests/integration/CMakeLists.txt). The measures are those of tools/validate (tools/validation/), so the tests and
docs/validation.md measure the same thing. The argument order (check, output directory, ...) is the one
run_and_check.sh uses.

  check_validation.py channel DIR CASE TOL T1 [T2 ...]  relative L2 error of the profile against the series
                                                     solution below TOL (a fraction) at each time T (CASE:
                                                     poiseuille or couette)
  check_validation.py standing_wave DIR              period at the gauge x0 within 2% of second-order theory,
                                                     interior mean kernel sum within 0.5% of its start
  check_validation.py hydrostatic DIR H              after the last frame: pressure L2 error below 0.2%, max speed
                                                     below 1e-3 sqrt(g H), mean particle drift below 0.1 dx
  check_validation.py progressive_level DIR...       periodic progressive wave: the mean water level over the last
                                                     period, averaged over the runs, within 0.1 dx of the still
                                                     depth

Every tolerance is stated next to its check with where it comes from.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))

from validation import channel, hydrostatic, isph_io, reference, standing_wave, targets, waves  # noqa: E402


def fail(message):
    print("FAIL:", message)
    sys.exit(1)


def check_channel(case, directory, times, tolerance):
    rows = channel.errors(case, directory, times)
    for r in rows:
        print(f"{case}: t = {r['time']:g} s: relative L2 error {100 * r['l2']:.3f}%, max |v_y| {r['max_vy']:.2e} "
              f"of the reference speed, max vertical displacement {r['max_dy']:.2e} dx")
    for r in rows:
        # The tolerance is the caller's (tests/integration/CMakeLists.txt): 1%, the validation issue's acceptance
        # tolerance for the velocity profiles (Morris et al. 1997 set-up), or 0.5%, the ISPH-core issue's target for
        # the default kernel at the case files' resolution L/40.
        if not r["l2"] < tolerance:
            fail(f"{case}: relative L2 error {100 * r['l2']:.3f}% >= {100 * tolerance:g}% at t = {r['time']:g} s")
        # The flow must stay parallel: a vertical velocity of 1% of the flow speed would be a broken wall or
        # pressure solve (measured: below 2e-3 at L/10 .. L/80, docs/validation.md).
        if not r["max_vy"] < 0.01:
            fail(f"{case}: |v_y| reaches {r['max_vy']:.2e} of the reference speed at t = {r['time']:g} s")


def check_standing_wave(directory):
    t, e = standing_wave.gauge_signal(directory)
    T0 = standing_wave.linear_period()
    window = t <= standing_wave.PERIODS * T0 + 1e-12
    if t[-1] < standing_wave.PERIODS * T0:
        fail(f"the run ends at {t[-1]} s, before {standing_wave.PERIODS} linear periods ({3 * T0:.3f} s)")
    T = standing_wave.fitted_period(t[window], e[window])
    T2 = standing_wave.second_order_period()
    error = T / T2 - 1.0
    print(f"standing wave: period {T:.4f} s at the gauge x0, linear theory {T0:.4f} s ({100 * (T / T0 - 1):+.2f}%), "
          f"second-order theory {T2:.4f} s ({100 * error:+.2f}%)")
    # 2%: the validation issue's acceptance tolerance for the period, against the second-order period of this
    # amplitude (ka = 0.31 lengthens it by 1.24% over linear theory, which the 2% against linear theory hid).
    if not abs(error) < 0.02:
        fail(f"period {T:.4f} s differs from second-order theory {T2:.4f} s by {100 * error:+.2f}% (>= 2%)")
    drift = targets.kernel_sum_drift(directory)
    print(f"standing wave: interior mean kernel sum {drift['first']:.4f} -> {drift['last']:.4f} at "
          f"t = {drift['time']:g} s ({100 * drift['drift']:+.3f}%)")
    # 0.5%: the ISPH-core issue's target for the interior kernel sum (the fluid's volume held). Without a volume
    # term in the pressure equation it grew 1.9% in 6 s at this spacing (the review, dx = 0.02 m); measured
    # 2026-12-22: +0.06% over 3.5 s here, +0.04% over 11.5 s at dx = 0.01 m (docs/validation.md).
    if not abs(drift["drift"]) < 0.005:
        fail(f"the interior mean kernel sum drifts {100 * drift['drift']:+.3f}% (tolerance 0.5%)")


def check_hydrostatic(directory, depth):
    files = isph_io.frame_files(directory)
    dx = isph_io.config_number(directory, "particle_spacing")
    first = isph_io.load_frame(files[0])
    last = isph_io.load_frame(files[-1])
    m = hydrostatic.measure(last, first, dx, depth)
    print(f"hydrostatic: t = {m['time']:g} s: pressure L2 error {100 * m['l2']:.3f}% (first-order offset "
          f"{100 * hydrostatic.first_order_offset(dx, depth):.3f}%), max speed {m['max_speed_ratio']:.2e} sqrt(g H), "
          f"mean drift {m['mean_drift']:.2e} dx, max drift {m['max_drift']:.2e} dx")
    # 0.2%: the ISPH-core issue's target (the validation issue asked for 1%). With p = 0 on the top particle row the
    # error was the first-order offset (dx/2) sqrt(3)/H (0.87% at dx = 5 mm, H = 0.5 m; printed above as the
    # reference), which 1% let through; the surface particles now carry the pressure of their depth below the
    # interface (docs/theory.md) and the error is round-off (measured 2026-12-22: 1e-9 after 10 s, also in the full
    # 1 m tank of tools/validate).
    if not m["l2"] < 0.002:
        fail(f"pressure L2 error {100 * m['l2']:.3f}% >= 0.2%")
    # 1e-3 sqrt(g H): the tolerance on the largest speed of water at rest.
    if not m["max_speed_ratio"] < 1e-3:
        fail(f"max speed {m['max_speed_ratio']:.2e} sqrt(g H) >= 1e-3 sqrt(g H)")
    # 0.1 dx: the tolerance on the mean particle drift.
    if not m["mean_drift"] < 0.1:
        fail(f"mean particle drift {m['mean_drift']:.3e} dx >= 0.1 dx")


def last_period_level(directory, p=waves.PROGRESSIVE):
    """The mean water level over the run's last linear period, minus the still depth (m)."""
    g = isph_io.gauges(directory)
    t = g["time"]
    # Linear theory's period (the same relation for a standing and a progressive wave of this k).
    period = reference.standing_wave_period(waves.G, 2 * np.pi / p["wavelength"], p["depth"])
    last = t >= t[-1] - period
    # The eight gauges stand an eighth of a wavelength apart over one period: their mean is the mean level of the
    # box (the wave and its harmonics up to the 7th average out).
    return float(np.mean([np.mean(g[name][last]) for name in p["gauges"]])) - p["depth"]


def check_progressive_level(directories, p=waves.PROGRESSIVE):
    dx = isph_io.config_number(directories[0], "particle_spacing")
    levels = [last_period_level(d, p) for d in directories]
    level = float(np.mean(levels))
    print("progressive wave: mean level over the last period " + ", ".join(f"{v / dx:+.3f}" for v in levels)
          + f" dx in the {len(levels)} runs, mean {1e3 * level:+.2f} mm = {level / dx:+.3f} dx")
    # 0.1 dx: the fluid's volume is constant and a periodic box has no set-down, so the mean level stays at the
    # still depth; the gauge reads a layer within 0.011 dx (tests/test_wave_gauges.cpp) and the carved initial
    # surface holds the case's volume to one particle over the box. The defect this guards against, the surface
    # layer compacting with no density-invariance source in the surface band (`pressure_solver.surface_band:
    # none`, the default), sinks the level by 0.33 dx (mean over the run after 1 s, measured 2026-12-22); the
    # ctest runs with `compression`. One run's last period is not enough: the level rises and falls by about a
    # millimetre (0.06 dx) from period to period, and the run's round-off members (the PPE tolerance 1.5% and 3%
    # looser, as in tools/validation/runs.py) read -0.106, -0.068 and -0.019 dx (2026-12-22), so the mean of the
    # three decides, as the validation's targets do.
    if not abs(level) < 0.1 * dx:
        fail(f"mean level {1e3 * level:+.2f} mm is {level / dx:+.3f} dx from the still depth (tolerance 0.1 dx)")


if __name__ == "__main__":
    what = sys.argv[1]
    if what == "channel":
        check_channel(sys.argv[3], sys.argv[2], [float(t) for t in sys.argv[5:]], float(sys.argv[4]))
    elif what == "standing_wave":
        check_standing_wave(sys.argv[2])
    elif what == "hydrostatic":
        check_hydrostatic(sys.argv[2], float(sys.argv[3]))
    elif what == "progressive_level":
        check_progressive_level(sys.argv[2:])
    else:
        sys.exit(f"unknown check {what}")
