#!/usr/bin/env bash
# Run every test of heelwave, installing what is missing first: formatting and clippy, the
# native tests (cargo test), the same core compiled to WebAssembly in Node and the canvas
# drawing in headless Chromium (scripts/test-wasm.sh: wasm-bindgen-test-runner as cargo's
# runner), the site build (scripts/build-site.sh, as the Pages workflow runs it) and the
# committed icons against a fresh drawing, the page's unit tests (node --test tests/js/, the
# core's module in Node), the end-to-end tests (playwright-core with Debian's
# Chromium: the page from www/, and the built site under a sub-path, offline and updated),
# a bounded fuzz run of the parsers (scripts/fuzz.sh), and the Python package
# (scripts/test-python.sh: wheel by maturin into target/venv, pytest, a Dask campaign).
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cd "$HW_ROOT"
"$HW_ROOT/scripts/setup.sh" target bindgen browser binaryen docs

log "cargo fmt --check"
cargo fmt --all -- --check
log "cargo clippy -D warnings"
cargo clippy --all-targets --quiet -- -D warnings
log "native tests: cargo test"
cargo test --release --quiet
log "Python package: clippy, then wheel into target/venv and pytest (scripts/test-python.sh)"
cargo clippy -p heelwave-python --quiet -- -D warnings
"$HW_ROOT/scripts/test-python.sh"
log "WebAssembly tests in Node (wasm-pack test --node)"
"$HW_ROOT/scripts/setup.sh" target bindgen wasmpack && wasm-pack test --node --"$(pin profile)"
if ls tests/browser_*.rs >/dev/null 2>&1; then
  log "WebAssembly tests in headless Chromium (wasm-bindgen-test-runner, chromedriver)"
  "$HW_ROOT/scripts/test-wasm.sh" chrome --test 'browser_*'
fi

site=$(pin site_dir)
log "site build: scripts/build-site.sh (into $site), and a second build as a newer version"
"$HW_ROOT/scripts/build-site.sh"
next_id="$(node -p "require('./$site/build.json').id")-next"
HEELWAVE_BUILD_ID=$next_id "$HW_ROOT/scripts/build-site.sh" target/site-next
log "app icons: the committed PNGs equal a fresh drawing of www/favicon.svg"
node scripts/make-icons.mjs --check
log "the page's unit tests (node --test tests/js/: schema, links and their fuzzing, CSV, units, …)"
node --test tests/js/
log "end-to-end tests (playwright-core, Debian Chromium): the page, the built site"
HEELWAVE_SITE=$site HEELWAVE_SITE_NEXT=target/site-next node --test tests/e2e/
log "bounded fuzzing of the parsers (cargo-fuzz, 10 s per target)"
"$HW_ROOT/scripts/fuzz.sh" 10
log "all tests passed"
