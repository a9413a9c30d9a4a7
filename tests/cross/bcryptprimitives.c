/* TEST-ONLY stand-in for Windows' bcryptprimitives.dll, installed into the project-local wine
 * prefix by scripts/cross-wine.sh. Never shipped in an FMU.
 *
 * Why: the Rust std (>= 1.78) on x86_64-pc-windows-gnu imports ProcessPrng from
 * bcryptprimitives.dll (present on Windows 10 and newer); wine 8 has no such DLL, so
 * LoadLibrary of the FMU's DLL fails there with error 126. This DLL provides the one
 * function through BCryptGenRandom (which wine has), with the documented semantics:
 * fill `data` with `len` random bytes, return TRUE. */
#include <windows.h>
#include <bcrypt.h>

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T len) {
    while (len > 0) {
        ULONG n = len > 0x40000000 ? 0x40000000 : (ULONG)len;
        if (!BCRYPT_SUCCESS(BCryptGenRandom(NULL, data, n, BCRYPT_USE_SYSTEM_PREFERRED_RNG)))
            return FALSE;
        data += n;
        len -= n;
    }
    return TRUE;
}
