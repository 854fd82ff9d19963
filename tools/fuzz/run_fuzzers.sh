#!/usr/bin/env bash
# Runs each libFuzzer target of a ROBOSANDBOX_FUZZ build for SECONDS (default 60) from its seed corpus: the
# project's robots and scenes and tools/fuzz/corpus. New inputs go to a temporary corpus, never the source tree.
# An input that fails is kept as BUILD/fuzz-findings/TARGET-crash-... and the script exits 1; add it to
# tools/fuzz/regressions/TARGET/ with the fix, where the tests run it.
#   bash tools/fuzz/run_fuzzers.sh BUILD [SECONDS]
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
BUILD="${1:?usage: run_fuzzers.sh BUILD [SECONDS]}"
SECONDS_EACH="${2:-60}"
[[ -x "$BUILD/tools/fuzz/fuzz_urdf" ]] || {
  echo "run_fuzzers.sh: $BUILD/tools/fuzz/fuzz_urdf not found (configure with clang and -DROBOSANDBOX_FUZZ=ON)" >&2
  exit 2
}
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
findings="$BUILD/fuzz-findings"
mkdir -p "$findings"
failed=0
for target in urdf scene value; do
  corpus="$work/$target"
  mkdir -p "$corpus"
  case $target in
    urdf) cp "$ROOT"/assets/*.urdf "$ROOT"/tools/fuzz/corpus/urdf/* "$corpus"/ ;;
    scene) cp "$ROOT"/scenes/examples/*.yaml "$corpus"/ ;;
    value) cp "$ROOT"/tools/fuzz/corpus/value/* "$corpus"/ ;;
  esac
  [[ -d "$ROOT/tools/fuzz/regressions/$target" ]] && cp "$ROOT/tools/fuzz/regressions/$target"/* "$corpus"/
  dict=()
  [[ -f "$ROOT/tools/fuzz/$target.dict" ]] && dict=(-dict="$ROOT/tools/fuzz/$target.dict")
  echo "fuzz_$target: ${SECONDS_EACH} s from $(ls "$corpus" | wc -l) seeds"
  # -timeout: one input taking longer than 10 s is a finding (a hang); -rss_limit_mb: so is 2 GB of memory
  if ! ASAN_OPTIONS=detect_leaks=1 LSAN_OPTIONS="suppressions=$ROOT/tools/lsan.supp:print_suppressions=0" \
      "$BUILD/tools/fuzz/fuzz_$target" "${dict[@]}" -max_total_time="$SECONDS_EACH" -timeout=10 -rss_limit_mb=2048 \
      -max_len=65536 -print_final_stats=1 -artifact_prefix="$findings/$target-" "$corpus" >"$work/$target.log" 2>&1; then
    failed=1
    echo "fuzz_$target: FAILED; its log:" >&2
    tail -60 "$work/$target.log" >&2
  fi
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$work/$target.log" | sed "s/^/fuzz_$target: /" || true
done
exit $failed
