#!/usr/bin/env bash
# Installs the cross toolchains for the win64 and aarch64-Linux binaries from Debian's
# packages only (no rustup downloads), if missing; idempotent and fast when installed:
#   rustc-web, cargo-web (bookworm-security: /usr/bin/rustc, /usr/bin/cargo),
#   rust-web-src (std sources: win64 std is built with -Zbuild-std),
#   libstd-rust-web-dev:arm64 (the aarch64 std; adds the arm64 dpkg architecture),
#   gcc-mingw-w64-x86-64, gcc-aarch64-linux-gnu, libc6-dev-arm64-cross (linkers),
#   binutils-mingw-w64-x86-64 (objdump for the DLL tables), qemu-user, wine64 (test runners).
# About 480 MB download, 2.4 GB installed, a few minutes. Needs root or sudo and Debian
# (bookworm) packages. Nothing else installs it on its own: scripts/main.sh uses what is
# present, scripts/test.sh installs it under CI (CI=true) only.
# `--check` only reports what is missing (exit 1 if anything is).
set -euo pipefail
pkgs=(rustc-web cargo-web rust-web-src libstd-rust-web-dev:arm64
      gcc-mingw-w64-x86-64 binutils-mingw-w64-x86-64 gcc-aarch64-linux-gnu
      libc6-dev-arm64-cross qemu-user wine64)
status=$(dpkg-query -W -f='${binary:Package} ${db:Status-Abbrev}\n' "${pkgs[@]}" 2>/dev/null || true)
need=()
for p in "${pkgs[@]}"; do
    grep -qxE "${p}(:amd64)? ii *" <<<"$status" || need+=("$p")
done
if [ ${#need[@]} -eq 0 ]; then
    [ "${1:-}" = "--check" ] || echo "cross toolchain: installed"
    exit 0
fi
if [ "${1:-}" = "--check" ]; then
    echo "cross toolchain: missing ${need[*]} (install: bash scripts/cross-toolchain.sh)"
    exit 1
fi
sudo=
if [ "$(id -u)" -ne 0 ]; then
    if command -v sudo >/dev/null && sudo -n true 2>/dev/null; then
        sudo=sudo
    else
        echo "cross toolchain: missing ${need[*]}; installing needs root: sudo bash scripts/cross-toolchain.sh" >&2
        exit 1
    fi
fi
if ! command -v apt-get >/dev/null || ! command -v dpkg >/dev/null; then
    echo "cross toolchain: missing ${need[*]}; the script installs Debian packages and this system has no apt-get/dpkg" >&2
    exit 1
fi
echo "cross toolchain: installing ${need[*]}"
export DEBIAN_FRONTEND=noninteractive
if ! dpkg --print-foreign-architectures | grep -qx arm64; then
    $sudo dpkg --add-architecture arm64
fi
$sudo apt-get update -qq
# Adding arm64 may upgrade libc6:amd64 to the arm64 point release (multiarch needs equal versions).
$sudo apt-get install -y -qq --no-install-recommends "${need[@]}" >/dev/null
echo "cross toolchain: installed"
