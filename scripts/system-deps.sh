#!/usr/bin/env bash
# The system packages some tests need, installed from Debian's packages where possible:
#   libtbb12   ecospy's native library links against libtbb.so.12 (the ecos tests)
#   valgrind   scripts/memcheck.sh
#   chromium   the headless test of the FMUs' documentation pages (installed under CI only)
# What is present is used as is. What is missing is installed when this can install
# (root, or sudo without a password, and apt-get); otherwise one line per package says
# `SKIPPED: ...` with what it costs and how to add it, and the script succeeds: the tests that
# need the package then skip with the same reason. Under CI (CI=true) every package is
# required: a package that cannot be installed fails the script.
# Idempotent; `--check` only reports (exit 1 if anything is missing).
set -euo pipefail
ci=false
[ "${CI:-}" = true ] && ci=true

# package | how to see it is present | what needs it
# ldconfig lives in /sbin or /usr/sbin, which an ordinary user's PATH may lack
ldconfig_p() {
    local l
    for l in ldconfig /sbin/ldconfig /usr/sbin/ldconfig; do
        command -v "$l" >/dev/null && { "$l" -p; return; }
    done
}
have_libtbb12() { ldconfig_p 2>/dev/null | grep 'libtbb\.so\.12' >/dev/null; }  # no -q: an early exit of grep would make ldconfig's SIGPIPE fail the pipe (pipefail)
have_valgrind() { command -v valgrind >/dev/null; }
have_chromium() { command -v chromium >/dev/null || command -v chromium-browser >/dev/null; }
declare -A why=(
    [libtbb12]="ecospy's native library needs libtbb.so.12: the ecos master tests are skipped"
    [valgrind]="scripts/memcheck.sh (valgrind memcheck of the C ABI) is skipped"
    [chromium]="the headless-browser test of the FMU documentation pages is skipped"
)
pkgs=(libtbb12 valgrind)
# chromium is large: installed where CI asks for it, used where present
$ci && pkgs+=(chromium)

need=()
for p in "${pkgs[@]}"; do "have_$p" || need+=("$p"); done
if [ "${1:-}" = "--check" ]; then
    [ ${#need[@]} -eq 0 ] && { echo "system packages: present"; exit 0; }
    echo "system packages: missing ${need[*]} (install: sudo bash scripts/system-deps.sh)"
    exit 1
fi
if ! $ci && ! have_chromium; then
    echo "SKIPPED: chromium not installed: ${why[chromium]} (apt-get install chromium adds it)"
fi
[ ${#need[@]} -eq 0 ] && { echo "system packages: present (${pkgs[*]})"; exit 0; }

sudo=
if [ "$(id -u)" -ne 0 ]; then
    if command -v sudo >/dev/null && sudo -n true 2>/dev/null; then sudo=sudo; else sudo=none; fi
fi
if [ "$sudo" = none ] || ! command -v apt-get >/dev/null; then
    reason=$([ "$sudo" = none ] && echo "not root (and no password-less sudo)" || echo "no apt-get")
    if $ci; then
        echo "system-deps.sh: CI=true needs ${need[*]}, which cannot be installed here: $reason" >&2
        exit 1
    fi
    for p in "${need[@]}"; do
        echo "SKIPPED: $p not installed ($reason): ${why[$p]} (sudo bash scripts/system-deps.sh adds it)"
    done
    exit 0
fi
echo "installing Debian packages: ${need[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${need[@]}" >/dev/null
for p in "${need[@]}"; do
    "have_$p" || { echo "system-deps.sh: $p installed but not found" >&2; exit 1; }
done
