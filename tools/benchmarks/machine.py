"""The machine and the build a measurement ran on, the time stamps, and the JSON files the benchmarks write."""
import datetime
import hashlib
import json
import os
import platform
import re
import subprocess

from . import ROOT


def now():
    return datetime.datetime.now().astimezone().isoformat(timespec="seconds")


def write_json(path, obj):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        json.dump(obj, f, indent=2)
        f.write("\n")
    os.replace(tmp, path)


def meminfo():
    out = {}
    with open("/proc/meminfo") as f:
        for line in f:
            k, v = line.split(":", 1)
            out[k] = int(v.split()[0]) * 1024
    return out


def machine_info():
    cpu = "unknown"
    with open("/proc/cpuinfo") as f:
        for line in f:
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    osname = platform.platform()
    try:
        with open("/etc/os-release") as f:
            for line in f:
                if line.startswith("PRETTY_NAME="):
                    osname = line.split("=", 1)[1].strip().strip('"')
    except OSError:
        pass
    return {"cpu": cpu, "cores": os.cpu_count(), "memory_bytes": meminfo().get("MemTotal", 0), "os": osname,
            "kernel": platform.release(), "hostname": platform.node()}


def command_output(cmd):
    try:
        return subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT).stdout.strip()
    except OSError:
        return ""


def build_info(isph):
    cache = {}
    try:
        with open(os.path.join(ROOT, "build", "CMakeCache.txt")) as f:
            for line in f:
                m = re.match(r"^([A-Za-z_]+):[A-Z]+=(.*)$", line.strip())
                if m:
                    cache[m.group(1)] = m.group(2)
    except OSError:
        pass
    hypre = ""
    for d in ("/usr/include/hypre", "/usr/include"):
        p = os.path.join(d, "HYPRE_config.h")
        if os.path.exists(p):
            with open(p) as f:
                m = re.search(r'HYPRE_RELEASE_VERSION\s+"([^"]+)"', f.read())
                hypre = m.group(1) if m else ""
            break
    with open(isph, "rb") as f:
        sha = hashlib.sha256(f.read()).hexdigest()
    dirty = command_output(["git", "status", "--porcelain", "--", "src", "solvers", "CMakeLists.txt"])
    return {
        "isph_version": command_output([isph, "--version"]),
        "git_commit": command_output(["git", "rev-parse", "HEAD"]),
        "git_describe": command_output(["git", "describe", "--always", "--dirty"]),
        "modified_sources": [l[3:] for l in dirty.splitlines()],
        "isph_sha256": sha,
        "build_type": cache.get("CMAKE_BUILD_TYPE", ""),
        "compiler": command_output([cache.get("CMAKE_CXX_COMPILER", "c++"), "--version"]).splitlines()[0]
        if cache.get("CMAKE_CXX_COMPILER") else "",
        "petsc": command_output(["pkg-config", "--modversion", "PETSc"]),
        "hypre": hypre,
    }
