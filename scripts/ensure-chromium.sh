#!/usr/bin/env bash
# Finds Chromium for the browser tests (CHROMIUM_PATH, /usr/bin/chromium, /usr/bin/chromium-browser)
# and prints its path; if there is none, installs Debian's package (apt-get, with sudo when not
# root), or says exactly what to install and exits non-zero.
set -euo pipefail

find_chromium() {
  local candidate
  for candidate in "${CHROMIUM_PATH:-}" /usr/bin/chromium /usr/bin/chromium-browser; do
    if [ -n "$candidate" ] && [ -x "$candidate" ]; then
      echo "$candidate"
      return 0
    fi
  done
  return 1
}

if [ -n "${CHROMIUM_PATH:-}" ] && [ ! -x "$CHROMIUM_PATH" ]; then
  echo "ensure-chromium: CHROMIUM_PATH=$CHROMIUM_PATH is not an executable file" >&2
  exit 1
fi

if find_chromium; then
  exit 0
fi

how="install Debian's Chromium: apt-get update && apt-get install -y chromium (as root), or set CHROMIUM_PATH to a Chromium or Chrome executable"
if ! command -v apt-get >/dev/null 2>&1; then
  echo "ensure-chromium: Chromium not found and there is no apt-get here; $how" >&2
  exit 1
fi
if [ "$(id -u)" = 0 ]; then
  sudo=()
elif command -v sudo >/dev/null 2>&1; then
  sudo=(sudo)
else
  echo "ensure-chromium: Chromium not found, and installing it needs root (no sudo here); $how" >&2
  exit 1
fi

echo "ensure-chromium: installing Debian's chromium package" >&2
"${sudo[@]}" apt-get update >&2
"${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y chromium >&2

if ! find_chromium; then
  echo "ensure-chromium: the chromium package installed but no executable was found; $how" >&2
  exit 1
fi
