#!/usr/bin/env bash
# Installs the Debian packages the tests need, if missing: libtbb12 (ecospy's native
# library links against libtbb.so.12); under CI=true also chromium (the FMU page test).
# Needs root or sudo; idempotent.
set -euo pipefail
need=()
ldconfig -p 2>/dev/null | grep -q 'libtbb.so.12' || need+=(libtbb12)
# CI only: chromium for tests/python/test_pages.py (elsewhere it is SKIPPED when absent)
if [ "${CI:-}" = true ] && ! command -v chromium >/dev/null; then need+=(chromium); fi
[ ${#need[@]} -eq 0 ] && exit 0
echo "installing Debian packages: ${need[*]}"
if [ "$(id -u)" -eq 0 ]; then sudo=""; else sudo="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${need[@]}" >/dev/null
