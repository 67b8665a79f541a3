#!/usr/bin/env bash
# setup.sh — on a fresh Debian machine: install what is missing, build, and run the main job
# (the Brushy Creek bridge study of report 108-1F on its shipped data).
#   ./setup.sh               install + build + run the study into out/brushy_creek
#   ./setup.sh --build-only  install + build
#   ./setup.sh --fuzz-deps   install only, adding clang and its libFuzzer runtime (tests/fuzz.sh)
set -euo pipefail
cd "$(dirname "$0")"

PACKAGES=(cmake make g++ libceres-dev libeigen3-dev libsundials-dev libspectra-dev libtomlplusplus-dev nlohmann-json3-dev
          libcli11-dev libfmt-dev libgtest-dev libgmock-dev libbenchmark-dev gnuplot-nox
          python3 python3-dev python3-pybind11 python3-numpy python3-pytest python3-matplotlib
          python3-scipy python3-pandas)
# Only for the fuzz build (tests/fuzz.sh): clang, and the package of libclang_rt.fuzzer.
[ "${1:-}" = "--fuzz-deps" ] && PACKAGES+=(clang-14 libclang-rt-14-dev)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

[ "${1:-}" = "--fuzz-deps" ] && exit 0

# The Python module (docs/python.md) for the system interpreter, whose numpy, pytest, scipy,
# matplotlib and pandas are the Debian packages above (a pyenv or venv python3 on PATH has not).
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DVBI_BUILD_PYTHON=ON -DPython3_EXECUTABLE=/usr/bin/python3 \
      > build.log 2>&1 || { cat build.log; exit 1; }
cmake --build build -j"$(nproc)" >> build.log 2>&1 || { tail -50 build.log; exit 1; }
echo "setup: built build/vbi (log: build.log)"

if [ "${1:-}" != "--build-only" ]; then
  ./build/vbi run experiments/brushy_creek.toml --out out/brushy_creek --force
  echo "setup: open out/brushy_creek/report.md"
fi
