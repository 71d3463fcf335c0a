#!/usr/bin/env bash
# Footprint report of the autopilot firmware on the Cortex-M4F (QEMU mps2-an386).
#
#   scripts/fw-footprint.sh [--steps N] [--strict]
#
# Prints:
#   * section sizes of the release autopilot firmware as shipped (no instrumentation), from
#     llvm-size; flash = .vector_table + .text + .rodata + .data (initial values),
#     static RAM = .data + .bss + .uninit;
#   * whether it links within the budget map memory-budget.x (64 KiB flash, 16 KiB RAM; D-CORE-01) — the
#     linker's own verdict. Sizes are read from a link with the whole-board map (memory-board.x),
#     so they are known even when the budget link fails; the code is the same, only the region
#     lengths differ;
#   * the stack high-water mark: the `footprint` build paints the stack at boot and reads it back
#     when the host ends the run, and RAM including the stack;
#   * instructions per autopilot step (decode + step + encode + UART writes): SysTick under QEMU
#     `-icount shift=0` (40 instructions per tick, checked against a calibration loop at boot),
#     mean and maximum over a closed-loop berthing run of N steps (default 1500) driven by the host
#     harness (firmware/host-harness, `pil-twin`), whose replies are checked byte for byte on the way.
# Targets (D-CORE-01, D-CORE-36): flash <= 64 KiB, RAM incl. stack <= 16 KiB, <= 32,768 instructions per step. With
# --strict the script exits non-zero when a target is missed.
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
FW="$ROOT/firmware/mps2-an386"
STEPS=1500
STRICT=0
while (($#)); do
    case "$1" in
        --steps) STEPS="$2"; shift 2 ;;
        --strict) STRICT=1; shift ;;
        *) echo "usage: $0 [--steps N] [--strict]" >&2; exit 2 ;;
    esac
done
FLASH_BUDGET=65536
RAM_BUDGET=16384
INSTR_BUDGET=32768

SIZE="$(rustc --print sysroot)/lib/rustlib/$(rustc -vV | sed -n 's/^host: //p')/bin/llvm-size"
if [[ ! -x "$SIZE" ]]; then
    if command -v arm-none-eabi-size >/dev/null; then SIZE=arm-none-eabi-size
    else echo "footprint: need llvm-size (rustup component add llvm-tools) or arm-none-eabi-size" >&2; exit 1; fi
fi

cd "$FW"
unset FIRMWARE_MEMORY_X    # the budget link below must use memory-budget.x
log=$(mktemp)
trap 'rm -f "$log"' EXIT
if cargo build --locked --release --bin autopilot >"$log" 2>&1; then
    BUDGET_LINK="links within memory-budget.x"
    BUDGET_OK=1
else
    if ! grep -q "will not fit in region\|overflowed by" "$log"; then cat "$log"; exit 1; fi
    BUDGET_LINK="does NOT link within memory-budget.x: $(grep -o "will not fit in region '[A-Z]*'" "$log" | sort -u | sed "s/will not fit in region //" | tr '\n' ' ')overflows"
    BUDGET_OK=0
fi
FIRMWARE_MEMORY_X=memory-board.x cargo build --locked --release --bin autopilot --target-dir target/board -q
FIRMWARE_MEMORY_X=memory-board.x cargo build --locked --release --bin autopilot --features footprint \
    --target-dir target/footprint -q
# The harness is a member of the host workspace: its binary lands in $ROOT/target.
(cd "$ROOT" && cargo build --locked --release -p fw-host-harness --bin pil-twin -q)

ELF="$FW/target/board/thumbv7em-none-eabihf/release/autopilot"
section() { "$SIZE" -A "$ELF" | awk -v s="$1" '$1 == s { print $2; f = 1 } END { if (!f) print 0 }'; }
VT=$(section .vector_table); TEXT=$(section .text); RODATA=$(section .rodata)
DATA=$(section .data); BSS=$(section .bss); UNINIT=$(section .uninit)
FLASH=$((VT + TEXT + RODATA + DATA))
STATIC_RAM=$((DATA + BSS + UNINIT))

RUN=$("$ROOT/target/release/pil-twin" --icount --footprint --steps "$STEPS" \
    "$FW/target/footprint/thumbv7em-none-eabihf/release/autopilot")
LINE=$(grep '^footprint:' <<<"$RUN")
field() { sed -n "s/.* $1=\([^ ]*\).*/\1/p" <<<"$LINE"; }
STEPS_RUN=$(field steps); MEAN=$(field instr_mean); MAX=$(field instr_max)
STACK=$(field stack_used); CAL=$(field calibration)
RAM=$((STATIC_RAM + STACK))
[[ "$CAL" == ok ]] || { echo "footprint: SysTick calibration failed: counts are not instruction counts" >&2; exit 1; }

verdict() { if (($1 <= $2)); then echo "within"; else echo "OVER"; fi; }
printf 'Firmware footprint: autopilot on Cortex-M4F (thumbv7em-none-eabihf, opt-level "s", fat LTO)\n'
printf '  %-13s %7d B\n' .vector_table "$VT" .text "$TEXT" .rodata "$RODATA" .data "$DATA" .bss "$BSS" .uninit "$UNINIT"
printf '  %-13s %7d B  (%s the %d B target; the release build %s)\n' flash "$FLASH" "$(verdict "$FLASH" $FLASH_BUDGET)" $FLASH_BUDGET "$BUDGET_LINK"
printf '  %-13s %7d B  (measured high-water mark, stack painting)\n' stack "$STACK"
printf '  %-13s %7d B  (.data + .bss + .uninit + stack; %s the %d B target)\n' RAM "$RAM" "$(verdict "$RAM" $RAM_BUDGET)" $RAM_BUDGET
printf '  %-13s %7d    (mean over %d steps, SysTick under -icount shift=0)\n' instr/step "$MEAN" "$STEPS_RUN"
printf '  %-13s %7d    (max; %s the %d target; +-40 per node call)\n' instr/step "$MAX" "$(verdict "$MAX" $INSTR_BUDGET)" $INSTR_BUDGET
if ((STRICT)) && { ((BUDGET_OK == 0)) || ((FLASH > FLASH_BUDGET)) || ((RAM > RAM_BUDGET)) || ((MAX > INSTR_BUDGET)); }; then
    echo "footprint: a target is missed" >&2
    exit 1
fi
