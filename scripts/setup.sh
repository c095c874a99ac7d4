#!/usr/bin/env bash
# Installs what lithe needs from Debian 12 packages. Idempotent: when everything is present it
# only checks (well under a second) and installs nothing.
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build ccache   # toolchain
  clang libclang-rt-14-dev                   # the clang preset: clang 14, its sanitizers, libFuzzer
  clang-format clang-tidy                    # CI's formatting and clang-tidy checks
  libsimbody-dev                             # physics (the default simulator)
  libeigen3-dev                              # linear algebra (learners)
  libboost-dev                               # Boost.DLL (header-only with BOOST_DLL_USE_STD_FS)
  libyaml-cpp-dev                            # experiment specs
  catch2                                     # tests (v2)
  libcli11-dev                               # command line
  nlohmann-json3-dev                         # JSON output and fixtures
  libicu-dev                                 # Unicode tables: the bert encoder's tokenizer
  wordnet-base                               # WordNet 3.0 database: the wordnet encoder
  librsvg2-bin                               # rsvg-convert: lithe scene render --out FILE.png
  dpkg-dev                                   # dpkg-shlibdeps: cpack -G DEB computes dependencies
  git                                        # the revision lithe --version names
  gnuplot-nox                                # study figures (heatmaps, curves, scatter) as SVG and PNG
  libopenmpi-dev openmpi-bin                 # studies over MPI ranks (mpirun; docs/cluster.md)
  python3-dev pybind11-dev python3-numpy     # the Python package (python/, docs/python.md)
  # The Python tests: Stable-Baselines3's PPO (its sources from LITHE_PYTHON_REFERENCE, when named)
  # on Debian's torch, and SB3's runtime dependencies.
  python3-torch python3-cloudpickle python3-pandas python3-matplotlib python3-typing-extensions
  python3-pil                                # Env.render("rgb_array"): the scene PNG decoded
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#PACKAGES[@]} packages present"
  exit 0
fi

echo "setup: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then SUDO="sudo"; else
    echo "setup: need root (or sudo) to install: ${missing[*]}" >&2
    exit 1
  fi
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "setup: done"
