#!/usr/bin/env bash
# Installs what gondola needs from Debian 12's packages, and nothing that is already there.
# Idempotent: asks dpkg first, runs apt-get only for what is missing.
set -euo pipefail

packages=(
  build-essential cmake make pkg-config git
  libgtest-dev libgmock-dev libbenchmark-dev
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools default-jre-headless
  libsundials-dev libeigen3-dev
  liberfa-dev libhealpix-cxx-dev libcfitsio-dev
  libxml2-dev libxml2-utils libtinyxml2-dev nlohmann-json3-dev
  libcairo2-dev libgetdata-dev libgetdata-tools libcivetweb-dev
  iproute2 procps rt-tests nftables util-linux
  cyclonedds-dev cyclonedds-tools
  openssl tcpdump
  clang-14 libclang-rt-14-dev
  chromium
)
# The dashboard's bundler and browser test run on node; Debian's only where none is installed
# (a newer node from elsewhere is fine: ground/web needs node >= 18).
command -v node >/dev/null && command -v npm >/dev/null || packages+=(nodejs npm)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "deps: all ${#packages[@]} packages present"
else
  echo "deps: installing ${missing[*]}"
  sudo=""
  if [[ $(id -u) -ne 0 ]]; then
    command -v sudo >/dev/null || { echo "deps: not root and no sudo; install as root: apt-get install ${missing[*]}" >&2; exit 1; }
    sudo="sudo"
  fi
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -q
  $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

# The dashboard's npm packages (ground/web/package-lock.json: uPlot, esbuild, playwright-core),
# installed exactly as locked, again only when the lock is newer than what is installed.
web="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/ground/web"
if [[ ! -d "$web/node_modules" || "$web/package-lock.json" -nt "$web/node_modules" ]]; then
  echo "deps: npm ci in ground/web"
  (cd "$web" && npm ci --no-audit --no-fund)
  touch "$web/node_modules"  # npm ci may keep the directory's old time; it is what the check above reads
else
  echo "deps: ground/web/node_modules up to date"
fi
