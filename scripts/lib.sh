# Shared helpers of heelwave's scripts: read a key from wasm-pack.toml, log.
# Sourced, not run. Usage: pin KEY  -> prints the value of `KEY = "value"`.
HW_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
pin() {
  local v
  v=$(sed -n "s/^[[:space:]]*$1[[:space:]]*=[[:space:]]*\"\([^\"]*\)\".*/\1/p" "$HW_ROOT/wasm-pack.toml" | head -n1)
  if [ -z "$v" ]; then echo "wasm-pack.toml has no key $1" >&2; exit 2; fi
  printf '%s' "$v"
}
log() { printf '\n== %s\n' "$*"; }
export PATH="${CARGO_HOME:-$HOME/.cargo}/bin:$PATH"
