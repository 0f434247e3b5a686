#!/usr/bin/env bash
# Installs Debian's Chromium for the tests when it is missing (Playwright's own browser
# download is not used). As root it runs apt-get itself; as another user it uses sudo when
# sudo exists. With --dry-run it only prints what it would run.
# Usage: bash scripts/install-chromium.sh [--dry-run]
set -euo pipefail

dry_run=0
if [ "${1:-}" = "--dry-run" ]; then dry_run=1; elif [ $# -gt 0 ]; then
  echo "usage: bash scripts/install-chromium.sh [--dry-run]" >&2
  exit 2
fi

# The browser the tests use (scripts/chromium.mjs): $CHROMIUM_PATH, else /usr/bin/chromium.
if [ -n "${CHROMIUM_PATH:-}" ] && [ -x "$CHROMIUM_PATH" ]; then
  echo "Chromium: $CHROMIUM_PATH (CHROMIUM_PATH); nothing to install."
  exit 0
fi
if [ -x /usr/bin/chromium ]; then
  echo "Chromium: /usr/bin/chromium; nothing to install."
  exit 0
fi

if ! command -v apt-get >/dev/null 2>&1; then
  echo "Chromium is missing and this is not a Debian or Ubuntu system (no apt-get):" >&2
  echo "install Chromium yourself and set CHROMIUM_PATH to its binary." >&2
  exit 1
fi
if [ "$(id -u)" = 0 ]; then
  as_root=()
elif command -v sudo >/dev/null 2>&1; then
  as_root=(sudo)
else
  echo "Chromium is missing; installing it needs root, and there is no sudo here." >&2
  echo "Run as root: apt-get update && apt-get install -y chromium" >&2
  exit 1
fi

run() {
  echo "+ $*"
  if [ "$dry_run" = 0 ]; then "$@"; fi
}
echo "Installing Debian's chromium..."
run "${as_root[@]}" apt-get update -qq
run "${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium
