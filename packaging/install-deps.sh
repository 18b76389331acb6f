#!/usr/bin/env bash
# Installs the Debian 12 packages imulab needs to build, test and run — only the missing ones,
# so a second run costs a dpkg query and nothing else.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  qt6-base-dev qt6-base-dev-tools libqt6sql6-sqlite qt6-serialport-dev
  qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools
  libqcustomplot-dev libeigen3-dev libgl-dev libssl-dev libsqlite3-dev qt6-svg-dev git
  dpkg-dev desktop-file-utils appstream lintian
  xvfb xauth
  python3 python3-numpy
  poppler-utils fonts-dejavu-core
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "imulab: installing missing Debian packages: ${missing[*]}" >&2
sudo=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "imulab: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  sudo="sudo"
fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -q
$sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
