#!/usr/bin/env bash
# fuzz/run.sh [BUILD_DIR] [SECONDS_PER_TARGET] - build the fuzz targets and run each for a while.
#
# Configures fuzz/ (its own CMake project, clang with libFuzzer, ASan and UBSan) in BUILD_DIR
# (default build-fuzz), builds it with ninja, then for every target:
# - runs each file of fuzz/regressions/<target>/ once (inputs that once broke a rule);
# - fuzzes with a fixed seed (FUZZ_SEED, default 1; 0 for a random one) for a fixed number of
#   runs, at most SECONDS_PER_TARGET (default 30), on a copy of fuzz/corpus/<target>/ in BUILD_DIR,
#   so the repository is never written, and prints one line:
#     fuzz <target>: <execs> executions, cov <N>, ft <M>, <T> s
# Exits non-zero if any target crashed or any regression failed; the crash file's path and the
# broken rule are in the output. Reproduce one with: BUILD_DIR/<target> <crash file>.
# Seeds: fuzz/corpus/fuzz_store is written by BUILD_DIR/make_store_seed fuzz/corpus/fuzz_store.
set -u
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-build-fuzz}
seconds=${2:-30}
case $seconds in '' | *[!0-9]*) echo "run.sh: seconds must be a whole number" >&2; exit 2 ;; esac
mkdir -p "$build" && build=$(cd "$build" && pwd)

cxx=${FUZZ_CXX:-clang++-14}
cc=${FUZZ_CC:-clang-14}
if ! command -v "$cxx" > /dev/null; then
    echo "run.sh: $cxx not found (apt-get install clang-14 libclang-rt-14-dev)" >&2
    exit 2
fi
nice -n 5 cmake -S "$here" -B "$build" -G Ninja -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_C_COMPILER="$cc" \
    > "$build/configure.log" 2>&1 || { cat "$build/configure.log"; exit 2; }
nice -n 5 cmake --build "$build" -j2 > "$build/build.log" 2>&1 || { tail -n 60 "$build/build.log"; exit 2; }

targets="fuzz_lineinput fuzz_voice fuzz_store fuzz_commands fuzz_robot fuzz_telemetry fuzz_profile"
# Longest input per target: whole scripts for the robot, whole files for profiles.
# Runs per target for CI: a fixed seed and a fixed number of runs make every run explore nearly
# the same inputs (libFuzzer is not wholly deterministic: its coverage counts vary a little), so a
# submission does not fail by the luck of a new draw; a longer hunt is FUZZ_SEED=0 (libFuzzer
# picks one) with more seconds. Each count takes about 20 s here; SECONDS still bounds the time (a
# slower machine then runs a prefix of the same inputs).
runs() {
    case $1 in
    fuzz_robot) echo 500 ;;
    fuzz_commands) echo 700 ;;
    fuzz_profile) echo 20000 ;;
    fuzz_telemetry) echo 30000 ;;
    *) echo 100000 ;;
    esac
}
seed=${FUZZ_SEED:-1}
max_len() {
    case $1 in
    fuzz_robot | fuzz_commands) echo 1024 ;;
    fuzz_profile) echo 8192 ;;
    fuzz_store) echo 1100 ;;
    *) echo 512 ;;
    esac
}
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export QT_QPA_PLATFORM=offscreen

failed=0
for t in $targets; do
    work="$build/run/$t"
    rm -rf "$work" && mkdir -p "$work/corpus" "$work/artifacts"
    [ -d "$here/corpus/$t" ] && cp "$here/corpus/$t"/* "$work/corpus/" 2> /dev/null

    if [ -d "$here/regressions/$t" ]; then
        for r in "$here/regressions/$t"/*; do
            [ -f "$r" ] || continue
            if ! "$build/$t" "$r" > "$work/regression.log" 2>&1; then
                echo "fuzz $t: regression $(basename "$r") FAILED ($r):"
                grep -a -A3 -E "invariant broken|ERROR: AddressSanitizer|runtime error" "$work/regression.log" | head -n 12
                failed=1
            fi
        done
    fi

    log="$work/fuzz.log"
    start=$SECONDS
    bound=(-seed="$seed" -runs="$(runs "$t")")
    [ "$seed" = 0 ] && bound=()
    "$build/$t" "$work/corpus" "${bound[@]}" -max_total_time="$seconds" -timeout=60 -rss_limit_mb=2048 \
        -max_len="$(max_len "$t")" -len_control=0 -print_final_stats=1 \
        -artifact_prefix="$work/artifacts/" > "$log" 2>&1
    status=$?
    execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
    line=$(grep -E '^#[0-9]+.*cov: ' "$log" | tail -n 1)
    cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<< "$line")
    ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<< "$line")
    echo "fuzz $t: ${execs:-?} executions, cov ${cov:-?}, ft ${ft:-?}, $((SECONDS - start)) s"
    crash=$(ls "$work/artifacts"/* 2> /dev/null | head -n 1)
    if [ $status -ne 0 ] || [ -n "$crash" ]; then
        echo "fuzz $t: CRASHED (exit $status), input kept in ${crash:-(none written)}; log $log:"
        grep -a -A4 -E "invariant broken|ERROR: AddressSanitizer|ERROR: LeakSanitizer|runtime error|ERROR: libFuzzer" "$log" | head -n 16
        failed=1
    fi
done
exit $failed
