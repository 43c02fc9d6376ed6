#!/usr/bin/env bash
# Run every test of heelwave, installing what is missing first: formatting and clippy, the
# native tests (cargo test), the Python package (scripts/test-python.sh: wheel by maturin into
# target/venv, pytest, a Dask campaign), the same core compiled to WebAssembly in Node and the
# canvas drawing in headless Chromium (scripts/test-wasm.sh: wasm-bindgen-test-runner as
# cargo's runner), the site build (scripts/build-site.sh, as the Pages workflow runs it) and
# the committed icons against a fresh drawing, the page's unit tests (node --test tests/js/,
# the core's module in Node), the end-to-end tests (playwright-core with Debian's Chromium:
# the page from www/, and the built site under a sub-path, offline and updated), and a
# bounded fuzz run of the parsers (scripts/fuzz.sh).
#
# Every stage prints its wall time, and the run ends with a table of them and the total
# (also in target/stage-times.txt). The stages share one target directory and build each
# artefact once: the native tests, the Python comparison and the e2e server use the `ci`
# profile's build (release optimisation without fat LTO, Cargo.toml), the wasm module is
# built once for both site builds, the fuzz targets once for all their runs.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cd "$HW_ROOT"
trap stage_report EXIT

stage "set-up: the tools the tests need (scripts/setup.sh)"
"$HW_ROOT/scripts/setup.sh" target bindgen browser binaryen docs

stage "cargo fmt --check"
cargo fmt --all -- --check
stage "cargo clippy -D warnings (all targets, the Python package)"
cargo clippy --all-targets --quiet -- -D warnings
cargo clippy -p heelwave-python --quiet -- -D warnings

stage "native tests: build (cargo test --profile ci --no-run)"
cargo test --profile ci --no-run --quiet
stage "native tests: run (cargo test --profile ci)"
cargo test --profile ci --quiet

stage "Python package: wheel into target/venv and pytest (scripts/test-python.sh)"
HEELWAVE_BIN="$HW_ROOT/target/ci/heelwave" "$HW_ROOT/scripts/test-python.sh"

stage "WebAssembly tests in Node (wasm-pack test --node, profile $(pin test_profile))"
"$HW_ROOT/scripts/setup.sh" target bindgen wasmpack
wasm-pack test --node --profile "$(pin test_profile)"
if ls tests/browser_*.rs >/dev/null 2>&1; then
  stage "WebAssembly tests in headless Chromium (wasm-bindgen-test-runner, chromedriver)"
  "$HW_ROOT/scripts/test-wasm.sh" chrome --test 'browser_*'
fi

site=$(pin site_dir)
stage "site build: scripts/build-site.sh (into $site), and a second build as a newer version"
"$HW_ROOT/scripts/build-site.sh"
next_id="$(node -p "require('./$site/build.json').id")-next"
HEELWAVE_BUILD_ID=$next_id "$HW_ROOT/scripts/build-site.sh" target/site-next
stage "app icons: the committed PNGs equal a fresh drawing of www/favicon.svg"
node scripts/make-icons.mjs --check
stage "the page's unit tests (node --test tests/js/: schema, links and their fuzzing, CSV, units, …)"
node --test tests/js/
stage "end-to-end tests (playwright-core, Debian Chromium): the page, the built site"
HEELWAVE_SITE=$site HEELWAVE_SITE_NEXT=target/site-next node --test tests/e2e/
stage "bounded fuzzing of the parsers (cargo-fuzz, 10 s per target)"
"$HW_ROOT/scripts/fuzz.sh" 10
stage_end
log "all tests passed"
