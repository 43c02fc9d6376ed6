#!/usr/bin/env bash
# Bounded fuzzing of heelwave's parsers with cargo-fuzz (libFuzzer): STL, GDF, .hull.json,
# WAMIT .1/.3, scenario JSON, roll-decay CSV. Each target runs SECONDS (default 20) from the
# committed seeds in fuzz/corpus/<target> (copied, so the run does not grow the repository's
# corpus). A crash is saved in fuzz/artifacts/<target>/ and fails the script: add it to the
# seeds and as a regression test. cargo-fuzz needs nightly flags; on this machine's stable
# toolchain RUSTC_BOOTSTRAP=1 enables them.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cd "$HW_ROOT"
seconds=${1:-20}
if ! cargo fuzz --version >/dev/null 2>&1; then
  log "installing cargo-fuzz (about 2 min)"
  cargo install cargo-fuzz --locked
fi
export RUSTC_BOOTSTRAP=1
# One build of every target, into the shared target directory, before the timed runs.
fuzz_target_dir=$HW_ROOT/target/fuzz
log "building the fuzz targets (cargo fuzz build, into $fuzz_target_dir)"
cargo fuzz build --fuzz-dir fuzz --target-dir "$fuzz_target_dir"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for target in stl gdf hull_json wamit scenario decay_csv; do
  log "fuzzing $target for ${seconds} s"
  mkdir -p "$work/$target"
  cp fuzz/corpus/"$target"/* "$work/$target/"
  if ! cargo fuzz run --fuzz-dir fuzz --target-dir "$fuzz_target_dir" "$target" "$work/$target" -- \
      -max_total_time="$seconds" -rss_limit_mb=2048 -max_len=65536 >"$work/$target.log" 2>&1; then
    tail -n 30 "$work/$target.log" >&2
    echo "fuzz target $target failed or crashed: see fuzz/artifacts/$target/" >&2
    exit 1
  fi
  grep -E "^Done|DONE" "$work/$target.log" | tail -n 1
done
