#!/usr/bin/env bash
# Hostile input (docs/usage.md, "Limits"): every input below is refused with exit status 2, a message that matches,
# fits on one short line, and comes quickly from a process that stayed small. One line of the table per class of
# the hostile-input issue; the large inputs are generated here, so the repository stays small.
#   hostile_input.sh ISPH WORKDIR
# The limits: 10 s and 300 MB per refusal (a refusal takes about a second, and a tiny run of isph 40 MB; before the
# limits, the gravity list below took 70 s and 4.7 GB), and 400 bytes of stderr (the longest message here is about
# 350 bytes, the domain estimate; before, a long name was echoed in full).
set -uo pipefail
isph=$1 work=$2
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work"; mkdir -p "$work"; cd "$work" || exit 1
max_seconds=10 max_kb=300000 max_stderr=400
failures=0

grep -v "^#" "$here/tiny.yaml" > tiny.yaml  # without its comment, so that line numbers below are the case's
with() { sed "$1" tiny.yaml; }  # with SED_EXPRESSION: the tiny case, edited

# expect NAME PATTERN ARGS...: `isph ARGS` exits 2 within the limits with stderr matching PATTERN (grep -E).
expect() {
  local name=$1 pattern=$2; shift 2
  rm -rf out
  /usr/bin/time -o time.txt -f "%e %M" timeout -k 5 60 "$isph" "$@" > stdout.txt 2> stderr.txt
  local status=$? seconds kb bytes
  read -r seconds kb < <(tail -1 time.txt)
  bytes=$(wc -c < stderr.txt)
  local problem=""
  [ "$status" -eq 2 ] || problem="exit status $status, expected 2"
  grep -Eq -- "$pattern" stderr.txt || problem="${problem:+$problem; }stderr does not match '$pattern'"
  [ "$bytes" -le "$max_stderr" ] || problem="${problem:+$problem; }stderr is $bytes bytes (limit $max_stderr)"
  awk -v s="$seconds" -v m="$max_seconds" 'BEGIN { exit !(s <= m) }' || problem="${problem:+$problem; }took $seconds s"
  [ "$kb" -le "$max_kb" ] || problem="${problem:+$problem; }used $kb KB"
  [ ! -e out ] || problem="${problem:+$problem; }created the output directory"
  if [ -n "$problem" ]; then
    echo "FAIL $name: $problem"; head -c 600 stderr.txt; echo
    failures=$((failures + 1))
  else
    echo "ok   $name: ${seconds} s, ${kb} KB: $(head -c 200 stderr.txt)"
  fi
}

py() { /usr/bin/python3 -c "$1"; }

# --- Numbers read exactly -------------------------------------------------------------------------------------
with 's/^particle_spacing/dimension: 4294967298\nparticle_spacing/' > dimension.yaml
expect dimension "dimension.yaml:2: key 'dimension': value 4294967298 is outside the accepted range \[2, 3\]" \
  run dimension.yaml --out out
with 's/max: \[0.5, 0.5\]}/max: [0.5, 0.5], layers: 4294967299}/' > layers.yaml
expect layers "key 'geometry.0.layers': value 4294967299 is outside the accepted range \[0, 20\]" run layers.yaml --out out
expect reuse_preconditioner "key 'pressure_solver.reuse_preconditioner': value 4294967301 is outside the accepted range" \
  run tiny.yaml --out out --set pressure_solver.reuse_preconditioner=4294967301
expect reorder_interval "key 'neighbours.reorder_interval': value 4294967296 is outside the accepted range \[0, 2147483647\]" \
  run tiny.yaml --out out --set neighbours.reorder_interval=4294967296
expect max_iterations "key 'pressure_solver.max_iterations': value 4294967297 is outside the accepted range \[1, 1000000\]" \
  run tiny.yaml --out out --set pressure_solver.max_iterations=4294967297
expect set_dimension "--set dimension: key 'dimension': value 4294967298 is outside" \
  run tiny.yaml --out out --set dimension=4294967298
expect integer_past_64_bits "value 99999999999999999999 is outside the accepted range" \
  run tiny.yaml --out out --set dimension=99999999999999999999
expect set_index_past_64_bits "--set geometry.99999999999999999999.max: index 99999999999999999999 is past the end of a list of 2" \
  run tiny.yaml --out out "--set" "geometry.99999999999999999999.max=[1,1]"
with 's/max: \[0.5, 0.5\]}/max: [0.5, 0.5], motion: {type: time_series, file: series.csv}}/' > series.yaml
printf 'time,dx,dy\n0,0,0\n0.01abc,0,0\n1,0,0\n' > series.csv
expect series_trailing_text "series.csv:3: '0.01abc' is not a number" run series.yaml --out out
printf 'time,dx,dy\n0,0,0\n0x1p-4,0,0\n1,0,0\n' > series.csv
expect series_hex "series.csv:3: '0x1p-4' is not a number" run series.yaml --out out
with 's/end: 0.02/end: 0x10/' > hex.yaml
expect case_hex "hex.yaml:3: key 'time.end': value '0x10' is not a number" run hex.yaml --out out

# --- Bounded cost ---------------------------------------------------------------------------------------------
py "print(open('tiny.yaml').read() + 'gravity: [' + ', '.join(['0'] * 10**7) + ']')" > gravity_30MB.yaml
expect gravity_30MB "gravity_30MB.yaml: the case file is larger than the limit of 1 MiB" run gravity_30MB.yaml --out out
py "print(open('tiny.yaml').read() + 'gravity: [' + ', '.join(['0'] * 300000) + ']')" > gravity_900kB.yaml
expect gravity_900kB "gravity_900kB.yaml:9: key 'gravity': a list of more than 3 items" run gravity_900kB.yaml --out out
expect case_dev_zero "/dev/zero: the case file is larger than the limit of 1 MiB" run /dev/zero --out out
sed 's|series.csv|/dev/zero|' series.yaml > series_zero.yaml
expect series_dev_zero "/dev/zero: the time series is larger than the limit of 16 MiB" run series_zero.yaml --out out
# 25 000 probes fill the 1 MiB limit; their names are checked in O(n log n): a duplicate at the end is found fast.
py "
s = open('tiny.yaml').read()
s += ''.join('  - {name: q%d, position: [0.25, 0.1]}\n' % i for i in range(25000))
print(s + '  - {name: q0, position: [0.25, 0.1]}')" > probes.yaml
expect probes_25000 "probes.yaml:[0-9]+: key 'probes.25001.name': 'q0' is used by two probes" run probes.yaml --out out
py "
s = open('tiny.yaml').read()
s += 'gauges:\n' + ''.join('  - {name: g%d, x: 0.25}\n' % i for i in range(30000))
print(s + '  - {name: g0, x: 0.25}')" > gauges.yaml
expect gauges_30000 "key 'gauges.30000.name': 'g0' is used by two gauges" run gauges.yaml --out out
with 's/^particle_spacing: 0.05/particle_spacing: 0.05\ndomain: {min: [-1e6, -1e6], max: [1e6, 1e6]}/' > domain_1e6.yaml
expect domain_1e6 "domain_1e6.yaml:3: key 'domain': the domain .* makes about [0-9.e+]+ cells; with the particles that needs about" \
  run domain_1e6.yaml --out out
with 's/^particle_spacing: 0.05/particle_spacing: 0.05\ndomain: {min: [-1e300, -1e300], max: [1e300, 1e300]}/' > domain_1e300.yaml
expect domain_1e300 "key 'domain': the domain .* makes more than 1e308 cells" run domain_1e300.yaml --out out
# Blocks far apart make a large default domain: refused from the blocks, before their particles are made.
with 's/^probes:/  - {type: wall_box, min: [1e8, 0], max: [100000000.1, 0.1]}\nprobes:/' > far.yaml
expect blocks_far_apart "far.yaml: key 'geometry': the domain .* cells" run far.yaml --out out

# --- Said, not silent -----------------------------------------------------------------------------------------
expect second_case_file "unexpected argument 'B.yaml': isph run takes one case file" run tiny.yaml B.yaml --out out
{ cat tiny.yaml; printf -- '---\nname: other\n'; } > two_documents.yaml
expect second_document "two_documents.yaml:9: a second YAML document starts here" run two_documents.yaml --out out
with 's/^name: tiny/name: !custom tiny/' > tag.yaml
expect tag "tag.yaml:1: tag '!custom' is not part of the case-file schema" run tag.yaml --out out
with 's/^name: tiny/name: ti\xffny/' > utf8.yaml
expect invalid_utf8 "utf8.yaml:1: byte 8 is not valid UTF-8" run utf8.yaml --out out
with 's/{name: p1,/{name: "p\\n1",/' > probe_newline.yaml
expect probe_newline "probe_newline.yaml:8: key 'probes.0.name': 'p\\\\n1' is not a plain name" run probe_newline.yaml --out out
with 's/^name: tiny/name: "ti\\x01ny"/' > name_control.yaml
expect name_control "key 'name': 'ti\\\\x01ny' is not a plain name \(1 to 64 characters" run name_control.yaml --out out
with 's/^name: tiny/name: "ti\\nny"/' > name_newline.yaml
expect name_newline "key 'name': 'ti\\\\nny' is not a plain name" run name_newline.yaml
py "print(open('tiny.yaml').read().replace('name: tiny', 'name: ' + 'a' * 1000000))" > long_name.yaml
expect long_name "key 'name': 'a{40}\.\.\. \(1000000 characters\)' is not a plain name" run long_name.yaml --out out
py "print(open('tiny.yaml').read() + 'extra: ' + '[' * 600 + ']' * 600)" > deep.yaml
expect deep_nesting "deep.yaml:9: nesting deeper than 16 levels" run deep.yaml --out out
expect directory "$work: is a directory, not a case file" run "$work" --out out
{ sed 's/^name: tiny/name: "tiny/' tiny.yaml; for k in $(seq 50); do printf '%0200d\n' 0; done; } > unclosed.yaml
expect unclosed_quote 'unclosed.yaml:1: the quote " opened here is never closed' run unclosed.yaml --out out

if [ "$failures" -ne 0 ]; then echo "$failures hostile input(s) not refused as documented"; exit 1; fi
echo "every hostile input refused with exit status 2, quickly, with a short message"
