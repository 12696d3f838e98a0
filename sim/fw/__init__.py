"""Drivers for the DSP firmware: the host build (ctypes) and, later, the QEMU target."""
