#!/usr/bin/env bash
# Installs what acto's build, tests, demo and benchmarks need on Debian 12 (run as root).
# Quiet and idempotent: packages already present are skipped.
set -euo pipefail
packages=(cmake g++ clang-14 libclang-rt-14-dev make libeigen3-dev libboost-graph-dev libtbb-dev catch2 libbenchmark-dev libcli11-dev nlohmann-json3-dev snakemake
          python3 python3-networkx python3-igraph python3-matplotlib python3-numpy python3-scipy)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "installing: ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq "${missing[@]}" >/dev/null
fi
