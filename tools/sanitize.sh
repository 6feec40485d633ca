#!/usr/bin/env bash
# The test suite under AddressSanitizer + UndefinedBehaviorSanitizer + float-cast-overflow
# (-DSPINFIN_SANITIZE=ON), in build-sanitize/. -O1 keeps the build and the run short (about 25 min
# of CPU for the build on this 2-core machine); any sanitizer report aborts its test
# (-fno-sanitize-recover=all), so the run fails. Not yet part of tools/test.sh (CI): on 0ca21d4 two
# tests fail under it and are not yet understood or adapted - OutputSafetyCli.FullDiskStops... (the
# study aborts, exit 134, under the file-size limit) and Limits.ClosestMatchIsBoundedInTime (its
# 2 s bound, 2.35 s under ASan).
set -euo pipefail
cd "$(dirname "$0")/.."
if [[ ! -f build-sanitize/CMakeCache.txt ]]; then
  launcher=()
  if command -v ccache >/dev/null 2>&1; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
  cmake -S . -B build-sanitize -G Ninja -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS="-O1" \
        -DSPINFIN_SANITIZE=ON -DSPINFIN_WERROR=ON -DSPINFIN_BUILD_BENCH=OFF "${launcher[@]}" >&2
fi
cmake --build build-sanitize -j "$(nproc)" >&2
# detect_leaks: a leak is a bug too; halt_on_error: the first report fails the test.
export ASAN_OPTIONS=detect_leaks=1:halt_on_error=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# The two longest tests (a dense-grid optimization comparison and the paper report, minutes of
# trajectories under ASan) run the code paths shorter tests already cover: the Release pass runs
# them, this pass leaves them out to stay inside CI's budget.
ctest --test-dir build-sanitize --output-on-failure -j "$(nproc)" \
      -E 'CliOptimizeFinSizing\.BeatsADenseGrid|CliReport\.QuickReportWritesEveryPaperFigure' "$@"
