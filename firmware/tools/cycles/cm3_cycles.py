#!/usr/bin/python3
"""Cycle estimate for the Cortex-M3 of an Arduino Due (SAM3X8E, 84 MHz) from a QEMU
execution profile (cycle_trace_plugin.cpp) and the image's disassembly.

Every figure is a range, optimistic to pessimistic. The model and its sources:

Core: ARM Cortex-M3 Technical Reference Manual r2p1 (DDI 0337I), Table 3.1 "Cortex-M3
instruction set summary" (cycle counts at zero wait states):
  * data processing, MOVW/MOVT, bit-field, extend, saturate, CLZ, REV: 1 cycle
  * MUL 1; MLA, MLS 2; UMULL/SMULL 3 to 5; UMLAL/SMLAL 4 to 7 (early termination on the
    operands' magnitude; the trace has no register values, so the range is kept)
  * SDIV/UDIV 2 to 12 (early termination)
  * LDR/STR (single, any width) 2; "neighbouring load and store single instructions can
    pipeline their address and data phases", completing in 1 cycle: optimistic 1 for a
    single load/store that follows one, pessimistic 2 always; "LDR Rx,[PC,#imm] might add a
    cycle because of contention with the fetch unit": pessimistic +1 for literal loads
  * LDRD/STRD 1 + N = 3; LDM/STM/PUSH/POP 1 + N (N registers)
  * a taken branch or any write of the PC (B, BL, BX, BLX, CBZ/CBNZ, POP {..pc}, LDR pc,
    TBB/TBH = 2 + P): + P, the pipeline refill, "1 to 3 depending on the alignment and width
    of the target instruction": optimistic P = 1, pessimistic P = 3. A not-taken conditional
    branch costs 1
  * IT: folded (0) optimistic, 1 pessimistic; MRS/MSR/CPS 1 to 2; DMB/DSB/ISB 1 to 4
  * conditional instructions that fail their condition are charged as executed (pessimistic;
    the profile cannot tell)

Flash (SAM3X8E datasheet, Enhanced Embedded Flash Controller): 128-bit (16-byte) reads, two
128-bit buffers for sequential code prefetch, a buffer for data; at 84 MHz the Due runs
FWS = 4, i.e. A = FWS + 1 = 5 cycles per flash read (Arduino's SystemInit writes
EEFC_FMR_FWS(4)). The buffer organisation is taken from the datasheet's EEFC chapter as
recalled; its text was not at hand when this was written (the TRM's table was checked).
Modelled as:
  * sequential fetch: the next line is prefetched while the current one executes, so moving
    into a new line stalls max(0, A - cycles executed in the previous line segment) (both
    bounds: a bandwidth limit of 16 bytes per A cycles)
  * taken branch: no penalty if the target line is buffered: optimistic the branch's own
    line, the next (prefetched) or the previous one; pessimistic only its own line. Otherwise
    + FWS (optimistic) or + 2 FWS (pessimistic: a prefetch in progress finishes first), plus A
    more if the target instruction straddles two lines (pessimistic)
  * data reads from flash (literal pools, .rodata; counted by the plugin): optimistic + FWS
    per change of 16-byte line (the data buffer hits within a line), pessimistic + FWS per read
    plus + FWS per line change (the read competes with the code prefetch)
SRAM (code in a .ramfunc section, zero wait states, on the System bus): no fetch stalls and no
branch-target penalty optimistic; pessimistic + 1 per taken branch (System-bus fetch) and + 1
per data access (fetch and data share the System bus). Literal pools move with the code, so
only the non-literal flash reads pay the flash read penalty.

Not modelled: interrupt entry/exit (12 / 10 cycles, outside the windows), write-buffer stalls,
the DMA or peripheral bus latency (the windows do no I/O), the bit-band.
"""

from __future__ import annotations

import argparse
import dataclasses
import re
import subprocess
import sys
from collections import defaultdict

CONDS = {"eq", "ne", "cs", "hs", "cc", "lo", "mi", "pl", "vs", "vc", "hi", "ls", "ge", "lt", "gt", "le", "al"}

ONE_CYCLE = {
    "adc", "add", "addw", "adr", "and", "asr", "bic", "cmn", "cmp", "eor", "lsl", "lsr", "mov", "movw",
    "movt", "mvn", "neg", "orn", "orr", "ror", "rrx", "rsb", "sbc", "sub", "subw", "teq", "tst", "rev",
    "rev16", "revsh", "rbit", "clz", "sxtb", "sxth", "uxtb", "uxth", "bfi", "bfc", "ubfx", "sbfx", "ssat",
    "usat", "nop", "mul", "cpy", "sev", "yield",
}
# (optimistic, pessimistic) cycles at zero wait states, before branch refill and memory.
FIXED = {
    "mla": (2, 2), "mls": (2, 2),
    "umull": (3, 5), "smull": (3, 5), "umlal": (4, 7), "smlal": (4, 7),
    "sdiv": (2, 12), "udiv": (2, 12),
    "mrs": (1, 2), "msr": (1, 2), "cpsid": (1, 2), "cpsie": (1, 2),
    "dmb": (1, 4), "dsb": (1, 4), "isb": (1, 4),
    "tbb": (2, 2), "tbh": (2, 2),
    "ldrd": (3, 3), "strd": (3, 3),
}
SINGLE_LS = {"ldr", "ldrb", "ldrh", "ldrsb", "ldrsh", "ldrex", "str", "strb", "strh", "strex", "ldrt", "strt"}
MULTI_LS = {"ldm", "ldmia", "ldmfd", "ldmdb", "stm", "stmia", "stmea", "stmdb", "stmfd", "push", "pop"}
BRANCH = {"b", "bl", "bx", "blx", "cbz", "cbnz"}
KNOWN = ONE_CYCLE | set(FIXED) | SINGLE_LS | MULTI_LS
_BASES = sorted(KNOWN, key=len, reverse=True)


class ModelError(ValueError):
    pass


def base_mnemonic(m: str) -> str:
    """'ldr.w' -> 'ldr', 'addeq' -> 'add', 'lsls' -> 'lsl', 'bne.n' -> 'b', 'itte' -> 'it'."""
    m = m.lower().split(".")[0]
    if re.fullmatch(r"it[te]{0,3}", m):
        return "it"
    if m in BRANCH:
        return m
    if m[0] == "b" and m[1:] in CONDS:
        return "b"
    for b in ("blx", "bx", "bl"):
        if m.startswith(b) and m[len(b):] in CONDS:
            return b
    for b in _BASES:
        if m.startswith(b):
            rest = m[len(b):]
            if rest in ("", "s") or rest in CONDS or (rest[:1] == "s" and rest[1:] in CONDS) or (
                    rest[-1:] == "s" and rest[:-1] in CONDS):
                return b
    raise ModelError(f"no timing for mnemonic '{m}'")


@dataclasses.dataclass
class Insn:
    addr: int
    size: int
    mnem: str  # base mnemonic
    ops: str = ""

    @property
    def end(self) -> int:
        return self.addr + self.size

    def is_single_ls(self) -> bool:
        return self.mnem in SINGLE_LS

    def is_literal_load(self) -> bool:
        return self.mnem in SINGLE_LS and self.mnem.startswith("ldr") and "[pc" in self.ops

    def nregs(self) -> int:
        m = re.search(r"\{([^}]*)\}", self.ops)
        if not m:
            raise ModelError(f"register list expected at 0x{self.addr:x}: '{self.ops}'")
        n = 0
        for part in m.group(1).split(","):
            part = part.strip()
            r = re.fullmatch(r"r(\d+)-r(\d+)", part)
            n += int(r.group(2)) - int(r.group(1)) + 1 if r else 1
        return n

    def data_accesses(self) -> int:
        if self.mnem in SINGLE_LS:
            return 1
        if self.mnem in ("ldrd", "strd"):
            return 2
        if self.mnem in MULTI_LS:
            return self.nregs()
        if self.mnem in ("tbb", "tbh"):
            return 1
        return 0


def base_cycles(insn: Insn, prev: Insn | None) -> tuple[int, int]:
    """(optimistic, pessimistic) cycles of one instruction at zero wait, without the refill."""
    m = insn.mnem
    if m in ONE_CYCLE or m in BRANCH:
        return (1, 1)
    if m == "it":
        return (0, 1)
    if m in FIXED:
        return FIXED[m]
    if m in SINGLE_LS:
        opt = 1 if (prev is not None and prev.is_single_ls()) else 2
        return (opt, 3 if insn.is_literal_load() else 2)
    if m in MULTI_LS:
        n = 1 + insn.nregs()
        return (n, n)
    raise ModelError(f"no timing for '{m}' at 0x{insn.addr:x}")


@dataclasses.dataclass
class Memory:
    """Where the code runs: 'flash' (SAM3X8E EEFC, fws wait states) or 'sram' (.ramfunc)."""
    kind: str = "flash"
    fws: int = 4
    line: int = 16

    @property
    def access(self) -> int:
        return self.fws + 1


def block_cycles(insns: list[Insn], mem: Memory) -> tuple[int, int]:
    """Static cycles of one straight-line run (a translation block) entered at its first
    instruction: core cycles plus, from flash, the sequential line-fetch stalls."""
    opt = pess = 0
    seg_o = seg_p = 0
    prev = None
    cur_line = None
    for insn in insns:
        o, p = base_cycles(insn, prev)
        last_line = (insn.end - 1) // mem.line
        if mem.kind == "flash" and cur_line is not None and last_line != cur_line:
            opt += max(0, mem.access - seg_o)
            pess += max(0, mem.access - seg_p)
            seg_o = seg_p = 0
        cur_line = last_line
        opt += o
        pess += p
        seg_o += o
        seg_p += p
        prev = insn
    return opt, pess


def transfer_cycles(src: Insn, target: Insn, mem: Memory) -> tuple[int, int]:
    """Extra cycles of one taken transfer from `src` to `target`: refill P, and the fetch of the
    target line."""
    opt, pess = 1, 3  # P
    if mem.kind == "flash":
        s = src.addr // mem.line
        t = target.addr // mem.line
        straddles = target.addr // mem.line != (target.end - 1) // mem.line
        if t not in (s - 1, s, s + 1):
            opt += mem.fws
        if t != s:
            pess += 2 * mem.fws
        if straddles:
            pess += mem.access
    else:
        pess += 1
    return opt, pess


def flash_read_cycles(reads: int, line_changes: int, literal: int, mem: Memory) -> tuple[int, int]:
    """Extra cycles of data reads from flash (see the module doc)."""
    if mem.kind == "sram":
        # literal pools move into SRAM with the code; scale the line changes down likewise
        r = max(0, reads - literal)
        lc = 0 if reads == 0 else round(line_changes * r / reads)
        return mem.fws * lc, mem.fws * (r + lc)
    return mem.fws * line_changes, mem.fws * (reads + line_changes)


# --- disassembly and profiles -----------------------------------------------------------

_LINE = re.compile(r"^\s*([0-9a-f]+):\s+([0-9a-f]{4})(?: ([0-9a-f]{4}))?\s+(\S+)\s*(.*)$")
_SYM = re.compile(r"^([0-9a-f]+) <(.+)>:$")


class Disassembly:
    def __init__(self, text: str):
        self.insns: dict[int, Insn] = {}
        self.symbols: list[tuple[int, str]] = []
        for line in text.splitlines():
            s = _SYM.match(line)
            if s:
                self.symbols.append((int(s.group(1), 16), s.group(2)))
                continue
            m = _LINE.match(line)
            if not m:
                continue
            addr = int(m.group(1), 16)
            size = 4 if m.group(3) else 2
            mnem, ops = m.group(4), m.group(5).split("@")[0].split(";")[0].strip()
            if mnem.startswith(".") or mnem in ("udf", "bkpt", "svc", "wfi", "wfe"):
                mnem_base = mnem
            else:
                try:
                    mnem_base = base_mnemonic(mnem)
                except ModelError:
                    mnem_base = "?" + mnem
            self.insns[addr] = Insn(addr, size, mnem_base, ops)
        self.symbols.sort()

    @classmethod
    def of_elf(cls, elf: str, objdump: str = "arm-none-eabi-objdump") -> "Disassembly":
        out = subprocess.run([objdump, "-d", elf], check=True, capture_output=True, text=True).stdout
        return cls(out)

    def run(self, start: int, n: int) -> list[Insn]:
        out = []
        a = start
        for _ in range(n):
            if a not in self.insns:
                raise ModelError(f"no instruction at 0x{a:x} (block 0x{start:x}+{n})")
            i = self.insns[a]
            if i.mnem.startswith("?") or i.mnem.startswith("."):
                raise ModelError(f"no timing for '{i.mnem.lstrip('?')}' at 0x{a:x}")
            out.append(i)
            a = i.end
        return out

    def symbol_of(self, addr: int) -> str:
        name = "?"
        for a, s in self.symbols:
            if a > addr:
                break
            name = s
        return name


@dataclasses.dataclass
class Window:
    name: str
    index: str
    windows: int
    insns: int
    reads: int
    line_changes: int
    literal: int
    blocks: list = dataclasses.field(default_factory=list)  # (start, n, count)
    edges: list = dataclasses.field(default_factory=list)   # (from_insn, to, count)


def read_profile(path: str) -> list[Window]:
    out: list[Window] = []
    with open(path) as f:
        for ln, line in enumerate(f, 1):
            p = line.split()
            if not p:
                continue
            if p[0] == "W" and len(p) == 8:
                out.append(Window(p[1], p[2], *map(int, p[3:])))
            elif p[0] == "T" and len(p) == 4 and out:
                out[-1].blocks.append((int(p[1], 16), int(p[2]), int(p[3])))
            elif p[0] == "E" and len(p) == 4 and out:
                out[-1].edges.append((int(p[1], 16), int(p[2], 16), int(p[3])))
            else:
                raise ModelError(f"{path}:{ln}: malformed profile line '{line.strip()}'")
    return out


@dataclasses.dataclass
class Estimate:
    insns: int
    opt: int
    pess: int
    parts: dict  # name -> (opt, pess)


def estimate(w: Window, dis: Disassembly, mem: Memory) -> Estimate:
    parts = defaultdict(lambda: [0, 0])
    insns = 0
    for start, n, count in w.blocks:
        run = dis.run(start, n)
        o, p = block_cycles(run, mem)
        parts["core+fetch"][0] += o * count
        parts["core+fetch"][1] += p * count
        insns += n * count
        if mem.kind == "sram":
            acc = sum(i.data_accesses() for i in run) * count
            parts["sram bus"][1] += acc
    for src, dst, count in w.edges:
        if src not in dis.insns or dst not in dis.insns:
            raise ModelError(f"transfer 0x{src:x} -> 0x{dst:x} outside the disassembly")
        o, p = transfer_cycles(dis.insns[src], dis.insns[dst], mem)
        parts["taken transfers"][0] += o * count
        parts["taken transfers"][1] += p * count
    o, p = flash_read_cycles(w.reads, w.line_changes, w.literal, mem)
    parts["flash data reads"][0] += o
    parts["flash data reads"][1] += p
    opt = sum(v[0] for v in parts.values())
    pess = sum(v[1] for v in parts.values())
    return Estimate(insns, opt, pess, {k: tuple(v) for k, v in parts.items()})


def functions_in(w: Window, dis: Disassembly) -> dict:
    """Instructions executed per function in a window."""
    per = defaultdict(int)
    for start, n, count in w.blocks:
        per[dis.symbol_of(start)] += n * count
    return dict(sorted(per.items(), key=lambda kv: -kv[1]))


def by_function(w: Window, dis: Disassembly, mem: Memory) -> dict:
    """Cycles (optimistic, pessimistic) per function in a window: its blocks and the taken
    transfers leaving its code; the window's flash data reads (not attributed) under
    '(flash data reads)'. The parts add up to estimate(w)."""
    parts: dict = {}
    for f in dict.fromkeys(dis.symbol_of(b[0]) for b in w.blocks):
        sub = Window(w.name, w.index, 1, 0, 0, 0, 0,
                     blocks=[b for b in w.blocks if dis.symbol_of(b[0]) == f],
                     edges=[e for e in w.edges if dis.symbol_of(e[0]) == f])
        e = estimate(sub, dis, mem)
        parts[f] = (e.opt, e.pess)
    parts["(flash data reads)"] = flash_read_cycles(w.reads, w.line_changes, w.literal, mem)
    return dict(sorted(parts.items(), key=lambda kv: -kv[1][0]))


def report(profile: str, elf: str, modes: list[str], fws: int, out=sys.stdout) -> dict:
    dis = Disassembly.of_elf(elf)
    wins = read_profile(profile)
    result = {}
    for name in dict.fromkeys(w.name for w in wins):
        mine = [w for w in wins if w.name == name]
        tops = [w for w in mine if w.index != "all"]
        alls = [w for w in mine if w.index == "all"]
        for kind in modes:
            mem = Memory(kind, fws)
            ests = [(w, estimate(w, dis, mem)) for w in tops]
            worst_w, worst = max(ests, key=lambda e: e[1].pess)
            worst_o = max(e.opt for _, e in ests)
            line = f"cycles.{name}.{kind}: insns_max {max(e.insns for _, e in ests)} cycles_max {worst_o}..{worst.pess}"
            if alls:
                a = alls[0]
                ea = estimate(a, dis, mem)
                line += (f" insns_mean {a.insns / a.windows:.1f} cycles_mean {ea.opt / a.windows:.1f}.."
                         f"{ea.pess / a.windows:.1f} windows {a.windows}")
            line += f" budget_pct {100.0 * worst_o / 84000:.1f}..{100.0 * worst.pess / 84000:.1f}"
            print(line, file=out)
            parts = " ".join(f"{k} {v[0]}..{v[1]}" for k, v in worst.parts.items())
            print(f"cycles.{name}.{kind}.parts (window {worst_w.index}, {worst.insns} insns): {parts}", file=out)
            result[(name, kind)] = {"insns_max": max(e.insns for _, e in ests), "opt": worst_o, "pess": worst.pess,
                                    "parts": worst.parts, "window": worst_w}
    return result


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--elf", required=True)
    ap.add_argument("--profile", required=True, help="output of cycle_trace_plugin (out=...)")
    ap.add_argument("--mode", action="append", choices=["flash", "sram"], help="code memory (default both)")
    ap.add_argument("--fws", type=int, default=4, help="flash wait states (SAM3X8E at 84 MHz: 4)")
    ap.add_argument("--functions", action="store_true", help="list the functions executed per window")
    ap.add_argument("--worst-functions", action="store_true",
                    help="cycles per function in each window name's worst window (pessimistic maximum)")
    a = ap.parse_args(argv)
    try:
        res = report(a.profile, a.elf, a.mode or ["flash", "sram"], a.fws)
        if a.worst_functions:
            dis = Disassembly.of_elf(a.elf)
            for (name, kind), r in res.items():
                parts = by_function(r["window"], dis, Memory(kind, a.fws))
                print(f"worst_functions.{name}.{kind} (window {r['window'].index}): " +
                      ", ".join(f"{k} {v[0]}..{v[1]}" for k, v in parts.items()))
        if a.functions:
            dis = Disassembly.of_elf(a.elf)
            for w in read_profile(a.profile):
                if w.index == "all":
                    print(f"functions.{w.name}: " + ", ".join(f"{k} {v}" for k, v in functions_in(w, dis).items()))
    except (ModelError, OSError, subprocess.CalledProcessError) as e:
        print(f"cm3_cycles: error: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
