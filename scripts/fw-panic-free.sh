#!/usr/bin/env bash
# Proof that the release autopilot firmware has no panicking path.
#
# The `panic-never` feature replaces the panic handler with a call to an undefined symbol. After
# LTO and dead-code elimination, the handler is referenced only if some panicking branch
# (an index out of bounds, an unwrap, an arithmetic overflow check, ...) survived in code that
# the firmware can reach, and then the link fails naming `panic-never`.
#
# 1. `step-proof` (Autopilot::new and Autopilot::step on opaque inputs, no framing) must link
#    -> the control logic has no panic path for any input.
# 2. The autopilot firmware (node: framing + session + step) must link -> none in the whole
#    firmware; checked for both math backends (libm, the default, and micromath).
# 3. The autopilot firmware plus one deliberate out-of-bounds index (`panic-never-canary`) must
#    FAIL to link with the panic-never error -> the check is not vacuous.
# All are run; the exit status is non-zero if any fails. Linked with the whole-board memory
# map (memory-board.x) so that a build over the flash budget is still checked for panics.
#
# Usage: scripts/fw-panic-free.sh        (exit 0 = proven; non-zero = a panic path, or a broken check)
set -euo pipefail
cd "$(dirname "$0")/../firmware/mps2-an386"

TARGET_DIR=target/panic-never
export FIRMWARE_MEMORY_X=memory-board.x
log=$(mktemp)
trap 'rm -f "$log"' EXIT
failed=0

# Prints where the panicking branches of a normal (panicking) build of $1 (with features $2) come
# from: for every call to a core panic function, the innermost inlined frame outside the Rust
# standard library (addr2line -i on the DWARF line tables). Calls inside the standard library's
# own formatting code have no such frame and are left out: they are reachable only through a
# panic message.
panic_sites() {
    local bin=$1 features=$2 objdump elf dir=target/board${2:+-$2}
    objdump="$(rustc --print sysroot)/lib/rustlib/$(rustc -vV | sed -n 's/^host: //p')/bin/llvm-objdump"
    [[ -x "$objdump" ]] && command -v addr2line >/dev/null || return 0
    cargo build --locked --release --bin "$bin" ${features:+--features "$features"} --target-dir "$dir" -q 2>/dev/null || return 0
    elf="$dir/thumbv7em-none-eabihf/release/$bin"
    echo "  panicking branches, by the first frame outside the standard library (count, function, file:line):"
    "$objdump" -d -C --no-show-raw-insn "$elf" |
        awk '/\tbl\t.*<(core::panicking|core::slice::index|core::option::unwrap_failed|core::result::unwrap_failed|core::option::expect_failed)/ { sub(":", "", $1); print "0x" $1 }' |
        xargs -r addr2line -a -i -f -C -e "$elf" |
        awk '/^0x[0-9a-f]+$/ { if (fn != "") print fn; fn = ""; done = 0; next }
             { if (name == "") { name = $0; next } loc = $0
               if (!done && loc !~ /^\/rustc\//) { n = split(loc, p, "/"); fn = name "  " p[n-1] "/" p[n]; done = 1 }
               name = "" }
             END { if (fn != "") print fn }' |
        sed 's/::h[0-9a-f]\{16\}//' | sort | uniq -c | sort -rn | sed 's/^/   /'
}

# prove BIN WHAT [FEATURE]: BIN, built with the panic-never handler (and FEATURE), must link.
prove() {
    local bin=$1 what=$2 extra=${3:-}
    echo "panic-free: $bin${extra:+ ($extra)}: building with the panic-never handler ($what)"
    if cargo build --locked --release --bin "$bin" --features "panic-never${extra:+,$extra}" \
            --target-dir "$TARGET_DIR${extra:+-$extra}" >"$log" 2>&1; then
        echo "panic-free: ok: $bin${extra:+ ($extra)} links without any panicking path"
    elif grep -q "error(panic-never)" "$log"; then
        echo "panic-free: FAILED: $bin${extra:+ ($extra)} contains a panicking branch" >&2
        panic_sites "$bin" "$extra"
        failed=1
    else
        cat "$log"
        echo "panic-free: FAILED: the $bin build failed for another reason" >&2
        failed=1
    fi
}

prove step-proof "the control step alone"
prove autopilot "the whole firmware: framing, session and step"
prove autopilot "the whole firmware, micromath backend" micromath
prove autopilot-nmea "the NMEA build: sentence reader, aggregator, ZDA clock, route exchange, step, alerts, ROR/PRC/TRC/HTD/ALF/ALC writers" nmea

echo "panic-free: control: the autopilot build with one deliberate panicking branch must not link"
if cargo build --locked --release --bin autopilot --features panic-never,panic-never-canary \
        --target-dir "$TARGET_DIR" >"$log" 2>&1; then
    echo "panic-free: FAILED: the canary build linked, so the check proves nothing" >&2
    failed=1
elif ! grep -q "error(panic-never)" "$log"; then
    cat "$log"
    echo "panic-free: FAILED: the canary build failed, but not with the panic-never link error" >&2
    failed=1
else
    echo "panic-free: ok: the canary's panicking branch is caught at link time"
fi
exit $failed
