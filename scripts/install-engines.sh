#!/usr/bin/env bash
# Installs what the cross-engine smoke tier (scripts/engines.mjs) needs, from Debian's
# packages, when missing: Firefox ESR, WebKitWebDriver (it drives WebKitGTK's MiniBrowser),
# Xvfb (both need a display for WebGL2) and Mesa's software GL. As root it runs apt-get
# itself; as another user it uses sudo when sudo exists. With --dry-run it only prints what
# it would run.
# Usage: bash scripts/install-engines.sh [--dry-run]
set -euo pipefail

dry_run=0
if [ "${1:-}" = "--dry-run" ]; then dry_run=1; elif [ $# -gt 0 ]; then
  echo "usage: bash scripts/install-engines.sh [--dry-run]" >&2
  exit 2
fi

# package: the file the suite uses from it
declare -A needs=(
  [firefox-esr]=/usr/bin/firefox-esr
  [webkit2gtk-driver]=/usr/bin/WebKitWebDriver
  [xvfb]=/usr/bin/Xvfb
  [libgl1-mesa-dri]=/usr/lib/x86_64-linux-gnu/dri/swrast_dri.so
)
missing=()
for pkg in firefox-esr webkit2gtk-driver xvfb libgl1-mesa-dri; do
  file=${needs[$pkg]}
  # Mesa's drivers live under the machine's multiarch folder; ask dpkg when that is not x86-64.
  if [ -e "$file" ] || { [ "$pkg" = libgl1-mesa-dri ] && dpkg -s "$pkg" >/dev/null 2>&1; }; then
    echo "$pkg: present ($file)"
  else
    missing+=("$pkg")
  fi
done
if [ ${#missing[@]} = 0 ]; then
  echo "Engines: nothing to install."
  exit 0
fi

if ! command -v apt-get >/dev/null 2>&1; then
  echo "Missing ${missing[*]}, and this is not a Debian or Ubuntu system (no apt-get):" >&2
  echo "install Firefox ESR, WebKitGTK's WebKitWebDriver and MiniBrowser, Xvfb and Mesa yourself." >&2
  exit 1
fi
if [ "$(id -u)" = 0 ]; then
  as_root=()
elif command -v sudo >/dev/null 2>&1; then
  as_root=(sudo)
else
  echo "Missing ${missing[*]}; installing needs root, and there is no sudo here." >&2
  echo "Run as root: apt-get update && apt-get install -y ${missing[*]}" >&2
  exit 1
fi

run() {
  echo "+ $*"
  if [ "$dry_run" = 0 ]; then "$@"; fi
}
echo "Installing Debian's ${missing[*]}..."
run "${as_root[@]}" apt-get update -qq
run "${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}"
