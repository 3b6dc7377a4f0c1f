#!/usr/bin/env bash
# sanitized.sh PROGRAM [ARGS...] - runs one test program of the sanitized build (SPOONFUL_SANITIZE)
# with every sanitizer report written to a private directory: the test's own and those of the
# programs it starts (spoonful-sim, spoonful-avrsim, spoonful-cli), whose stderr the test may
# never read or may kill before reading. The reports are printed afterwards, and any report
# fails the test even when the program itself exited 0.
set -u
reports=$(mktemp -d "${TMPDIR:-/tmp}/spoonful-sanitizer.XXXXXX")
trap 'rm -rf "$reports"' EXIT
export ASAN_OPTIONS="${ASAN_OPTIONS:-}:log_path=$reports/report"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-}:log_path=$reports/report"
"$@"
status=$?
shopt -s nullglob
found=("$reports"/*)
if [ ${#found[@]} -gt 0 ]; then
  for f in "${found[@]}"; do
    echo "==== sanitizer report of pid ${f##*.}" >&2
    cat "$f" >&2
  done
  echo "sanitized.sh: ${#found[@]} sanitizer report(s) from $1 or a program it started" >&2
  [ $status -eq 0 ] && status=1
fi
exit $status
