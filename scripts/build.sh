#!/usr/bin/env bash
# Configures and builds one preset (release by default; quick, sanitize, fuzz) with ninja and
# ccache. CCACHE_BASEDIR makes the compiler's paths relative, so the presets' build trees share
# their cached objects (build/quick's serve build/release).
set -euo pipefail
cd "$(dirname "$0")/.."
preset=${1:-release}
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$PWD}
export CCACHE_DIR=${CCACHE_DIR:-$HOME/.cache/ccache}
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset" -j "$(nproc)"
