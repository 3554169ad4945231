#!/usr/bin/env bash
# The OMPL cache check of scripts/build-ompl must accept a complete cache and reject a partial or
# stale one (which build-ompl then rebuilds). Works on a copy of the real cache, so it is quick.
#   check_ompl_cache.sh REPO_ROOT OMPL_PREFIX
set -euo pipefail
root=$1 prefix=$2
if [ ! -f "$prefix/.ompl_infeas-stamp" ]; then
  echo "OMPL in $prefix was not built by scripts/build-ompl: nothing to check"; exit 4
fi
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
check() { OMPL_INFEAS_OMPL_PREFIX="$work/ompl" "$root/scripts/build-ompl" --check 2>&1; }
expect() {  # expect ok|bad WHAT
  local got=ok; check >/dev/null || got=bad
  [ "$got" = "$1" ] || { echo "FAIL: $2: cache check said $got, expected $1"; exit 1; }
  echo "ok: $2 -> $1"
}
fresh() { rm -rf "$work/ompl"; cp -a "$prefix" "$work/ompl"; }

fresh; expect ok "complete copy of the cache"
fresh; rm "$work/ompl/.ompl_infeas-stamp"; expect bad "no stamp (build interrupted before the end)"
fresh; echo "ompl 1.6.0 sha256=0 recipe=0" >"$work/ompl/.ompl_infeas-stamp"; expect bad "stamp of another recipe"
fresh; rm "$work/ompl/share/ompl/cmake/omplConfig.cmake"; expect bad "CMake package missing"
fresh; rm "$work/ompl"/lib/libompl.so.*; expect bad "library missing"
fresh; rm "$work/ompl/bin/ompl_benchmark_statistics.py"; expect bad "benchmark script missing"
rm -rf "$work/ompl"; expect bad "no cache at all"
