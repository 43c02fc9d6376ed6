#!/usr/bin/env bash
# Build the WebAssembly modules of the page (wasm-pack.toml [build]): cargo builds the crate for
# wasm32-unknown-unknown (release profile) twice, and wasm-bindgen (the pinned
# wasm-bindgen-cli) writes each one's ES-module glue, --target web:
#   www/pkg        every export (the default features): the tests, the benchmarks, and the
#                  page's criteria, analyses, sea-state statistics and their charts, loaded
#                  when asked;
#   www/pkg/first  without the `extras` feature: the exports of the page's first answer
#                  (statics, simulate, sweeps, estimates, schema, the first charts), the
#                  module the page loads first (Cargo.toml [features]).
# The two builds share the target folder (the dependencies are built once); the crate itself
# is compiled and linked once per feature set. On a machine without
# wasm-bindgen-cli its install runs beside the crate's compile (log in the target folder).
# Also copies the built-in hulls into www/hulls/ (generated, like www/pkg), the files the site
# offers as downloads and templates.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cd "$HW_ROOT"
target=$(pin rust_target)
profile=$(pin profile)
out=$(pin out_dir)
wb=$(pin wasm_bindgen)
"$HW_ROOT/scripts/setup.sh" target
target_dir=$(cargo metadata --format-version 1 --no-deps --offline 2>/dev/null \
  | node -e 'let s="";process.stdin.on("data",d=>s+=d).on("end",()=>console.log(JSON.parse(s).target_directory))' \
  || echo "${CARGO_TARGET_DIR:-$HW_ROOT/target}")
mkdir -p "$target_dir"

install_pid=
install_log="$target_dir/wasm-bindgen-cli-install.log"
if [ "$(wasm-bindgen --version 2>/dev/null | awk '{print $2}')" != "$wb" ]; then
  log "installing wasm-bindgen-cli $wb in the background (log: $install_log)"
  # Its own build folder (a temporary one): in ours it would wait for the crate's lock.
  env -u CARGO_TARGET_DIR -u CARGO_BUILD_TARGET_DIR "$HW_ROOT/scripts/setup.sh" bindgen >"$install_log" 2>&1 &
  install_pid=$!
fi

flag=--$profile
[ "$profile" = dev ] && flag=
dir=$profile
[ "$profile" = dev ] && dir=debug
first=$(pin first_out_dir)
staged="$target_dir/first-module"
# The two feature sets share the crate's output file, so cargo compiles and links the crate
# again at each switch (a few minutes each): when nothing the modules are built from changed
# since the last run (the sources, hulls, manifests, lock file, pins and rustc, by content),
# and both modules are there, the builds are skipped (build-site.sh runs this script too).
key=$( { rustc -V; cat wasm-pack.toml Cargo.toml Cargo.lock;
  find src hulls -type f | LC_ALL=C sort | xargs sha256sum; } | sha256sum | cut -c1-16)
keyfile="$target_dir/wasm-modules.key"
if [ -f "$keyfile" ] && [ "$(cat "$keyfile")" = "$key" ] && [ -f "$out/heelwave_bg.wasm" ] \
  && [ -f "$first/heelwave_bg.wasm" ] && [ -z "$install_pid" ]; then
  log "the wasm modules in $out and $first are up to date (key $key)"
  mkdir -p www/hulls
  cp hulls/*.hull.json www/hulls/
  if [ -d scripts/node_modules/marked ]; then node scripts/render-docs.mjs www; fi
  exit 0
fi
rm -f "$keyfile"
log "building the page's first wasm module (cargo, $profile, $target, --no-default-features)"
if ! cargo build --lib $flag --target "$target" --no-default-features; then
  [ -n "$install_pid" ] && kill "$install_pid" 2>/dev/null
  exit 1
fi
# Kept aside: the second build writes the same file name.
mkdir -p "$staged"
cp "$target_dir/$target/$dir/heelwave.wasm" "$staged/heelwave.wasm"
log "building the whole wasm module (cargo, $profile, $target)"
if ! cargo build --lib $flag --target "$target"; then
  [ -n "$install_pid" ] && kill "$install_pid" 2>/dev/null
  exit 1
fi
if [ -n "$install_pid" ]; then
  log "waiting for the wasm-bindgen-cli install"
  if ! wait "$install_pid"; then
    tail -n 40 "$install_log" >&2
    echo "installing wasm-bindgen-cli failed (log: $install_log)" >&2
    exit 1
  fi
fi

log "wasm-bindgen --target $(pin target) into $out and $first"
rm -rf "${HW_ROOT:?}/$out"
wasm-bindgen --target "$(pin target)" --no-typescript --out-dir "$HW_ROOT/$out" \
  "$target_dir/$target/$dir/heelwave.wasm"
wasm-bindgen --target "$(pin target)" --no-typescript --out-dir "$HW_ROOT/$first" \
  "$staged/heelwave.wasm"
echo "$key" >"$keyfile"
mkdir -p www/hulls
cp hulls/*.hull.json www/hulls/
# The model's description for the page's help links (generated, like www/hulls; the site build
# renders it too). Needs npm marked in scripts/ (scripts/setup.sh docs).
if [ -d scripts/node_modules/marked ]; then node scripts/render-docs.mjs www; else
  echo "build-wasm.sh: scripts/setup.sh docs not run: www/model.html not rendered (the help links need it)" >&2; fi
