/* QEMU's mps2-an386 (Cortex-M4F): 4 MiB ZBT SSRAM1 at 0 for code, 4 MiB SSRAM2/3 at
   0x20000000 for data. The firmware's budgets (64 KiB flash, 8 KiB static RAM) are checked
   by `make firmware-test` from `size` of the ELF, not by these lengths. */
MEMORY
{
  FLASH : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   : ORIGIN = 0x20000000, LENGTH = 4M
}
