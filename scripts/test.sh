#!/usr/bin/env bash
# Run every test of heelwave, installing what is missing first: formatting and clippy, the
# native tests (cargo test), the same core compiled to WebAssembly under Node
# (wasm-pack test --node), the canvas drawing in headless Chromium
# (wasm-pack test --headless --chrome), the end-to-end page test (playwright-core with
# Debian's Chromium against the page served on loopback), and a bounded fuzz run of the
# parsers (scripts/fuzz.sh).
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cd "$HW_ROOT"
"$HW_ROOT/scripts/setup.sh" --browser

log "cargo fmt --check"
cargo fmt --all -- --check
log "cargo clippy -D warnings"
cargo clippy --all-targets --quiet -- -D warnings
log "native tests: cargo test"
cargo test --release --quiet
log "WebAssembly tests in Node: wasm-pack test --node"
wasm-pack test --node --release
if ls tests/browser_*.rs >/dev/null 2>&1; then
  log "WebAssembly tests in headless Chromium: wasm-pack test --headless --chrome"
  CHROMEDRIVER=/usr/bin/chromedriver wasm-pack test --headless --chrome --release --test 'browser_*'
fi
if [ -f tests/e2e/page.test.mjs ]; then
  "$HW_ROOT/scripts/build-wasm.sh"
  log "end-to-end page test (playwright-core, Debian Chromium)"
  node --test tests/e2e/
fi
log "bounded fuzzing of the parsers (cargo-fuzz, 10 s per target)"
"$HW_ROOT/scripts/fuzz.sh" 10
log "all tests passed"
