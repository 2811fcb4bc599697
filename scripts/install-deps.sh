#!/usr/bin/env bash
# Installs everything gda needs on a fresh Debian 12 machine: the toolchain,
# the libraries, WordNet, Chromium for browser tests, and the npm packages
# pinned in package-lock.json. Idempotent and non-interactive; run as root
# (or with sudo available).
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake ninja-build ccache pkg-config git curl ca-certificates
  clang                                  # libFuzzer targets
  libboost-dev libboost-system-dev       # Beast and Asio (header-only)
  libboost-math-dev                      # Student's t for the report's Welch tests (header-only use)
  nlohmann-json3-dev libsqlite3-dev sqlite3 libeigen3-dev
  libssl-dev                             # libcrypto: HMAC-SHA256, random bytes, content ids
  libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev libopencv-ml-dev
  libspdlog-dev libfmt-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libjemalloc-dev                        # gda's allocator: a fifth less CPU per turn in gda serve (scripts/loadtest)
  wordnet-base                           # word similarity for unknown words
  chromium chromium-driver               # browser tests
  procps                                 # pgrep/ps for the server tests
  # robot bridge (server/bridge/): ROS 1 through pkg-config, a master for its tests, speech out
  libroscpp-dev libstd-msgs-dev libmove-base-msgs-dev libactionlib-dev libactionlib-msgs-dev
  python3-rosmaster rosout espeak-ng
  # operations (deploy/): nginx in front of gda serve, systemd-analyze for the units, Slurm for sharded retrain
  nginx openssl systemd slurm-wlm munge
  time                                   # /usr/bin/time: CPU seconds in scripts/bench-shards
  valgrind                               # scripts/loadtest --callgrind 1: instructions a turn, which a busy machine does not move
)

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# Node.js and npm: use what the machine has (it may come from another source
# whose nodejs conflicts with Debian's npm); otherwise take Debian's.
command -v node >/dev/null 2>&1 || missing+=(nodejs)
command -v npm >/dev/null 2>&1 || missing+=(npm)

if [ ${#missing[@]} -gt 0 ]; then
  echo "install-deps: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "install-deps: all Debian packages present"
fi

# playwright-core, exactly as pinned in package-lock.json (it drives /usr/bin/chromium;
# it downloads no browser of its own).
if [ ! -d node_modules/playwright-core ] || ! npm ls --silent >/dev/null 2>&1; then
  npm ci --no-audit --no-fund --loglevel=error
fi
echo "install-deps: done"
