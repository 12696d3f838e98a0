"""Whole-chain co-simulation (issue 8, docs/cosim.md): rendered scenario video -> plate locator (RTL in the
Verilator harness or the HLS model) -> FPGA->DSP link -> firmware (QEMU netduinoplus2 or the host build) ->
HMI bytes over a real pty in scenario time -> the HMI device emulator, against the golden-only run.

  chain.py        the stages and the run loop: run_chain(spec, ChainOptions(...)) -> ChainResult
  dsp.py          DspQemu / DspHost / DspTwin: start, send, hmi_bytes_so_far, reset, stop
  serial_link.py  SerialRelay: DSP -> fault injector -> pty -> HmiDevice at 115200 baud in scenario time
  latency.py      the latency budget per frame (RTL cycles, firmware instructions, serial time)
  report.py       DIR/<scenario>/summary.json, summary.md, cosim.png, csv files
  faults.py       fault injection (helper D)
"""
