#!/usr/bin/env bash
# Runs the libFuzzer targets (tests/fuzz/, one per reader) for SECONDS each (default 30), every
# one over a copy of its seed corpus (tests/fuzz/corpus/TARGET: libFuzzer adds what it finds to
# the copy, never to the repository), and prints a table of execs and coverage per target.
# Fails when any target crashed, leaked, timed out or ran out of memory; the input that did it
# is kept and named.
#   scripts/fuzz.sh [SECONDS] [TARGET...]     (targets: all in tests/fuzz by default)
# Builds ./build-sanitize first (scripts/sanitize.sh --build-only); SHR_FUZZ_NO_BUILD=1 takes it
# as it is. SHR_FUZZ_FLAGS adds libFuzzer flags (a long run that goes on past what it finds:
# "-fork=1 -ignore_crashes=1 -ignore_ooms=1 -ignore_timeouts=1").
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-30}
[[ $seconds =~ ^[1-9][0-9]*$ ]] || { echo "fuzz.sh: SECONDS must be a positive whole number, not '$seconds'" >&2; exit 2; }
shift $(($# ? 1 : 0))
targets=("$@")
if ((${#targets[@]} == 0)); then
  for f in tests/fuzz/*_fuzz.cpp; do t=${f##*/}; targets+=("${t%_fuzz.cpp}"); done
fi
for t in "${targets[@]}"; do
  [[ -f tests/fuzz/${t}_fuzz.cpp ]] || { echo "fuzz.sh: no target '$t' (tests/fuzz/${t}_fuzz.cpp)" >&2; exit 2; }
done
build=build-sanitize   # CMakePresets.json's asan
if [[ ${SHR_FUZZ_NO_BUILD:-0} != 1 ]]; then
  scripts/sanitize.sh --build-only "${targets[@]/%/_fuzz}"
fi

# Per input: -timeout seconds (a hang is a finding) and -rss_limit_mb (so is an allocation of
# gigabytes, which libFuzzer's malloc limit catches at the call); leaks are findings too.
# mat's is 60 s: matio's Mat_VarReadInfo inflates a compressed variable whole to report its
# shape, so a 14 KB file declaring 2^28 zeros (the cap) takes about 7 s on 2 cores before it can
# be refused (13.7 s when matio ran in process); slow, but bounded by the cap, and no crash.
per_input_timeout=${SHR_FUZZ_TIMEOUT:-10}
timeout_for() { if [[ $1 == mat && -z ${SHR_FUZZ_TIMEOUT:-} ]]; then echo 60; else echo "$per_input_timeout"; fi; }
rss_limit_mb=${SHR_FUZZ_RSS_MB:-2048}
# h5's and mat's libraries run in a forked child (child_process.h), which contains what they do:
# a file declaring an 8 GB variable makes matio's Mat_VarReadInfo ask malloc for it there, and
# the load is an error naming the file. libFuzzer's malloc hook is inherited by the child and
# would report that allocation as the target's; their malloc limit is raised past it, while the
# RSS limit, which libFuzzer's watchdog thread checks in the parent only, stays.
malloc_limit_for() { if [[ $1 == mat || $1 == h5 ]]; then echo 65536; else echo "$rss_limit_mb"; fi; }
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:print_stacktrace=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
runs=$(mktemp -d "${TMPDIR:-/tmp}/shr-fuzz.XXXXXX")
echo "fuzz.sh: ${#targets[@]} targets, ${seconds} s each; logs, corpora and findings in $runs"

failed=()
rows=()
for t in "${targets[@]}"; do
  work=$runs/$t
  mkdir -p "$work/corpus" "$work/tmp"
  cp tests/fuzz/corpus/"$t"/* "$work/corpus/"
  status=0
  TMPDIR=$work/tmp "$build/tests/fuzz/${t}_fuzz" "$work/corpus" -max_total_time="$seconds" \
    -timeout="$(timeout_for "$t")" -report_slow_units="$(timeout_for "$t")" -rss_limit_mb="$rss_limit_mb" -malloc_limit_mb="$(malloc_limit_for "$t")" -detect_leaks=1 \
    -print_final_stats=1 -artifact_prefix="$work/" ${SHR_FUZZ_FLAGS:-} >"$work/log" 2>&1 || status=$?
  rm -rf "$work/tmp"
  # libFuzzer's last status line, "#RUNS ... cov: C ft: F corp: N/SIZE ..." (in fork mode
  # "#RUNS: cov: C ft: F corp: N ..."), and its final stats (none in fork mode).
  last=$(grep -E '^#[0-9]+.*cov: ' "$work/log" | tail -1 || true)
  field() { sed -nE "s/.*$1: ([^ ]+).*/\1/p" <<<"$last"; }
  execs=$(sed -nE 's/^stat::number_of_executed_units: //p' "$work/log")
  execs=${execs:-$(sed -nE 's/^#([0-9]+).*/\1/p' <<<"$last")}
  rate=$(sed -nE 's/^stat::average_exec_per_sec: //p' "$work/log")
  rate=${rate:-$((${execs:-0} / seconds))}
  artifacts=$(ls "$work"/{crash,leak,timeout,oom,slow-unit}-* 2>/dev/null || true)
  finding=none
  if ((status)) || [[ -n $artifacts ]]; then
    finding="exit $status: $(grep -m1 -oE 'ERROR: [A-Za-z]+: [^ ]+|ERROR: libFuzzer: [a-z-]+|runtime error: .{0,60}' "$work/log" || echo see log); $(wc -w <<<"$artifacts") input(s) kept in $work"
    failed+=("$t")
  fi
  rows+=("$(printf '%-15s %10s %8s %6s %7s %12s  %s' "$t" "${execs:-?}" "${rate:-?}" "$(field cov)" \
    "$(field ft)" "$(field corp)" "$finding")")
done

printf '\n%-15s %10s %8s %6s %7s %12s  %s\n' target execs exec/s cov ft corpus finding
printf '%s\n' "${rows[@]}"
if ((${#failed[@]})); then
  echo "fuzz.sh: ${#failed[@]} target(s) found something: ${failed[*]} (logs in $runs/TARGET/log)" >&2
  exit 1
fi
rm -rf "$runs"
