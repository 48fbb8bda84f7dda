#!/usr/bin/env bash
# Installs every Debian 12 package ltlmp needs to build, test and benchmark.
# Idempotent; run as root (or with sudo). Nothing is downloaded from anywhere
# but Debian's archive.
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build
  libeigen3-dev
  libboost-dev                                 # Boost.Heap (header-only)
  libompl-dev libfcl-dev
  liboctomap-dev                               # point-cloud obstacles as FCL octrees (docs/point-clouds.md)
  liburdfdom-dev
  libassimp-dev libqhull-dev libtinyxml2-dev   # robot descriptions: meshes, convex hulls, SRDF
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libfmt-dev
  catch2 libbenchmark-dev
  graphviz                                     # dot: renders `task-plan --dot` (checked by the tests)
  gnuplot-nox python3                          # bench/plot/plots.sh (docs/results.md's plots)
  libjs-three                                  # three.js, embedded into `ltlmp view` pages at build time
  chromium                                     # headless browser of the viewer tests (ctest -L browser)
  pybind11-dev python3-dev                     # the Python module (python/, docs/python.md)
  python3-numpy python3-pytest python3-matplotlib   # its paths, its tests, the Table 5.2 example's plot
  jupyter-nbconvert python3-ipykernel python3-nbformat  # the example notebook, executed by the tests
  libsqlite3-dev                               # `ltlmp sweep`: Planner Arena's database (docs/benchmarking.md)
  parallel                                     # bench/sweep/parallel.sh (ctest -L parallel)
  slurm-wlm munge                              # bench/sweep/slurm.sbatch on a single-node Slurm (ctest -L slurm)
  ompl-demos                                   # OMPL's ompl_benchmark_statistics, run on our logs by the tests
  clang libclang-rt-14-dev                     # libFuzzer and its sanitizers: the fuzz preset (fuzz/, docs/reliability.md)
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#PACKAGES[@]} packages already installed"
  exit 0
fi
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
