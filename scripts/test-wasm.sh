#!/usr/bin/env bash
# Run heelwave's tests compiled to WebAssembly, with wasm-bindgen-test-runner (from the pinned
# wasm-bindgen-cli) as cargo's runner for wasm32 (what `wasm-pack test` does; the test command runs Node's through wasm-pack):
#
#   scripts/test-wasm.sh node   [CARGO TEST ARGS]   every test, in Node (browser-only suites skip)
#   scripts/test-wasm.sh chrome [CARGO TEST ARGS]   the run_in_browser suites, in headless
#                                                   Chromium through /usr/bin/chromedriver
# Example: scripts/test-wasm.sh chrome --test 'browser_*'
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cd "$HW_ROOT"
where=${1:-}
shift || true
"$HW_ROOT/scripts/setup.sh" target bindgen
target=$(pin rust_target)
runner_var=CARGO_TARGET_$(echo "$target" | tr 'a-z-' 'A-Z_')_RUNNER
export "$runner_var=wasm-bindgen-test-runner"
case "$where" in
  node) export WASM_BINDGEN_TEST_ONLY_NODE=1 ;;
  chrome)
    export WASM_BINDGEN_TEST_ONLY_WEB=1
    export CHROMEDRIVER=${CHROMEDRIVER:-$(command -v chromedriver || echo /usr/bin/chromedriver)}
    ;;
  *) echo "usage: scripts/test-wasm.sh node|chrome [cargo test args]" >&2; exit 2 ;;
esac
exec cargo test --profile "$(pin test_profile)" --target "$target" "$@"
