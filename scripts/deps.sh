#!/usr/bin/env bash
# Installs the Debian packages rt's build, tests and demo need, if missing.
# Usage: scripts/deps.sh [extra-package ...]   (root, or sudo available)
set -euo pipefail
pkgs=(cmake gcc make pkg-config libcmocka-dev libpng-dev valgrind "$@")
missing=()
for p in "${pkgs[@]}"; do
  dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
echo "installing: ${missing[*]}" >&2
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}" >/dev/null
