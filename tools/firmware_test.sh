#!/usr/bin/env bash
# make firmware-test: the Case 2 closed loop on an emulated Cortex-M4F, compared with the host.
#
# 1. installs what it needs: the Rust target thumbv7em-none-eabihf (rustup) and QEMU
#    (Debian's qemu-system-arm through apt-get, when missing and when run as root);
# 2. builds crates/arm_firmware (release, --locked: its own Cargo.lock);
# 3. runs it on QEMU's mps2-an386 (Cortex-M4) with -icount shift=0 (one instruction per
#    virtual ns) under a time limit, semihosting for output and exit status;
# 4. reports flash and static RAM of the ELF (Berkeley `size` semantics, tools/elf_size.py),
#    the instructions per tick and the stack's high-water mark (tools/firmware_cost.py), and
#    fails when case2_f32 is over the issue's budgets (64 KiB flash, 8 KiB static RAM,
#    2,000 instructions per tick with 4 obstacles);
# 5. compares with the host simulator (crates/arm_dyn/examples/firmware_reference.rs):
#    bit for bit with the host built on the same maths (--features libm), within the stated
#    bound with the host's default maths; the f32 run must reach the goal without contact.
# Outputs in target/firmware/.
set -euo pipefail
cd "$(dirname "$0")/.."

TARGET=thumbv7em-none-eabihf
FW=crates/arm_firmware
OUT=target/firmware
QEMU_TIMEOUT=${QEMU_TIMEOUT:-600}
mkdir -p "$OUT"

fail() { echo "firmware-test: $*" >&2; exit 1; }

if ! rustup target list --installed 2>/dev/null | grep -qx "$TARGET"; then
    rustup target add "$TARGET" || fail "cannot add the Rust target $TARGET (rustup target add $TARGET)"
fi
if ! command -v qemu-system-arm >/dev/null 2>&1; then
    if command -v apt-get >/dev/null 2>&1 && [ "$(id -u)" = 0 ]; then
        echo "firmware-test: installing qemu-system-arm (apt-get)"
        { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends qemu-system-arm >/dev/null; } \
            || fail "apt-get could not install qemu-system-arm"
    else
        fail "qemu-system-arm is missing and cannot be installed here (needs apt-get as root); install the Debian package qemu-system-arm"
    fi
fi

# From the crate's folder: its .cargo/config.toml (target, linker script) is found from
# the working directory, not from --manifest-path.
# case2_f32 in the release profile (opt-level "z", the size-budgeted firmware), case2_f64
# in the speed profile (opt-level 3; crates/arm_firmware/Cargo.toml says why).
(cd "$FW" && cargo clippy --release --locked -- -D warnings \
    && cargo build --release --locked --bin case2_f32 \
    && cargo build --profile speed --locked --bin case2_f64)
elf() { case "$1" in case2_f32) echo "$FW/target/$TARGET/release/$1" ;; *) echo "$FW/target/$TARGET/speed/$1" ;; esac; }

: >"$OUT/qemu.txt"
for fw in case2_f64 case2_f32; do
    echo "firmware-test: running $fw on qemu-system-arm -M mps2-an386 (limit ${QEMU_TIMEOUT}s)"
    status=0
    timeout "$QEMU_TIMEOUT" qemu-system-arm -M mps2-an386 -cpu cortex-m4 -nographic -monitor none -serial none \
        -semihosting-config enable=on,target=native -icount shift=0 -kernel "$(elf "$fw")" >"$OUT/$fw.txt" || status=$?
    cat "$OUT/$fw.txt"
    cat "$OUT/$fw.txt" >>"$OUT/qemu.txt"
    [ "$status" = 124 ] && fail "QEMU did not finish $fw within ${QEMU_TIMEOUT}s"
    [ "$status" = 0 ] || fail "$fw failed (QEMU exit status $status)"
done

# The issue's budgets for the f32 firmware (fail above them): flash (text + rodata + data)
# under 64 KiB, static RAM (data + bss) under 8 KiB, under 2,000 instructions per tick with
# 4 obstacles. The stack's high-water mark is printed beside them (not a section).
python3 tools/elf_size.py "$(elf case2_f64)" | tee "$OUT/size.txt"
python3 tools/elf_size.py "$(elf case2_f32)" --max-flash 65535 --max-ram 8191 | tee -a "$OUT/size.txt" \
    || fail "case2_f32 exceeds its flash or static RAM budget (64 KiB, 8 KiB)"
python3 tools/firmware_cost.py "$OUT/qemu.txt" --max-f32 1999 | tee "$OUT/cost.txt" \
    || fail "the f32 tick exceeds 2,000 instructions with 4 obstacles"

cargo run -q -p arm_dyn --profile test --features libm --example firmware_reference -- "$OUT/qemu.txt"
cargo run -q -p arm_dyn --profile test --example firmware_reference -- "$OUT/qemu.txt"
echo "firmware-test: ok"
