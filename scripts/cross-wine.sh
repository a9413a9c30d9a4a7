#!/usr/bin/env bash
# Runs a Windows program under wine64, headless, in a project-local prefix (<target>/wine),
# creating the prefix on first use and installing the TEST-ONLY bcryptprimitives.dll
# stand-in (tests/cross/bcryptprimitives.c; wine 8 lacks that DLL, real Windows 10+ has it).
# The cargo runner of x86_64-pc-windows-gnu (.cargo/config.toml) and the wine side of
# tests/cross/test_cross.py.   usage: scripts/cross-wine.sh PROGRAM.exe [ARGS...]
#   scripts/cross-wine.sh --server-start   prepares the prefix and starts a persistent
#                                          wineserver (no exit race between test programs)
#   scripts/cross-wine.sh --server-stop    stops it (wineserver -k)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
wine=${SERVO_WINE:-$(command -v wine64 || echo /usr/lib/wine/wine64)}
export WINEPREFIX=${WINEPREFIX:-${CARGO_TARGET_DIR:-$root/target}/wine}
export WINEDEBUG=${WINEDEBUG:--all}
export WINEDLLOVERRIDES=${WINEDLLOVERRIDES:-mscoree,mshtml=}  # no Mono/Gecko install prompts
[ -x "$wine" ] || { echo "cross-wine: $wine not found (bash scripts/cross-toolchain.sh)" >&2; exit 127; }
dll=$WINEPREFIX/drive_c/windows/system32/bcryptprimitives.dll
src=$root/tests/cross/bcryptprimitives.c
if [ ! -f "$dll" ] || [ "$src" -nt "$dll" ]; then
    mkdir -p "$(dirname "$WINEPREFIX")"
    (
        flock 9
        if [ ! -f "$WINEPREFIX/system.reg" ]; then
            "$wine" wineboot --init >/dev/null 2>&1
            "$(dirname "$wine")/wineserver" -w 2>/dev/null || true
        fi
        if [ ! -f "$dll" ] || [ "$src" -nt "$dll" ]; then
            x86_64-w64-mingw32-gcc -O2 -Wall -Werror -shared -o "$dll.tmp" "$src" -lbcrypt
            mv "$dll.tmp" "$dll"
        fi
    ) 9>"$WINEPREFIX.lock"
fi
wineserver=$(dirname "$wine")/wineserver
case "${1:-}" in
    # A wineserver exits a moment after its last client; a test program starting in that
    # moment can lose its server ("wine client error:0: recvmsg: Connection reset by
    # peer"). A persistent server (-p) for the whole test run closes that window.
    # The session's services (winedevice.exe, ...) start with the first program and live
    # as long as the server: started here with /dev/null as stdio, they cannot hold the
    # output pipe of a later test program open (cargo would wait on it forever).
    --server-start)
        "$wineserver" -p </dev/null >/dev/null 2>&1 || true
        "$wine" wineboot </dev/null >/dev/null 2>&1
        exit 0 ;;
    --server-stop) "$wineserver" -k 2>/dev/null || true; exit 0 ;;
esac
exec "$wine" "$@"
