"""The part of the macOS binaries that can run here: nothing on this Linux machine loads a Mach-O
file, but the Unicorn CPU emulator (PyPI's unicorn) executes their machine code. The functions
that need no C library, `fmi2GetVersion`, `fmi2GetTypesPlatform` and `fmi3GetVersion`, are run
from the shipped bytes of every darwin slice (x86_64 and arm64 of `darwin64`, `x86_64-darwin`,
`aarch64-darwin`), with each segment mapped at its address as dyld would, and must return the
standard's strings. This checks that the entries of the export trie point at real code of the
slice's CPU and that its position-independent references resolve within the file's layout;
everything else in the binaries (instantiation, the solver) calls into libSystem and is only
read, not run (fmu-packaging/tests/darwin_binaries.rs).

A missing darwin binary fails under CI=true (a release without macOS is broken) and is a skip
elsewhere."""

from __future__ import annotations

import os
import struct
import zipfile

import pytest

import fmi3util
import util

CPU_X86_64 = 0x01000007
CPU_ARM64 = 0x0100000C
LC_SEGMENT_64 = 0x19
LC_DYLD_INFO_ONLY = 0x80000022
LC_DYLD_EXPORTS_TRIE = 0x80000033
SENTINEL = 0x7F00_0000  # the return address: emulation stops when the function returns there
STACK = 0x7E00_0000


def member(fmu, name):
    with zipfile.ZipFile(fmu) as z:
        if name not in z.namelist():
            msg = f"{fmu} has no {name}"
            if os.environ.get("CI") == "true":
                pytest.fail(f"{msg}: CI=true, a release without macOS is broken", pytrace=False)
            pytest.skip(f"{msg} (the darwin toolchain is not installed: scripts/cross/setup.sh darwin)")
        return z.read(name)


def slices(data):
    """(cputype, bytes) of each slice of a universal file, or of a thin one."""
    if struct.unpack_from(">I", data)[0] == 0xCAFEBABE:
        (n,) = struct.unpack_from(">I", data, 4)
        out = []
        for i in range(n):
            cpu, _sub, off, size, _align = struct.unpack_from(">5I", data, 8 + 20 * i)
            out.append((cpu, data[off : off + size]))
        return out
    return [(struct.unpack_from("<I", data, 4)[0], data)]


def uleb(b, at):
    v = shift = 0
    while True:
        byte = b[at]
        at += 1
        v |= (byte & 0x7F) << shift
        if byte < 0x80:
            return v, at
        shift += 7


def layout(m):
    """The segments (vmaddr, vmsize, fileoff, filesize) and the export trie of a thin file."""
    magic, cpu, _sub, _ft, ncmds, _size, _flags = struct.unpack_from("<7I", m)
    assert magic == 0xFEEDFACF
    segments, trie, at = [], None, 32
    for _ in range(ncmds):
        cmd, size = struct.unpack_from("<2I", m, at)
        if cmd == LC_SEGMENT_64:
            segments.append(struct.unpack_from("<4Q", m, at + 24))
        elif cmd == LC_DYLD_EXPORTS_TRIE:
            off, n = struct.unpack_from("<2I", m, at + 8)
            trie = m[off : off + n]
        elif cmd == LC_DYLD_INFO_ONLY:
            off, n = struct.unpack_from("<2I", m, at + 40)
            trie = m[off : off + n]
        at += size
    assert trie, "no export trie"
    return cpu, segments, trie


def export_address(trie, name):
    """Walks the trie along `name`; the terminal's address (an offset from the image base)."""
    node, rest = 0, name.encode()
    while True:
        term, at = uleb(trie, node)
        if not rest:
            assert term, f"{name} is a prefix, not an export"
            flags, at = uleb(trie, at)
            assert flags & 0x18 == 0, f"{name} is a re-export or a resolver (flags {flags:#x})"
            return uleb(trie, at)[0]
        at += term
        count = trie[at]
        at += 1
        for _ in range(count):
            end = trie.index(0, at)
            edge = trie[at:end]
            child, at = uleb(trie, end + 1)
            if rest.startswith(edge):
                node, rest = child, rest[len(edge) :]
                break
        else:
            raise AssertionError(f"{name} is not in the export trie")


def call(m, name):
    """Runs the exported function `name` (no arguments, returns a C string) of thin file `m`."""
    from unicorn import UC_ARCH_ARM64, UC_ARCH_X86, UC_MODE_64, UC_MODE_ARM, Uc
    from unicorn.arm64_const import UC_ARM64_REG_LR, UC_ARM64_REG_SP, UC_ARM64_REG_X0
    from unicorn.x86_const import UC_X86_REG_RAX, UC_X86_REG_RSP

    cpu, segments, trie = layout(m)
    uc = Uc(UC_ARCH_ARM64, UC_MODE_ARM) if cpu == CPU_ARM64 else Uc(UC_ARCH_X86, UC_MODE_64)
    page = 0x4000
    # One mapping over the whole image (x86_64 segments are 4 KiB apart, arm64 16 KiB), each
    # segment's file bytes at its address, the rest zero as dyld leaves it.
    used = [s for s in segments if s[1] > 0]
    start = min(s[0] for s in used) // page * page
    end = -(-max(s[0] + s[1] for s in used) // page) * page
    assert end < STACK, "the image overlaps the emulator's stack"
    uc.mem_map(start, end - start)
    for vmaddr, _vmsize, fileoff, filesize in used:
        uc.mem_write(vmaddr, m[fileoff : fileoff + filesize])
    uc.mem_map(STACK, 0x10000)
    uc.mem_map(SENTINEL, page)
    sp = STACK + 0x8000
    if cpu == CPU_ARM64:
        uc.reg_write(UC_ARM64_REG_SP, sp)
        uc.reg_write(UC_ARM64_REG_LR, SENTINEL)
    else:
        sp -= 8
        uc.mem_write(sp, struct.pack("<Q", SENTINEL))
        uc.reg_write(UC_X86_REG_RSP, sp)
    uc.emu_start(export_address(trie, "_" + name), SENTINEL, count=10_000)
    pointer = uc.reg_read(UC_ARM64_REG_X0 if cpu == CPU_ARM64 else UC_X86_REG_RAX)
    text = bytes(uc.mem_read(pointer, 32))
    return text[: text.index(0)].decode()


FMI2 = [(util.FMU, "pilot_valve"), (util.FMU.parent / "pump_circuit.fmu", "pump_circuit")]


@pytest.mark.parametrize("fmu,model_id", FMI2, ids=["pilot_valve", "pump_circuit"])
def test_fmi2_darwin64_slices_return_the_standard_strings(fmu, model_id):
    assert fmu.is_file(), f"{fmu} is missing: cargo run --release -p fmu-packaging"
    fat = member(fmu, f"binaries/darwin64/{model_id}.dylib")
    got = {cpu: (call(m, "fmi2GetVersion"), call(m, "fmi2GetTypesPlatform")) for cpu, m in slices(fat)}
    assert got == {CPU_X86_64: ("2.0", "default"), CPU_ARM64: ("2.0", "default")}, got


@pytest.mark.parametrize("folder,cpu", [("x86_64-darwin", CPU_X86_64), ("aarch64-darwin", CPU_ARM64)])
def test_fmi3_darwin_binaries_return_the_version(folder, cpu):
    thin = member(fmi3util.require(), f"binaries/{folder}/pilot_valve.dylib")
    [(got_cpu, m)] = slices(thin)
    assert got_cpu == cpu
    assert call(m, "fmi3GetVersion") == "3.0"


def test_a_name_outside_the_trie_is_not_found():
    """The trie walk fails for a name the binary does not export (so a pass above means the
    names were found, not that any address was taken)."""
    fmu = fmi3util.require()
    thin = member(fmu, "binaries/aarch64-darwin/pilot_valve.dylib")
    _, _, trie = layout(thin)
    with pytest.raises(AssertionError, match="not in the export trie"):
        export_address(trie, "_fmi3NotAFunction")
    with pytest.raises(AssertionError, match="not in the export trie"):
        export_address(trie, "_fmi2GetVersion")
