# Shared helpers for the set-up scripts. Source it; it defines no behaviour on its own.
# shellcheck shell=bash

OMPL_INFEAS_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
# Caches live outside the build tree so that `rm -rf build` or a fresh clone keeps them.
OMPL_INFEAS_CACHE=${OMPL_INFEAS_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/ompl_infeas}
OMPL_INFEAS_BUILD=${OMPL_INFEAS_BUILD:-$OMPL_INFEAS_ROOT/build}
OMPL_INFEAS_JOBS=${OMPL_INFEAS_JOBS:-$(nproc)}

log() { printf '[ompl_infeas] %s\n' "$*" >&2; }
die() { printf '[ompl_infeas] error: %s\n' "$*" >&2; exit 1; }

# Run a command as root: directly when we are root, else through sudo.
as_root() {
  if [ "$(id -u)" -eq 0 ]; then "$@"
  elif command -v sudo >/dev/null 2>&1; then sudo "$@"
  else die "need root to run: $* (install sudo or run as root)"
  fi
}

# The Debian archive this machine already uses, read from its own apt configuration, so that no
# host name is written into the repository. Prints the URI without a trailing slash.
debian_archive_uri() {
  local uri
  uri=$(apt-get indextargets --format '$(REPO_URI) $(ORIGIN) $(LABEL) $(CODENAME)' 2>/dev/null |
        awk '$2 == "Debian" && $3 == "Debian" { print $1; exit }')
  if [ -z "$uri" ]; then
    # No downloaded index yet: read the source files themselves (one-line and deb822 formats).
    uri=$(cat /etc/apt/sources.list /etc/apt/sources.list.d/*.list 2>/dev/null |
          awk '$1 == "deb" { for (i = 2; i <= NF; i++) if ($i ~ /^[a-z]+:\/\//) { print $i; exit } }')
  fi
  if [ -z "$uri" ]; then
    uri=$(cat /etc/apt/sources.list.d/*.sources 2>/dev/null |
          awk 'tolower($1) == "uris:" && $2 !~ /security/ { print $2; exit }')
  fi
  [ -n "$uri" ] || die "no Debian archive found in /etc/apt/sources.list{,.d}: expected a 'deb' entry for bookworm"
  printf '%s\n' "${uri%/}"
}
