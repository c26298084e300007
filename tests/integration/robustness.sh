#!/usr/bin/env bash
# Robustness checks of a whole run (docs/usage.md): restart equivalence, SIGTERM checkpoints, SIGKILL.
#   robustness.sh restart|sigterm|sigkill ISPH PYTHON WORKDIR CASE
set -euo pipefail
what=$1 isph=$2 python=$3 work=$4 case=$5
rm -rf "$work"; mkdir -p "$work"
coarse=(--set particle_spacing=0.02 --set time.output_interval=0.05)
# The frames are read by the one reader of run outputs, tools/validation/isph_io.py.
tools=$(cd "$(dirname "$0")/../../tools" && pwd)

frames_identical() {  # frames_identical DIR_A DIR_B NAME...: every dataset of the named frames bitwise equal
  local a=$1 b=$2; shift 2
  "$python" - "$tools" "$a" "$b" "$@" <<'PY'
import sys
import numpy as np
sys.path.insert(0, sys.argv[1])
from validation import isph_io
a, b = sys.argv[2], sys.argv[3]
for name in sys.argv[4:]:
    (da, aa), (db, ab) = isph_io.raw_frame(f"{a}/frames/{name}"), isph_io.raw_frame(f"{b}/frames/{name}")
    for k in da:
        if not np.array_equal(da[k], db[k]):
            sys.exit(f"FAIL: {name}:{k} differs between the uninterrupted and the restarted run")
    if aa["time"] != ab["time"] or aa["step"] != ab["step"]:
        sys.exit(f"FAIL: {name}: time or step differ")
print("restarted run bitwise identical to the uninterrupted one:", ", ".join(sys.argv[4:]))
PY
}

all_frames_readable() {  # every frame under its final name opens and has complete datasets
  "$python" - "$tools" "$1" <<'PY'
import sys
sys.path.insert(0, sys.argv[1])
from validation import isph_io
try:
    files = isph_io.frame_files(sys.argv[2])
except RuntimeError:
    sys.exit("FAIL: no frames were written before the kill")
for f in files:
    data, _ = isph_io.raw_frame(f, isph_io.FIELDS)  # reads every dataset in full
    for k in isph_io.FIELDS:
        if len(data[k]) != len(data["id"]):
            sys.exit(f"FAIL: {f}:{k} incomplete")
print(f"{len(files)} frames readable after the kill")
PY
}

case "$what" in
restart)
  # Restarting from frame k and running to T gives the same result as the uninterrupted run: bitwise, since a
  # serial run with the same build makes the same floating-point operations in the same order.
  "$isph" run "$case" --out "$work/a" "${coarse[@]}" --set time.end=0.6 > "$work/a.log" 2>&1
  "$isph" run "$case" --out "$work/b" "${coarse[@]}" --set time.end=0.3 > "$work/b.log" 2>&1
  "$isph" run "$case" --restart "$work/b" "${coarse[@]}" --set time.end=0.6 > "$work/b2.log" 2>&1
  grep -q "restarted from .*frame_000006.h5" "$work/b2.log" || { echo "FAIL: not restarted from frame 6"; cat "$work/b2.log"; exit 1; }
  frames_identical "$work/a" "$work/b" frame_000006.h5 frame_000009.h5 frame_000012.h5
  cmp "$work/a/probes.csv" "$work/b/probes.csv" && echo "probes.csv identical"
  # A log.csv with other columns (written by another version) is not continued with rows that do not match it:
  # the restart stops with the file named, and leaves the frames as they were.
  cp -r "$work/b" "$work/c"
  sed -i '1s/,kinetic_energy,potential_energy$//' "$work/c/log.csv"
  if "$isph" run "$case" --restart "$work/c" "${coarse[@]}" --set time.end=0.7 > "$work/c.log" 2>&1; then
    echo "FAIL: a restart continued a log.csv with other columns"; exit 1
  fi
  grep -q "log.csv: its columns" "$work/c.log" || { echo "FAIL: no message naming log.csv"; cat "$work/c.log"; exit 1; }
  frames_identical "$work/a" "$work/c" frame_000012.h5
  echo "a restart onto a log.csv with other columns was refused, naming the file"
  ;;
sigterm)
  # SIGTERM: the run finishes its step, writes a checkpoint and exits with status 4; a restart completes.
  "$isph" run "$case" --out "$work/s" --set particle_spacing=0.01 --set time.end=3.0 > "$work/s.log" 2>&1 &
  pid=$!
  for _ in $(seq 1 600); do [ -e "$work/s/frames/frame_000002.h5" ] && break; sleep 0.1; done
  kill -TERM "$pid"
  set +e; wait "$pid"; status=$?; set -e
  [ "$status" -eq 4 ] || { echo "FAIL: exit status $status after SIGTERM, expected 4"; tail "$work/s.log"; exit 1; }
  grep -q "continue with: isph run .* --restart $work/s" "$work/s.log" || { echo "FAIL: no restart hint"; exit 1; }
  ls "$work/s/frames/"checkpoint_*.h5 > /dev/null
  "$isph" run "$case" --restart "$work/s" --set particle_spacing=0.01 --set time.end=0.3 > "$work/s2.log" 2>&1
  grep -q "restarted from .*checkpoint_" "$work/s2.log" || { echo "FAIL: not restarted from the checkpoint"; exit 1; }
  echo "SIGTERM gave status 4 and a checkpoint; the restart from it completed"
  ;;
sigkill)
  # SIGKILL at an arbitrary moment leaves every finished frame readable and --restart working.
  "$isph" run "$case" --out "$work/k" --set particle_spacing=0.01 --set time.end=3.0 > "$work/k.log" 2>&1 &
  pid=$!
  for _ in $(seq 1 600); do [ -e "$work/k/frames/frame_000003.h5" ] && break; sleep 0.1; done
  sleep 0.3
  kill -KILL "$pid"; wait "$pid" || true
  all_frames_readable "$work/k"
  "$isph" run "$case" --restart "$work/k" --set particle_spacing=0.01 --set time.end=0.25 > "$work/k2.log" 2>&1
  grep -q "restarted from" "$work/k2.log" && echo "restart after SIGKILL completed"
  ;;
esac
