#!/usr/bin/env bash
# Nothing lost (docs/usage.md): a refused run leaves its output directory exactly as it was. A tiny case is run into
# DIR (and, for isph compare, into DIR/compare/isph and DIR/compare/wcsph); every file's name, type, size, mode,
# modification time and SHA-256 is recorded; then each refused command below is run into the same directory and
# must exit with status 2, a one-line message, and leave the record unchanged. One command per class: a case
# error, a command-line error, a PETSc option error (rejected by PETSc, or accepted by PETSc but senseless), and a
# case whose memory estimate is refused.
#   refused_keeps_output.sh ISPH WORKDIR
set -uo pipefail
isph=$1 work=$2
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work"; mkdir -p "$work"; cd "$work" || exit 1
failures=0

grep -v "^#" "$here/tiny.yaml" > tiny.yaml  # without its comment, so that line numbers below are the case's
printf 'name: tiny\n---\nname: second\n' > two_documents.yaml

snapshot() {  # snapshot DIR: one line per file and directory, with its checksum
  (cd "$1" && find . -printf '%p %y %s %m %T@\n' | sort && find . -type f -print0 | sort -z | xargs -0 sha256sum)
}

run_ok() {
  if ! "$isph" "$@" > /dev/null 2> run.err; then echo "FAIL: the setup run failed: $*"; cat run.err; exit 1; fi
}
run_ok run tiny.yaml --out run
run_ok run tiny.yaml --out cmp/compare/isph
run_ok run tiny.yaml --out cmp/compare/wcsph --set scheme=wcsph
for d in run cmp; do
  [ -n "$(ls "$d"/frames "$d"/compare/isph/frames 2>/dev/null | grep '\.h5$')" ] || { echo "FAIL: no frames in $d"; exit 1; }
done
snapshot run > run.before
snapshot cmp > cmp.before

# refused DIR PATTERN ARGS...: `isph ARGS` exits 2 with a one-line message matching PATTERN, and DIR is unchanged.
refused() {
  local dir=$1 pattern=$2; shift 2
  "$isph" "$@" > refused.out 2> refused.err
  local status=$? problem=""
  [ "$status" -eq 2 ] || problem="exit status $status, expected 2"
  grep -Eq -- "$pattern" refused.err || problem="${problem:+$problem; }stderr does not match '$pattern'"
  [ "$(grep -vc '^$' refused.err)" -eq 1 ] || problem="${problem:+$problem; }stderr is not one line"
  snapshot "$dir" > "$dir.after"
  cmp -s "$dir.before" "$dir.after" || problem="${problem:+$problem; }$dir changed: $(diff "$dir.before" "$dir.after" | head -5)"
  if [ -n "$problem" ]; then
    echo "FAIL isph $*: $problem"; cat refused.err; failures=$((failures + 1))
  else
    echo "ok   isph $*: $(head -c 160 refused.err)"
  fi
}

# A case error.
refused run "key 'particle_spacing': value -1 must be positive" run tiny.yaml --out run --set particle_spacing=-1
refused run "two_documents.yaml:2: a second YAML document" run two_documents.yaml --out run
# A command-line error.
refused run "unknown option '--frobnicate'" run tiny.yaml --out run --frobnicate
refused run "unexpected argument 'B.yaml'" run tiny.yaml B.yaml --out run
refused run "--set geometry.7.max: index 7 is past the end" run tiny.yaml --out run "--set" "geometry.7.max=[1,1]"
# A PETSc option error: rejected by PETSc (a type, a number, a missing value, an error only the set-up shows) ...
refused run "PETSc option -ppe_ksp_type nonsense: PETSc says: Unable to find requested KSP type nonsense" \
  run tiny.yaml --out run -ppe_ksp_type nonsense
refused run "PETSc option -ppe_pc_type nonsense: PETSc says: Unable to find requested PC type nonsense" \
  run tiny.yaml --out run -ppe_pc_type nonsense
refused run "PETSc option -ppe_ksp_rtol abc: PETSc says: Input string abc has no numeric value" \
  run tiny.yaml --out run -ppe_ksp_rtol abc
refused run "PETSc option -ppe_ksp_type \(given without a value\)" run tiny.yaml --out run -ppe_ksp_type
refused run "PETSc option -ppe_pc_type fieldsplit" run tiny.yaml --out run -ppe_pc_type fieldsplit
# ... or accepted by PETSc but senseless: refused with the range of the case key it overrides.
refused run "PETSc option -ppe_ksp_rtol -1: expected a value in \[1e-15, 0.1\], the range of pressure_solver.rtol" \
  run tiny.yaml --out run -ppe_ksp_rtol -1
refused run "PETSc option -ppe_ksp_max_it 0: expected an integer in \[1, 1000000\]" run tiny.yaml --out run -ppe_ksp_max_it 0
# The same for the WCSPH scheme, which has no pressure solver (the options are checked all the same).
refused run "PETSc option -ppe_ksp_type nonsense" run tiny.yaml --out run --set scheme=wcsph -ppe_ksp_type nonsense
# A case whose memory estimate is refused.
refused run "key 'domain': the domain .* cells" run tiny.yaml --out run "--set" "domain={min: [-1e6, -1e6], max: [1e6, 1e6]}"
# isph compare: both of its directories stay as they were.
refused cmp "PETSc option -ppe_ksp_type nonsense" compare tiny.yaml --out cmp -ppe_ksp_type nonsense
refused cmp "key 'particle_spacing': value 0 must be positive" compare tiny.yaml --out cmp --set particle_spacing=0

if [ "$failures" -ne 0 ]; then echo "$failures refused run(s) changed their output directory or were not refused"; exit 1; fi
echo "every refused run left its output directory byte for byte as it was"
