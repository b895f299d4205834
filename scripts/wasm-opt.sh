#!/usr/bin/env bash
# Shrink the wasm with binaryen's wasm-opt (npm package), when it is installed.
# Debian's binaryen is too old for current wasm-bindgen output.
set -euo pipefail
cd "$(dirname "$0")/.."
f=$1
opt=node_modules/binaryen/bin/wasm-opt
if [ ! -x "$opt" ]; then
  npm install --no-audit --no-fund --silent >/dev/null 2>&1 || true
fi
if [ -x "$opt" ]; then
  before=$(stat -c %s "$f")
  "$opt" -O3 --enable-simd --enable-bulk-memory --enable-nontrapping-float-to-int --enable-sign-ext --enable-mutable-globals "$f" -o "$f.opt" && mv "$f.opt" "$f"
  echo "wasm-opt: $before -> $(stat -c %s "$f") bytes"
else
  echo "wasm-opt: not available, wasm left as built" >&2
fi
