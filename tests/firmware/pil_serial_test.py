#!/usr/bin/env python3
"""Processor in the loop over a serial chardev: `snarc pil` (host: plant, encoders, PWM, and the
same fixed-point controller) against snarc_fw_pil.elf under QEMU (the controller on the MCU), on
QEMU's `-serial unix:SOCK,server=on`. Three runs, each on a fresh emulator:

1. 0.25 s of closed loop with one measurement frame corrupted (sample 50), one not sent (120)
   and one answer corrupted on receipt (190): exit 0, every sample done, the board's u equal to
   the host controller's within 1e-6 V, and each fault detected exactly once, by its class, on
   the side that must see it (board: CRC; host: CRC, timeout, refusal), with no other fault.
2. Three corrupted measurement frames: the board zeroes its outputs and stops; the host exits
   non-zero saying so.
3. A measurement that never reaches the board and no retransmission: the host exits non-zero
   with "no valid answer" after its timeout.

Usage: pil_serial_test.py --qemu QEMU --snarc SNARC --image snarc_fw_pil.elf --scenario YAML
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile
import time


def start_qemu(qemu, image, sock):
    cmd = [qemu, "-M", "mps2-an385", "-nographic", "-monitor", "none",
           "-serial", f"unix:{sock},server=on,wait=on",
           "-semihosting-config", "enable=on,target=native", "-icount", "shift=10,sleep=off",
           "-kernel", image]
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    for _ in range(400):
        if os.path.exists(sock):
            return p
        if p.poll() is not None:
            break
        time.sleep(0.025)
    p.kill()
    raise SystemExit(f"FAIL: QEMU did not open {sock}: {p.communicate()[0]}")


def run(a, extra, tmp, name):
    sock = os.path.join(tmp, name + ".sock")
    q = start_qemu(a.qemu, a.image, sock)
    t0 = time.time()
    h = subprocess.run([a.snarc, "pil", a.scenario, "--port", sock] + extra,
                       capture_output=True, text=True, timeout=120)
    try:
        qout = q.communicate(timeout=5)[0]
    except subprocess.TimeoutExpired:  # the board waits for a host that gave up: ours to end
        q.kill()
        qout = q.communicate()[0]
    print(f"--- {name}: snarc pil {' '.join(extra)} ({time.time() - t0:.1f} s), exit {h.returncode}")
    print(h.stdout + h.stderr + qout)
    return h, qout


def field(text, key):
    m = re.search(r"^" + re.escape(key) + r": (.*)$", text, re.M)
    if not m:
        raise SystemExit(f"FAIL: no '{key}' line")
    return m.group(1)


def nums(text, key):
    return [float(x) for x in re.findall(r"-?[0-9.]+(?:e-?[0-9]+)?", field(text, key))]


def main():
    ap = argparse.ArgumentParser()
    for k in ("--qemu", "--snarc", "--image", "--scenario"):
        ap.add_argument(k, required=True)
    a = ap.parse_args()
    for path in (a.image, a.snarc):
        if not os.path.isfile(path):
            raise SystemExit(f"FAIL: {path} does not exist (build the firmware images and snarc first)")
    bad = []

    def check(cond, what):
        if not cond:
            bad.append(what)

    with tempfile.TemporaryDirectory(prefix="snarc-pil-") as tmp:
        h, q = run(a, ["--duration", "0.25", "--tolerance", "1e-6", "--timeout-ms", "1000",
                       "--corrupt-tx", "50", "--drop-tx", "120", "--corrupt-rx", "190"], tmp, "faults")
        out = h.stdout
        check(h.returncode == 0, "run 1 exits 0")
        check(field(out, "pil.samples") == "250 of 250", "run 1: 250 samples")
        check(nums(out, "pil.max_du_V")[0] <= 1e-6, "run 1: |u_board - u_host| <= 1e-6 V")
        check(field(out, "pil.duty_mismatches") == "0", "run 1: equal duties")
        f = dict(zip(field(out, "pil.faults").split()[0::2], map(int, field(out, "pil.faults").split()[1::2])))
        check(f == {"timeouts": 1, "crc": 1, "framing": 0, "other": 0, "stale": 0, "board_refused": 1,
                    "retransmissions": 3}, f"run 1: host faults {f}")
        cost = nums(out, "pil.board_step_instructions")
        check(2000 < cost[1] < 8400, "run 1: the board reports its step's instructions (max in (2000, 8400))")
        check(field(q, "pil.frames_ok") == "251", "run 1: board accepted 250 samples + the stop")
        check(field(q, "pil.bad_frames").startswith("1 framing 0 crc 1 version 0 type 0 gap 0 out_of_order 0"),
              "run 1: board saw exactly one CRC error")
        check(field(q, "pil.resent") == "1", "run 1: board resent one answer (the corrupted one)")
        check("snarc-fw pil: done" in q, "run 1: board finished")

        h, q = run(a, ["--duration", "0.1", "--corrupt-tx", "10", "--corrupt-tx", "20", "--corrupt-tx", "30"],
                   tmp, "stop")
        check(h.returncode == 1, "run 2 exits 1")
        check("stopped its outputs after 3 bad frames" in h.stderr, "run 2 says the board stopped")
        check(field(h.stdout, "pil.samples") == "30 of 100", "run 2 ends at sample 30")
        check(field(q, "pil.stopped_by_errors") == "1", "run 2: the board stopped on errors")

        h, q = run(a, ["--duration", "0.1", "--drop-tx", "5", "--retries", "0", "--timeout-ms", "300"], tmp, "silent")
        check(h.returncode == 1, "run 3 exits 1")
        check("no valid answer from the board for sample 5" in h.stderr, "run 3 names the sample")
        check("snarc-fw pil: done" in q, "run 3: the host's stop reached the board")
    if bad:
        print("FAIL:\n  " + "\n  ".join(bad))
        return 1
    print("PASS")
    return 0


if __name__ == "__main__":
    sys.exit(main())
