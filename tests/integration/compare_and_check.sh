#!/usr/bin/env bash
# compare_and_check.sh ISPH PYTHON CHECK_SCRIPT OUT_DIR CASE [isph args...]
# Run `isph compare CASE --out OUT_DIR ...`, then check what it wrote under OUT_DIR/compare/.
set -euo pipefail
isph=$1 python=$2 script=$3 out=$4 case=$5
shift 5
rm -rf "$out"
"$isph" compare "$case" --out "$out" "$@" > "$out.log" 2>&1 || { tail -30 "$out.log"; exit 1; }
"$python" "$script" "$out/compare" "$out.log"
