#!/usr/bin/env bash
# The glTF corpus (make.mjs) into OUT_DIR, its npm packages installed first when missing or
# older than the lock file. Safe to rerun.
#   tools/gltf-corpus/make.sh OUT_DIR
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
if [ ! -d "$here/node_modules/obj2gltf" ] || [ "$here/package-lock.json" -nt "$here/node_modules/.package-lock.json" ]; then
  (cd "$here" && npm ci --no-audit --no-fund --loglevel=error >&2)
fi
exec node "$here/make.mjs" "$1"
