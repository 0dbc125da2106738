"""Unit tests of the Cortex-M3 / SAM3X8E cycle model (firmware/tools/cycles/cm3_cycles.py)
against sequences timed by hand from the TRM's Table 3.1 and the flash model in its docstring."""
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "firmware", "tools", "cycles"))
import cm3_cycles as cc  # noqa: E402

FLASH = cc.Memory("flash", 4)
SRAM = cc.Memory("sram", 4)


def seq(start, spec):
    """[(size, mnemonic, ops)] -> consecutive Insns from `start`."""
    out, a = [], start
    for size, m, ops in spec:
        out.append(cc.Insn(a, size, cc.base_mnemonic(m), ops))
        a += size
    return out


class Mnemonics(unittest.TestCase):
    def test_suffixes(self):
        for m, b in [("ldr.w", "ldr"), ("addeq", "add"), ("lsls", "lsl"), ("bne.n", "b"), ("bls", "b"),
                     ("blt", "b"), ("bl", "bl"), ("bxhi", "bx"), ("itte", "it"), ("ldrsh", "ldrsh"),
                     ("umlal", "umlal"), ("mls", "mls"), ("muls", "mul"), ("ldmia.w", "ldmia"), ("bics", "bic"),
                     ("movw", "movw"), ("cbnz", "cbnz"), ("subseq", "sub")]:
            self.assertEqual(cc.base_mnemonic(m), b, m)

    def test_unknown_is_an_error(self):
        with self.assertRaises(cc.ModelError):
            cc.base_mnemonic("vadd.f32")


class CoreTimings(unittest.TestCase):
    # Zero wait states (SRAM): the TRM's counts, no fetch effects inside a block.
    def test_alu_and_mul(self):
        b = seq(0x100, [(2, "movs", "r0, #1"), (2, "adds", "r0, r1"), (4, "mul.w", "r0, r1, r2"),
                        (4, "mla", "r0, r1, r2, r3")])
        self.assertEqual(cc.block_cycles(b, SRAM), (1 + 1 + 1 + 2, 1 + 1 + 1 + 2))

    def test_long_multiply_and_divide_ranges(self):
        b = seq(0x100, [(4, "umull", "r0, r1, r2, r3"), (4, "smlal", "r0, r1, r2, r3"), (4, "udiv", "r0, r1, r2")])
        self.assertEqual(cc.block_cycles(b, SRAM), (3 + 4 + 2, 5 + 7 + 12))

    def test_load_pipelining_and_literal(self):
        b = seq(0x100, [(2, "ldr", "r0, [r1, #0]"), (2, "ldr", "r2, [r1, #4]"), (2, "str", "r3, [r1, #8]"),
                        (2, "adds", "r0, #1"), (2, "ldr", "r3, [pc, #8]")])
        # optimistic 2 + 1 + 1 + 1 + 2, pessimistic 2 + 2 + 2 + 1 + 3 (literal + 1)
        self.assertEqual(cc.block_cycles(b, SRAM), (7, 10))

    def test_multiple_and_it(self):
        b = seq(0x100, [(2, "push", "{r4, r5, r6, lr}"), (4, "ldrd", "r0, r1, [r2]"), (2, "itte", "eq"),
                        (2, "moveq", "r0, #1")])
        self.assertEqual(cc.block_cycles(b, SRAM), (5 + 3 + 0 + 1, 5 + 3 + 1 + 1))

    def test_register_ranges(self):
        self.assertEqual(cc.Insn(0, 2, "pop", "{r4-r7, pc}").nregs(), 5)


class FlashFetch(unittest.TestCase):
    def test_32bit_single_cycle_code_is_fetch_bound(self):
        # 8 x add.w from a line start: 4 per 16-byte line, 4 cycles < A = 5: 1 stall per line change
        b = seq(0x100, [(4, "add.w", "r0, r0, #1")] * 8)
        self.assertEqual(cc.block_cycles(b, FLASH), (9, 9))
        self.assertEqual(cc.block_cycles(b, SRAM), (8, 8))

    def test_16bit_code_hides_the_wait_states(self):
        b = seq(0x100, [(2, "adds", "r0, #1")] * 16)
        self.assertEqual(cc.block_cycles(b, FLASH), (16, 16))

    def test_taken_branch_targets(self):
        src = cc.Insn(0x104, 2, "b", "")
        same = cc.Insn(0x100, 2, "adds", "")
        nxt = cc.Insn(0x110, 2, "adds", "")
        far = cc.Insn(0x200, 2, "adds", "")
        far_straddling = cc.Insn(0x20E, 4, "add", "")
        self.assertEqual(cc.transfer_cycles(src, same, FLASH), (1, 3))
        self.assertEqual(cc.transfer_cycles(src, nxt, FLASH), (1, 3 + 8))
        self.assertEqual(cc.transfer_cycles(src, far, FLASH), (1 + 4, 3 + 8))
        self.assertEqual(cc.transfer_cycles(src, far_straddling, FLASH), (1 + 4, 3 + 8 + 5))
        self.assertEqual(cc.transfer_cycles(src, far, SRAM), (1, 4))

    def test_flash_data_reads(self):
        self.assertEqual(cc.flash_read_cycles(10, 3, 4, FLASH), (12, 52))
        self.assertEqual(cc.flash_read_cycles(10, 3, 4, SRAM), (8, 32))  # 6 non-literal reads, 2 line changes


DISASM = """
00000100 <loop>:
     100:\t3801      \tsubs\tr0, #1
     102:\t6809      \tldr\tr1, [r1, #0]
     104:\td1fc      \tbne.n\t100 <loop>
     106:\t4770      \tbx\tlr
"""


DISASM_CALLEE = """
00000200 <callee>:
     200:\t3001      \tadds\tr0, #1
     202:\t4770      \tbx\tlr
"""


class EndToEnd(unittest.TestCase):
    def test_loop_of_ten(self):
        # 10 iterations of (subs 1, ldr 2, bne 1), 9 taken back to the same line (+P), then bx lr
        # (1 + P, leaving the window: not counted as a transfer here).
        dis = cc.Disassembly(DISASM)
        w = cc.Window("t", "0", 1, 0, 0, 0, 0, blocks=[(0x100, 3, 10), (0x106, 1, 1)], edges=[(0x104, 0x100, 9)])
        e = cc.estimate(w, dis, FLASH)
        self.assertEqual(e.insns, 31)
        # optimistic: 10 * 4 + 1 + 9 * 1; pessimistic: 10 * 4 + 1 + 9 * 3 (target in the same line)
        self.assertEqual((e.opt, e.pess), (50, 68))
        e = cc.estimate(w, dis, SRAM)
        # SRAM pessimistic adds 1 per data access (10 loads) and 1 per taken branch (9)
        self.assertEqual((e.opt, e.pess), (50, 68 + 10 + 9))

    def test_split_by_function_adds_up(self):
        # The loop of ten calling nothing, plus a second function (one block of 2, entered once
        # by a taken branch from the loop's bx): each function's cycles, and the total.
        dis = cc.Disassembly(DISASM + DISASM_CALLEE)
        w = cc.Window("t", "0", 1, 0, 5, 2, 1, blocks=[(0x100, 3, 10), (0x106, 1, 1), (0x200, 2, 1)],
                      edges=[(0x104, 0x100, 9), (0x106, 0x200, 1)])
        for mem in (FLASH, SRAM):
            parts = cc.by_function(w, dis, mem)
            e = cc.estimate(w, dis, mem)
            self.assertEqual(set(parts), {"loop", "callee", "(flash data reads)"})
            self.assertEqual(sum(v[0] for v in parts.values()), e.opt)
            self.assertEqual(sum(v[1] for v in parts.values()), e.pess)
            self.assertEqual(parts["callee"], cc.block_cycles(dis.run(0x200, 2), mem))

    def test_profile_parsing_and_errors(self):
        with tempfile.TemporaryDirectory() as d:
            p = os.path.join(d, "prof.txt")
            with open(p, "w") as f:
                f.write("W step 3 1 31 0 0 0\nT 100 3 10\nT 106 1 1\nE 104 100 9\nW step all 2 40 0 0 0\nT 100 3 10\n")
            ws = cc.read_profile(p)
            self.assertEqual([w.index for w in ws], ["3", "all"])
            self.assertEqual(ws[0].edges, [(0x104, 0x100, 9)])
            with open(p, "w") as f:
                f.write("W step 3 1 31 0 0\n")
            with self.assertRaises(cc.ModelError):
                cc.read_profile(p)
        dis = cc.Disassembly(DISASM)
        with self.assertRaises(cc.ModelError):
            dis.run(0x108, 1)


if __name__ == "__main__":
    unittest.main()
