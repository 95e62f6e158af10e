#!/bin/sh
# The macOS linker of `cargo xtask dist` (xtask/src/dist.rs): LLVM's Mach-O linker, which rustc
# ships as rust-lld and which honours export lists (zig's ignores them, and then exports every
# global symbol). rustc's list names every #[no_mangle] function of the crate graph, fmi-sys's
# logger trampoline _callback_log among them, so that line goes first; the libraries then
# export the fmi2* and fmi3* functions alone. FOREARM_RUST_LLD names rust-lld,
# FOREARM_MACOS_LIBS the folder of the libSystem stubs.
set -eu
previous=
for arg in "$@"; do
    if [ "$previous" = -exported_symbols_list ]; then
        sed -i '/^_callback_log$/d' "$arg"
    fi
    previous=$arg
done
exec "$FOREARM_RUST_LLD" "$@" -L "$FOREARM_MACOS_LIBS"
