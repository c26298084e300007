"""The fluid's mechanical energy, from frames and from log.csv (docs/output.md, `kinetic_energy`,
`potential_energy`): K = sum m |u|^2 / 2 and P = -sum m g . r over the fluid particles, in J (2D: J per metre)."""
import numpy as np

from validation import isph_io


def fluid_energy(directory, frame):
    """(K, P) of a frame's fluid (a frame loaded with its `mass`), as log.csv defines them."""
    fluid = frame["kind"] == 0
    m, u, r = frame["mass"][fluid], frame["velocity"][fluid], frame["position"][fluid]
    g = np.array(isph_io.config_value(directory, "gravity"), dtype=float)
    return 0.5 * np.sum(m * np.sum(u * u, axis=1)), -np.sum(m * (r @ g))


def energy_budget(directory):
    """The run's energy: at the start (the first frame), at the end and its largest excess over the start (the last
    two from log.csv), and the potential energy released (start minus the lowest P of the run), in J; None for a
    run whose log.csv has no energy columns (written before they existed)."""
    log = isph_io.log(directory)
    if "kinetic_energy" not in log:
        return None
    first = isph_io.load_frame(isph_io.frame_files(directory)[0], isph_io.FIELDS + ("mass",))
    k0, p0 = fluid_energy(directory, first)
    energy = log["kinetic_energy"] + log["potential_energy"]
    return {"start_j": float(k0 + p0), "end_j": float(energy[-1]), "max_excess_j": float(energy.max() - (k0 + p0)),
            "released_j": float(p0 - min(p0, log["potential_energy"].min()))}
