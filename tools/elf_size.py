#!/usr/bin/env python3
"""Flash and static RAM of an ELF file, as Berkeley ``size`` counts them (so no ARM binutils
are needed): allocated sections that are NOBITS are ``bss``, writable ones ``data``, the
others ``text``. Flash = text + data (initial values of data are stored in flash), static
RAM = data + bss (the stack, at the top of RAM, is not a section and not counted).

Usage: ``python3 tools/elf_size.py FILE.elf [--max-flash BYTES] [--max-ram BYTES]``; exits 1
when a given budget is exceeded.
"""

from __future__ import annotations

import argparse
import struct
import sys

SHF_WRITE, SHF_ALLOC, SHT_NOBITS = 0x1, 0x2, 8


def sizes(path: str) -> tuple[int, int, int]:
    data = open(path, "rb").read()
    if data[:4] != b"\x7fELF":
        raise SystemExit(f"{path}: not an ELF file")
    is64, little = data[4] == 2, data[5] == 1
    e = "<" if little else ">"
    if is64:
        shoff, = struct.unpack_from(e + "Q", data, 0x28)
        shentsize, shnum = struct.unpack_from(e + "HH", data, 0x3A)
    else:
        shoff, = struct.unpack_from(e + "I", data, 0x20)
        shentsize, shnum = struct.unpack_from(e + "HH", data, 0x2E)
    text = dat = bss = 0
    for i in range(shnum):
        off = shoff + i * shentsize
        if is64:
            _, sh_type, flags = struct.unpack_from(e + "IIQ", data, off)
            size, = struct.unpack_from(e + "Q", data, off + 0x20)
        else:
            _, sh_type, flags = struct.unpack_from(e + "III", data, off)
            size, = struct.unpack_from(e + "I", data, off + 0x14)
        if not flags & SHF_ALLOC:
            continue
        if sh_type == SHT_NOBITS:
            bss += size
        elif flags & SHF_WRITE:
            dat += size
        else:
            text += size
    return text, dat, bss


def main() -> int:
    p = argparse.ArgumentParser()
    p.add_argument("elf")
    p.add_argument("--max-flash", type=int)
    p.add_argument("--max-ram", type=int)
    a = p.parse_args()
    text, dat, bss = sizes(a.elf)
    flash, ram = text + dat, dat + bss
    print(f"size {a.elf}: text={text} data={dat} bss={bss} flash={flash} B ({flash / 1024:.1f} KiB) static_ram={ram} B")
    ok = True
    if a.max_flash is not None and flash > a.max_flash:
        print(f"  flash {flash} B exceeds the budget of {a.max_flash} B", file=sys.stderr)
        ok = False
    if a.max_ram is not None and ram > a.max_ram:
        print(f"  static RAM {ram} B exceeds the budget of {a.max_ram} B", file=sys.stderr)
        ok = False
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
