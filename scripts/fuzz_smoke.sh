#!/usr/bin/env bash
# Fuzz smoke run: builds the libFuzzer targets (preset fuzz: clang, ASan + UBSan; installs clang
# and libclang-rt-14-dev through `bootstrap.sh fuzz` when missing), writes their seed corpora from
# the shipped files and the test data, and runs every target for a while. Exits non-zero when a
# target finds anything (crash, sanitizer report, leak, hang, out-of-memory); the input that did it
# is left in BUILD/findings/TARGET/ -- minimise it (TARGET -minimize_crash=1 ...) and add it
# to tests/data/fuzz/TARGET/, which the normal suite replays (ctest -L fuzz-regression).
#
#   scripts/fuzz_smoke.sh [SECONDS [TARGET...]]
# Environment: FUZZ_SECONDS (default 30 per target), FUZZ_JOBS (targets at once, default 2),
# FUZZ_TIMEOUT_S (one input's limit, default 10), FUZZ_RSS_MB (default 2048), FUZZ_SEED (libFuzzer's
# -seed, default 1, so that a finding in CI reproduces with the same build and seed),
# FUZZ_SKIP_BUILD=1 (use the build folder as it is), FUZZ_BUILD_DIR (default build/fuzz; any build
# configured with VTR_BUILD_FUZZ=ON, e.g. build/asan, which .ci/run uses).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$here"

seconds=${1:-${FUZZ_SECONDS:-30}}
shift || true
targets=("$@")
if ((${#targets[@]} == 0)); then
  targets=(fuzz_scenario fuzz_sweep fuzz_mesh fuzz_peregrine fuzz_collect fuzz_vehicle_link)
fi
jobs=${FUZZ_JOBS:-2}
build_dir=${FUZZ_BUILD_DIR:-build/fuzz}

start=$(date +%s)
if [ "${FUZZ_SKIP_BUILD:-0}" != 1 ]; then
  VTR_PRESET=fuzz VTR_BUILD_DIR=$build_dir scripts/bootstrap.sh fuzz
fi
cmake --build "$build_dir" --target fuzz_corpus >&2
built=$(date +%s)

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:symbolize=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$here/tests/sanitizers/lsan.supp:print_suppressions=0}

dict_of() {
  case "$1" in
    fuzz_scenario | fuzz_sweep) echo tests/fuzz/yaml.dict ;;
    fuzz_mesh) echo tests/fuzz/mesh.dict ;;
    fuzz_collect) echo tests/fuzz/collect.dict ;;
    fuzz_vehicle_link) echo tests/fuzz/vehicle_link.dict ;;
    *) echo "" ;;
  esac
}

# One target: its seeds as the read-only corpus, new inputs into a scratch corpus beside it.
run_one() {
  local t=$1 dict
  dict=$(dict_of "$t")
  local work=$build_dir/corpus-work/$t findings=$build_dir/findings/$t
  rm -rf "$work" "$findings"
  mkdir -p "$work" "$findings"
  local args=(-max_total_time="$seconds" -timeout="${FUZZ_TIMEOUT_S:-10}" -seed="${FUZZ_SEED:-1}"
              -rss_limit_mb="${FUZZ_RSS_MB:-2048}" -print_final_stats=1
              -artifact_prefix="$findings/")
  if [ -n "$dict" ]; then args+=(-dict="$dict"); fi
  "$build_dir/tests/fuzz/$t" "${args[@]}" "$work" "$build_dir/corpus/$t" \
    > "$build_dir/findings/$t.log" 2>&1 &
  local pid=$! rc=0
  wait "$pid" || rc=$?
  rm -rf "/dev/shm/vtr-fuzz-$pid"  # the target's scratch folder, left behind by a crash
  return "$rc"
}

failed=()
pids=()
names=()
for t in "${targets[@]}"; do
  run_one "$t" &
  pids+=($!)
  names+=("$t")
  if ((${#pids[@]} >= jobs)); then
    if ! wait "${pids[0]}"; then failed+=("${names[0]}"); fi
    pids=("${pids[@]:1}")
    names=("${names[@]:1}")
  fi
done
for i in "${!pids[@]}"; do
  if ! wait "${pids[$i]}"; then failed+=("${names[$i]}"); fi
done

for t in "${targets[@]}"; do
  log=$build_dir/findings/$t.log
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || true)
  speed=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | grep -o '[0-9]*$' || true)
  cov=$(grep -oE '(#[0-9]+[[:space:]]+DONE|#[0-9]+[[:space:]]+[A-Z]+)[[:space:]]+cov: [0-9]+ ft: [0-9]+ corp: [0-9]+/[^ ]+' "$log" | tail -1 || true)
  echo "fuzz: $t: ${execs:-?} executions, ${speed:-?}/s; ${cov:-no coverage line}"
done
echo "fuzz: build $((built - start)) s, fuzzing $(($(date +%s) - built)) s"
if ((${#failed[@]})); then
  for t in "${failed[@]}"; do
    echo "fuzz: $t FOUND SOMETHING ($build_dir/findings/$t.log):" >&2
    grep -E 'ERROR: |SUMMARY: |fuzz: |Test unit written' "$build_dir/findings/$t.log" | head -20 >&2 || true
  done
  echo "fuzz: $((${#targets[@]} - ${#failed[@]})) passed, ${#failed[@]} failed"
  exit 1
fi
echo "fuzz: ${#targets[@]} targets ran ${seconds} s each, no findings"
echo "fuzz: ${#targets[@]} passed, 0 failed"
