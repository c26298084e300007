"""Reading an isph output directory (the contract of docs/output.md): the one reader of run outputs that every
script in tools/ and tests/integration/ uses, so that a change of the output format is made in one place.

  frames            frame_files, raw_frame, load_frame, frame_times, frame_at, nearest_frame, frame_schema
  CSV files         read_csv, read_csv_rows, probes, gauges, forces, log, log_rows
  summary.json      summary
  config.yaml       config, config_value, config_number, motion, motion_value

h5py is imported only by the frame readers: tools/bench reads the CSV and JSON files of runs that write no
frames, and needs nothing but numpy and PyYAML.
"""
import csv
import glob
import json
import os

import numpy as np

FIELDS = ("position", "velocity", "pressure", "density", "kind", "free_surface", "id")

# ---------------------------------------------------------------------------------------------------------------
# Frames


def frame_files(directory):
    """The regular frames of a run in time order (six-digit names sort in time order; failed_*.h5 excluded)."""
    files = sorted(glob.glob(os.path.join(directory, "frames", "frame_*.h5")))
    if not files:
        raise RuntimeError(f"no frames in {directory}/frames")
    return files


def raw_frame(path, fields=None):
    """(datasets, attributes) of one frame file as written, rows in file order: `fields` names the datasets to
    read (default: every dataset in the file). For checks of the file itself (schema, bitwise equality)."""
    import h5py
    with h5py.File(path, "r") as f:
        data = {name: f[name][:] for name in (fields or list(f))}
        attrs = {name: f.attrs[name] for name in f.attrs}
    return data, attrs


def load_frame(path, fields=FIELDS):
    """One frame as a dict of arrays, rows sorted by particle id (so row k is the same particle in every frame),
    with the root attributes time, step and dimension."""
    data, attrs = raw_frame(path, tuple(fields) + (() if "id" in fields else ("id",)))
    order = np.argsort(data["id"])
    frame = {name: data[name][order] for name in fields}
    frame["time"] = float(attrs["time"])
    frame["step"] = int(attrs["step"])
    frame["dimension"] = int(attrs["dimension"])
    return frame


def frame_schema(path):
    """{dataset: (shape, dtype)} of a frame file, without reading the datasets, and its root attributes as numpy
    values (their .dtype is the type written)."""
    import h5py
    with h5py.File(path, "r") as f:
        return ({name: (f[name].shape, f[name].dtype) for name in f},
                {name: np.asarray(f.attrs[name]) for name in f.attrs})


def frame_times(directory):
    """The time attribute of every frame of frame_files(directory), in the same order."""
    import h5py
    times = []
    for path in frame_files(directory):
        with h5py.File(path, "r") as f:
            times.append(float(f.attrs["time"]))
    return np.array(times)


def nearest_frame(directory, time):
    """The path of the frame whose time is closest to `time` (the first of two equally close)."""
    return frame_files(directory)[int(np.argmin(np.abs(frame_times(directory) - time)))]


def frame_at(directory, time, tolerance=1e-9):
    """The frame written at `time` (frames land exactly on output times, docs/case-files.md#time)."""
    files = frame_files(directory)
    times = frame_times(directory)
    k = int(np.argmin(np.abs(times - time)))
    if abs(times[k] - time) > tolerance * max(1.0, abs(time)):
        raise RuntimeError(f"{directory}: no frame at t = {time} (nearest {times[k]})")
    return load_frame(files[k])


# ---------------------------------------------------------------------------------------------------------------
# CSV files: probes.csv, gauges.csv, forces.csv, log.csv (a header line, then one row of numbers per sample)


def _read_table(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header = rows[0]
    # Blank lines are skipped, and reshape makes a file with a header and no rows yet (a run stopped at once)
    # give empty columns rather than an error.
    return header, np.array([r for r in rows[1:] if r], dtype=float).reshape(-1, len(header))


def read_csv(path):
    """A CSV file of isph as a dict of float arrays by column name, in the order of the header."""
    header, data = _read_table(path)
    return {name: data[:, k] for k, name in enumerate(header)}


def read_csv_rows(path):
    """A CSV file of isph as a list of rows, each a dict of floats by column name."""
    header, data = _read_table(path)
    return [dict(zip(header, row)) for row in data.tolist()]


def probes(directory):
    return read_csv(os.path.join(directory, "probes.csv"))


def gauges(directory):
    return read_csv(os.path.join(directory, "gauges.csv"))


def forces(directory):
    return read_csv(os.path.join(directory, "forces.csv"))


def log(directory):
    return read_csv(os.path.join(directory, "log.csv"))


def log_rows(directory):
    """log.csv as one dict per time step."""
    return read_csv_rows(os.path.join(directory, "log.csv"))


# ---------------------------------------------------------------------------------------------------------------
# summary.json and config.yaml


def summary(directory):
    with open(os.path.join(directory, "summary.json")) as f:
        return json.load(f)


def optional_json(directory, name):
    """The JSON file `name` in `directory` as a dict, or None if `directory` is empty or the file is missing (an
    optional input of a report, such as an `isph compare` metrics.json)."""
    path = os.path.join(directory, name) if directory else ""
    if not path or not os.path.exists(path):
        return None
    with open(path) as f:
        return json.load(f)


def config(directory):
    """The resolved configuration config.yaml (docs/case-files.md#the-resolved-configuration-configyaml) as
    nested dicts and lists. isph writes numbers such as 1e-06 without a decimal point, which YAML 1.1 (PyYAML)
    reads as strings: config_number converts them."""
    import yaml
    with open(os.path.join(directory, "config.yaml")) as f:
        return yaml.safe_load(f)


_MISSING = object()


def config_value(directory, key, default=_MISSING):
    """A value of config.yaml by dotted key, list entries by index: "particle_spacing", "fluid.density",
    "geometry.0.motion.wave_height". Without a default, a missing key is an error."""
    value = config(directory)
    for part in key.split("."):
        try:
            value = value[int(part)] if isinstance(value, list) else value[part]
        except (KeyError, IndexError, ValueError, TypeError):
            if default is _MISSING:
                raise RuntimeError(f"{directory}/config.yaml has no '{key}'") from None
            return default
    return value


def config_number(directory, key, default=_MISSING):
    """A number of config.yaml by dotted key (see config_value), e.g. particle_spacing."""
    return float(config_value(directory, key, default))


def motion(directory, block=0):
    """The `motion` mapping of the block-th geometry block that has one (the paddle, the tank), so that a --set
    override is what the analysis uses."""
    moving = [b["motion"] for b in config_value(directory, "geometry") if "motion" in b]
    if block >= len(moving):
        raise RuntimeError(f"{directory}/config.yaml: no moving block {block}")
    return moving[block]


def motion_value(directory, key, block=0):
    """A number of motion(directory, block), e.g. wave_height."""
    values = motion(directory, block)
    if key not in values:
        raise RuntimeError(f"{directory}/config.yaml: no motion key '{key}'")
    return float(values[key])
