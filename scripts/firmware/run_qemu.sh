#!/bin/sh
# Runs a firmware image on QEMU's mps2-an385 (Cortex-M3) with semihosting and the
# instruction counter; the exit status is the firmware's. Usage:
#   scripts/firmware/run_qemu.sh build/fw/snarc_fw_bench.elf
#   scripts/firmware/run_qemu.sh build/fw/snarc_fw_loop.elf
set -eu
image=${1:?usage: run_qemu.sh IMAGE.elf [TIMEOUT_S]}
limit=${2:-120}
# -icount shift=10: 1024 ns per instruction, SysTick (25 MHz) = 25.6 ticks per instruction;
# sleep=off lets the virtual clock jump over WFI idle time.
exec timeout "$limit" qemu-system-arm -M mps2-an385 -nographic -monitor none -serial none \
  -semihosting-config enable=on,target=native -icount shift=10,sleep=off -kernel "$image"
