#!/bin/sh
# tools/deb_install_check.sh [DEB_DIR]: installs pneuma_VERSION_amd64.deb (from cpack -G DEB,
# default build/sdk/deb, where `ctest -L sdk` leaves it) with `apt-get install ./pneuma_*.deb`
# into a bare Debian 12 and runs the demo graph there. It uses, in this order, a container
# engine that answers (docker, podman: image debian:12) or, as root, a debootstrap'ed
# bookworm in a temporary folder entered with chroot. Exit 0: installed and ran; 1: failed;
# 77: nothing here can make a bare Debian 12 (the ctest sdk tests check the package's file
# list and Depends instead).
set -eu
dir=$(cd "${1:-build/sdk/deb}" && pwd)
deb=$(ls "$dir"/pneuma_*_amd64.deb 2>/dev/null | head -n 1)
[ -n "$deb" ] || { echo "deb_install_check: no pneuma_*_amd64.deb in $dir (run cpack -G DEB first)" >&2; exit 1; }
name=$(basename "$deb")
# what runs inside: install by path (apt resolves the Depends), then the demo and its log
inside="set -e; export DEBIAN_FRONTEND=noninteractive; cd /debs; apt-get update -qq;
apt-get install -y -qq --no-install-recommends ./$name >/dev/null; pneuma --version;
pneuma run /usr/share/pneuma/configs/examples/demo.yaml --log /tmp/demo.csv; head -n 3 /tmp/demo.csv;
test \$(wc -l < /tmp/demo.csv) -eq 5001"

for engine in docker podman; do
  if command -v "$engine" >/dev/null 2>&1 && "$engine" info >/dev/null 2>&1; then
    echo "deb_install_check: $name in a $engine container of debian:12"
    exec "$engine" run --rm -v "$dir:/debs:ro" debian:12 sh -c "$inside"
  fi
done

if [ "$(id -u)" = 0 ] && command -v debootstrap >/dev/null 2>&1; then
  root=$(mktemp -d /tmp/pneuma-bookworm.XXXXXX)
  trap 'umount "$root/proc" 2>/dev/null || true; rm -rf "$root" "$root.log"' EXIT
  echo "deb_install_check: debootstrap bookworm into $root (a few minutes)"
  debootstrap --variant=minbase bookworm "$root" >"$root.log" 2>&1 || { tail -n 20 "$root.log" >&2; exit 1; }
  mkdir -p "$root/debs" && cp "$deb" "$root/debs/"
  cp /etc/resolv.conf "$root/etc/resolv.conf"
  mount -t proc proc "$root/proc"
  echo "deb_install_check: $name in the chroot"
  chroot "$root" sh -c "$inside"
  exit $?
fi

echo "deb_install_check: skipped: no container engine answers and debootstrap (as root) is not here" >&2
exit 77
