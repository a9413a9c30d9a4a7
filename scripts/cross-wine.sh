#!/usr/bin/env bash
# Runs a Windows program under wine64, headless, in a project-local prefix (<target>/wine),
# creating the prefix on first use and installing the TEST-ONLY bcryptprimitives.dll
# stand-in (tests/cross/bcryptprimitives.c; wine 8 lacks that DLL, real Windows 10+ has it).
# The cargo runner of x86_64-pc-windows-gnu (.cargo/config.toml) and the wine side of
# tests/cross/test_cross.py.   usage: scripts/cross-wine.sh PROGRAM.exe [ARGS...]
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
exec "$wine" "$@"
