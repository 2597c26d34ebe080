#!/usr/bin/env bash
# Quick start 2: set up, build, and run every test: the whole CTest suite on the release build
# (the "random" label, fresh-seed bench runs, excepted: `ctest --preset random`), the unit tests
# again under AddressSanitizer + UndefinedBehaviorSanitizer, and each loader's libFuzzer
# harness for 30 s (clang, ASan, UBSan).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
export CCACHE_DIR=${CCACHE_DIR:-$HOME/.cache/ccache}
bash scripts/build.sh release
ctest --preset release -j "$(nproc)"
bash scripts/build.sh sanitize
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 ctest --preset sanitize -j "$(nproc)"
bash scripts/build.sh fuzz
ctest --preset fuzz -j "$(nproc)"
