#!/usr/bin/env bash
# Build the static site into one folder (default dist/site/, wasm-pack.toml [site]) that any static
# host serves, at its root or under a sub-path (every URL in it is relative):
#   index.html, the page's scripts and styles, model.html (docs/model.md rendered: the help
#   links into it), pkg/ (the whole wasm module, through wasm-opt unless
#   wasm-pack.toml says "off", and its glue) and pkg/first/ (the module the page loads first, the
#   same way), the workers' script, hulls/ (the built-in hulls as
#   files), icons/, manifest.webmanifest, sw.js (the service worker, stamped with the build's
#   id and file list) and build.json.
#
#   scripts/build-site.sh [OUT]        HEELWAVE_BUILD_ID=ID to force the build id
#
# OUT is emptied first; a folder that is not empty and holds no build.json is refused.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cd "$HW_ROOT"
out=${1:-$HW_ROOT/$(pin site_dir)}
mkdir -p "$out"
out=$(cd "$out" && pwd)
if [ -n "$(ls -A "$out")" ] && [ ! -f "$out/build.json" ]; then
  echo "build-site.sh: $out is not empty and is not a site build (no build.json): not touching it" >&2
  exit 2
fi
opt=$(pin wasm_opt)
parts=(docs)
[ "$opt" != off ] && parts+=(binaryen)
[ ${#parts[@]} -gt 0 ] && "$HW_ROOT/scripts/setup.sh" "${parts[@]}"

"$HW_ROOT/scripts/build-wasm.sh"
pkg=$HW_ROOT/$(pin out_dir)

log "assembling the site in $out"
find "$out" -mindepth 1 -delete
echo '{}' >"$out/build.json" # marks the folder as a site build until stamp-site.mjs writes it
cp -R www/. "$out/"
rm -f "$out/pkg/package.json" "$out/pkg/.gitignore" "$out/pkg/README.md"
node scripts/render-docs.mjs "$out"

first=$(pin first_out_dir)
first=${first#www/}
rm -f "$out/$first/package.json" "$out/$first/.gitignore" "$out/$first/README.md"
size() { node -p 'require("fs").statSync(process.argv[1]).size' "$1"; }
gz() { gzip -9 -c "$1" | wc -c | tr -d ' '; }
if [ "$opt" != off ]; then
  # wasm-opt takes a minute or two per module: keep its output per input and flags.
  cache=$HW_ROOT/target/wasm-opt-cache
  mkdir -p "$cache"
  # shellcheck disable=SC2012
  { ls -t "$cache"/*.wasm 2>/dev/null || true; } | tail -n +7 | xargs -r rm -f
  # wasm_opt IN OUT: IN through wasm-opt (cached) into OUT.
  wasm_opt() {
    local key
    key=$(node -e 'const c = require("crypto").createHash("sha256");
      c.update(require("fs").readFileSync(process.argv[1])); c.update(process.argv[2]);
      console.log(c.digest("hex").slice(0, 16))' "$1" "$opt $(pin binaryen)")
    if [ ! -f "$cache/$key.wasm" ]; then
      log "wasm-opt $opt ${1#"$HW_ROOT/"} (npm binaryen $(pin binaryen))"
      # The features rustc enables by default for wasm32-unknown-unknown.
      scripts/node_modules/.bin/wasm-opt $opt \
        --enable-bulk-memory --enable-mutable-globals --enable-nontrapping-float-to-int \
        --enable-sign-ext --enable-reference-types --enable-multivalue \
        "$1" -o "$cache/$key.tmp"
      mv "$cache/$key.tmp" "$cache/$key.wasm"
    fi
    cp "$cache/$key.wasm" "$2"
  }
  wasm_opt "$HW_ROOT/www/$first/heelwave_bg.wasm" "$out/$first/heelwave_bg.wasm" &
  first_pid=$!
  wasm_opt "$pkg/heelwave_bg.wasm" "$out/pkg/heelwave_bg.wasm"
  wait "$first_pid"
fi
# Every module's size (BENCHMARKS.md, "The site's modules"): as cargo and wasm-bindgen
# leave it, as the site ships it, and gzip -9 of that.
for m in "$first" pkg; do
  src=$HW_ROOT/www/$m/heelwave_bg.wasm
  [ "$m" = pkg ] && src=$pkg/heelwave_bg.wasm
  printf 'wasm module %s: %s bytes from cargo + wasm-bindgen, %s in the site (wasm-opt %s), %s gzip -9\n' \
    "$m" "$(size "$src")" "$(size "$out/$m/heelwave_bg.wasm")" "$opt" "$(gz "$out/$m/heelwave_bg.wasm")"
done
node scripts/stamp-site.mjs "$out"
