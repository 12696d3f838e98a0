# Vitis HLS flow for the plate locator top pl_top: C simulation, C synthesis, C/RTL co-simulation, export.
#
#   vitis_hls -f hls/run_hls.tcl -tclargs [csim|csynth|cosim|export|all] [xc7|ecp5]
#
# Clock targets:
#   xc7   Xilinx 7-series (xc7a100t, speed grade -1) at 150 MHz (6.667 ns): the HLS reference target.
#   ecp5  an ECP5-class budget, 75 MHz (13.333 ns). Vitis has no Lattice parts: the 7-series part stands
#         in for scheduling at the slower clock, and the exported Verilog is what a Lattice flow takes.
# csim and cosim run the C-simulation testbench (pl_csim.c) with the arguments in $PL_CSIM_ARGS, e.g.
#   PL_CSIM_ARGS="--rgb V/odd-33x17/input.rgb --size 33x17 --regs regs.txt --out out"
# on a folder V written by `platefcw vectors`; compare out/ with V/odd-33x17/ byte for byte.
# Written for Vitis HLS 2022.x; not run on the development machines (there is no Vitis there).

set hls_dir [file dirname [file normalize [info script]]]
set root [file dirname $hls_dir]
set step [expr {$argc >= 1 ? [lindex $argv 0] : "all"}]
set target [expr {$argc >= 2 ? [lindex $argv 1] : "xc7"}]
if {$step ni {csim csynth cosim export all}} { error "step must be csim, csynth, cosim, export or all: $step" }
if {$target ni {xc7 ecp5}} { error "target must be xc7 or ecp5: $target" }

open_project -reset [file join $root build hls vitis]
set_top pl_top
set cflags "-std=c11 -I[file join $root firmware include] -I$hls_dir"
foreach stage {config grey colour edges morph components records frame_monitor pl_top} {
    add_files [file join $hls_dir $stage.c] -cflags $cflags
}
add_files -tb [list [file join $hls_dir pl_sim.c] [file join $hls_dir pl_csim.c]] -cflags $cflags

open_solution -reset $target -flow_target vivado
set_part xc7a100tcsg324-1
create_clock -period [expr {$target eq "xc7" ? 6.667 : 13.333}] -name default
set_clock_uncertainty 12.5%
source [file join $hls_dir directives.tcl]

set csim_args [expr {[info exists ::env(PL_CSIM_ARGS)] ? $::env(PL_CSIM_ARGS) : ""}]
if {$step in {csim all}} { csim_design -argv $csim_args }
if {$step in {csynth cosim export all}} { csynth_design }
if {$step in {cosim all}} { cosim_design -argv $csim_args -rtl verilog }
if {$step in {export all}} { export_design -format ip_catalog -rtl verilog }
exit
