/* Test-only stand-in for bcryptprimitives.dll, which Debian 12's wine 8.0 lacks: Rust's std
 * for Windows imports ProcessPrng from it (Windows 10 and later have it). Forwards to
 * BCryptGenRandom. `cargo xtask cross` builds it with zig cc next to the master it runs under
 * wine (xtask/src/cross.rs); it is never part of an FMU. */
#include <windows.h>
#include <bcrypt.h>

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length) {
    while (length > 0) {
        ULONG chunk = length > 0x40000000 ? 0x40000000 : (ULONG)length;
        if (BCryptGenRandom(NULL, data, chunk, BCRYPT_USE_SYSTEM_PREFERRED_RNG) != 0) {
            return FALSE;
        }
        data += chunk;
        length -= chunk;
    }
    return TRUE;
}
