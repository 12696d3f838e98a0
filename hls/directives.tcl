# Directives for pl_top, sourced by run_hls.tcl. Pipelining (II = 1), trip counts, partitioning and the
# dataflow region are pragmas in the C next to the loops they describe; this file holds what depends on the
# system around the core: its interfaces.
#
#   pixels      AXI4-Stream in, one 24-bit RGB pixel (R, G, B bytes) per beat in raster order: the camera's
#               video stream. The C reads it strictly in order, once, which the axis mode requires.
#   msg         AXI4-Stream out, the record message as 32-bit little-endian words (header, records, trailer;
#               docs/record-layout.md) towards the DSP's DMA; msg_words says how many were sent.
#   width height regs state msg_words cfg_err mon return
#               AXI4-Lite slave, bundle ctrl: the locator's register bus. regs is the rw register image
#               (docs/registers.md, offsets 0x00 ..); state is read at the frame's start and written at its
#               end (frame number, previous mean edge: the adaptive threshold's memory); return is the
#               pl_status_t of the frame; mon is the frame monitor's status (MONITOR, SIGNATURE), written
#               at the frame's end. Vitis places these at its own offsets, so a small bus wrapper maps
#               the table's addresses onto them.
set_directive_interface -mode axis -register_mode both pl_top pixels
set_directive_interface -mode axis -register_mode both pl_top msg
foreach port {width height regs state msg_words cfg_err mon return} {
    set_directive_interface -mode s_axilite -bundle ctrl pl_top $port
}
# the row channels between the dataflow stages: ping-pong row buffers (a stage reads a row while its
# producer writes the next)
config_dataflow -default_channel pingpong
