#!/usr/bin/env bash
# The repository stands alone: no tracked file reads or links a path beside the checkout
# (../shared/ was where the test data came from; tests/data/ is where tests find it).
#   standalone_test.sh SOURCE_DIR
set -euo pipefail
cd "$1"
if hits=$(git grep -nE '\.\./shared/|"\.\.", *"shared"' -- . ':!tests/cli/standalone_test.sh' 2>/dev/null); then
  echo "files that point outside the repository:" >&2
  echo "$hits" >&2
  exit 1
fi
[ -f tests/data/obj/tinyobjloader-models/NOTICE ] || { echo "tests/data lacks its NOTICE" >&2; exit 1; }
echo "no tracked file points outside the repository"
