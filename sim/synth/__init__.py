"""FPGA synthesis, place and route with the PyPI YoWASP tools (sim/synth/flow.py; `platefcw synth`)."""
