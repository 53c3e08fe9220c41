#!/usr/bin/env bash
# Installs RailWear's build and test dependencies from Debian 12 packages, only when missing.
# Usage: cmake/install-deps.sh [--tests]   (as root, or with sudo available)
#   --tests  also Chromium, with which the report tests check that their pages render
set -euo pipefail

packages=(cmake g++ make libsimbody-dev libeigen3-dev libtbb-dev libtinyxml2-dev
          libgtest-dev libbenchmark-dev)
case "${1:-}" in
  "") ;;
  --tests) packages+=(chromium) ;;
  *) echo "install-deps: unknown option '$1' (expected --tests or nothing)" >&2; exit 2 ;;
esac

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update
"${sudo_cmd[@]}" apt-get install -y --no-install-recommends "${missing[@]}"
