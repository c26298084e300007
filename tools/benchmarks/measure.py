"""Running a process and measuring it: wall and CPU time, peak RSS and the load that other processes put on the
machine meanwhile; and what PETSc prints (-log_view, -ksp_view_mat ::ascii_info)."""
import os
import re
import subprocess
import time


def cpu_busy_seconds():
    """Busy CPU seconds of the whole machine since boot (all cores), from /proc/stat."""
    with open("/proc/stat") as f:
        fields = [int(x) for x in f.readline().split()[1:]]
    idle = fields[3] + (fields[4] if len(fields) > 4 else 0)
    # guest time is already counted in user
    busy = sum(fields[:8]) - idle if len(fields) >= 8 else sum(fields) - idle
    return busy / os.sysconf("SC_CLK_TCK")


def run_measured(cmd, env, stdout_path, stderr_path, cwd=None):
    """Run cmd, return wall seconds, the process's peak RSS (bytes), its CPU seconds, the exit status and the
    CPU load (in cores) that other processes put on the machine meanwhile."""
    busy0 = cpu_busy_seconds()
    t0 = time.monotonic()
    with open(stdout_path, "w") as out, open(stderr_path, "w") as err:
        p = subprocess.Popen(cmd, env=env, stdout=out, stderr=err, cwd=cwd)
        _, status, ru = os.wait4(p.pid, 0)
    wall = time.monotonic() - t0
    busy = cpu_busy_seconds() - busy0
    p.returncode = os.waitstatus_to_exitcode(status)
    cpu = ru.ru_utime + ru.ru_stime
    return {
        "wall_seconds": wall,
        "peak_rss_bytes": ru.ru_maxrss * 1024,
        "cpu_seconds": cpu,
        "returncode": p.returncode,
        "other_load_cores": max(0.0, (busy - cpu) / wall) if wall > 0 else 0.0,
    }

LOG_VIEW_EVENT = re.compile(r"^(\S+)\s+(\d+)\s+\S+\s+([0-9.eE+-]+)\s+")


def parse_log_view(text):
    """Event -> (count, max time) from PETSc's -log_view table (the first occurrence of each event)."""
    events = {}
    in_table = False
    for line in text.splitlines():
        if line.startswith("Event                Count"):
            in_table = True
            continue
        if in_table:
            if line.startswith("Memory usage") or line.startswith("Object Type"):
                break
            m = LOG_VIEW_EVENT.match(line)
            if m and m.group(1) not in events:
                try:
                    events[m.group(1)] = (int(m.group(2)), float(m.group(3)))
                except ValueError:
                    pass
    return events


MAT_INFO = re.compile(r"rows=(\d+), cols=\d+\s*\n\s*total: nonzeros=(\d+)")


def parse_mat_info(text):
    """(rows, nonzeros) of every matrix -ppe_ksp_view_mat ::ascii_info printed, in order."""
    return [(int(r), int(n)) for r, n in MAT_INFO.findall(text)]
