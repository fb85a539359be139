#!/usr/bin/env bash
# The aarch64 Linux wheel of src/python/dist.sh, imported and its planet built under
# qemu-user by Debian's aarch64 Python 3.11 and numpy, bit for bit against the x86-64
# wheel's planet on this machine (tests/tools/wheel_planet.py writes both). The aarch64
# Python is Debian's own packages, downloaded by apt into target/aarch64-python (the host's
# dpkg is not touched) and unpacked there. src/python/dist.sh runs it; by hand:
#   bash tests/cross_aarch64_python.sh X86_64.whl AARCH64.whl
set -euo pipefail
cd "$(dirname "$0")/.."
source .ci/env.sh
[ $# -eq 2 ] || { echo "usage: bash tests/cross_aarch64_python.sh X86_64.whl AARCH64.whl" >&2; exit 2; }
x86=$(realpath "$1"); arm=$(realpath "$2")
command -v qemu-aarch64-static >/dev/null 2>&1 || lp_apt tests/cross_aarch64_python.sh qemu-user-static
target_dir=$(lp_target_dir)
sysroot="$target_dir/aarch64-python"
if [ ! -x "$sysroot/root/usr/bin/python3.11" ]; then
  rm -rf "$sysroot"
  mkdir -p "$sysroot/lists/partial" "$sysroot/cache/archives/partial" "$sysroot/root"
  touch "$sysroot/status"
  apt=(-o APT::Architecture=arm64 -o APT::Architectures::=arm64 -o Dir::State::Lists="$sysroot/lists"
       -o Dir::Cache="$sysroot/cache" -o Dir::State::status="$sysroot/status" -o Debug::NoLocking=1)
  apt-get "${apt[@]}" update -qq
  apt-get "${apt[@]}" install -y -qq --download-only --no-install-recommends python3.11 python3-numpy >/dev/null
  for deb in "$sysroot"/cache/archives/*.deb; do dpkg-deb -x "$deb" "$sysroot/root"; done
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
python3 -m zipfile -e "$x86" "$work/x86_64"
python3 -m zipfile -e "$arm" "$work/aarch64"
PYTHONPATH="$work/x86_64" /usr/bin/python3 tests/tools/wheel_planet.py "$work/x86_64.bin"
# numpy's BLAS sits where Debian's alternatives would link it.
qemu-aarch64-static -L "$sysroot/root" \
  -E LD_LIBRARY_PATH=/usr/lib/aarch64-linux-gnu/blas:/usr/lib/aarch64-linux-gnu/lapack \
  -E PYTHONPATH="$work/aarch64" \
  "$sysroot/root/usr/bin/python3.11" tests/tools/wheel_planet.py "$work/aarch64.bin"
if cmp "$work/x86_64.bin" "$work/aarch64.bin"; then
  echo "tests/cross_aarch64_python.sh: ok: the aarch64 wheel's planet ($(stat -c %s "$work/aarch64.bin") bytes) is the x86-64 wheel's, bit for bit"
else
  echo "tests/cross_aarch64_python.sh: the aarch64 wheel's planet differs from the x86-64 wheel's" >&2
  exit 1
fi
