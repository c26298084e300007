"""Reading an isph output directory (the contract of docs/output.md)."""
import csv
import glob
import json
import os

import h5py
import numpy as np

FIELDS = ("position", "velocity", "pressure", "density", "kind", "free_surface", "id")


def frame_files(directory):
    """The regular frames of a run in time order (six-digit names sort in time order; failed_*.h5 excluded)."""
    files = sorted(glob.glob(os.path.join(directory, "frames", "frame_*.h5")))
    if not files:
        raise RuntimeError(f"no frames in {directory}/frames")
    return files


def load_frame(path):
    """One frame as a dict of arrays, rows sorted by particle id (so row k is the same particle in every frame)."""
    with h5py.File(path, "r") as f:
        order = np.argsort(f["id"][:])
        frame = {name: f[name][:][order] for name in FIELDS}
        frame["time"] = float(f.attrs["time"])
        frame["step"] = int(f.attrs["step"])
    return frame


def frame_times(directory):
    times = []
    for path in frame_files(directory):
        with h5py.File(path, "r") as f:
            times.append(float(f.attrs["time"]))
    return np.array(times)


def frame_at(directory, time, tolerance=1e-9):
    """The frame written at `time` (frames land exactly on output times, docs/case-files.md#time)."""
    files = frame_files(directory)
    times = frame_times(directory)
    k = int(np.argmin(np.abs(times - time)))
    if abs(times[k] - time) > tolerance * max(1.0, abs(time)):
        raise RuntimeError(f"{directory}: no frame at t = {time} (nearest {times[k]})")
    return load_frame(files[k])


def read_csv(path):
    """A CSV file of isph (gauges.csv, probes.csv, log.csv) as a dict of float arrays by column name."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, data = rows[0], np.array(rows[1:], dtype=float)
    return {name: data[:, k] for k, name in enumerate(header)}


def summary(directory):
    with open(os.path.join(directory, "summary.json")) as f:
        return json.load(f)


def config_number(directory, key):
    """A top-level number of the resolved configuration config.yaml (written one `key: value` per line,
    docs/case-files.md#the-resolved-configuration-configyaml), e.g. particle_spacing."""
    with open(os.path.join(directory, "config.yaml")) as f:
        for line in f:
            if line.startswith(key + ":"):
                return float(line.split(":", 1)[1])
    raise RuntimeError(f"{directory}/config.yaml has no top-level '{key}'")
