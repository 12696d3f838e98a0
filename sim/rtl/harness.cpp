// File-driven Verilator harness for rtl/pl_top.v: whole frames from the vector files, stage taps and the
// record stream out in the vector formats (docs/vectors.md).
//
// usage: harness [--idle PERCENT] [--bp PERCENT] [--seed N] [--waves FILE] [--no-taps] JOBFILE
// --no-taps: only records.bin and stats.txt (the co-simulation reads nothing else; saves ~7 % of the CPU)
// JOBFILE: one frame per line:
//   INPUT.rgb OUTDIR W H FRAME_NUMBER HAS_PREV PREV_MEAN WORD0 .. WORD13 [lines=N0,N1,...]
// lines=: the camera's line packets instead of H lines of W pixels (malformed video, sim/cosim/faults.py): packet
// i carries N_i beats, the first pixels of row i mod H (past the row's end its last pixel again), tlast on its
// last beat, tuser on the frame's first beat. The RTL aborts such a frame (docs/registers.md ERRORS) and sends
// no records: the job ends DRAIN_CYCLES after the last beat (stats: err_flags, err_frames).
// Every frame starts from a reset core with the state preset (st_load), so each case stands alone.
// OUTDIR gets grey.pgm edge.pgm colour_{blue,yellow,green,white}.pbm plate_colour.pbm edge_bin.pbm
// closed.pbm opened.pbm candidate.pbm records.bin and stats.txt (cycles, latency, state after the frame, and the
// frame monitor's registers read over the bus after the frame: monitor_word = MONITOR, signature_word =
// SIGNATURE, raw words for sim/rtl/engine.read_monitor to decode with the table).
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>
#include <chrono>
#include "Vpl_top.h"
#include "pfcw_formats.h"
#include "verilated.h"
#if VM_TRACE
#include "verilated_fst_c.h"
#endif

static Vpl_top* top;
static uint64_t cycles = 0;
#if VM_TRACE
static VerilatedFstC* tfp = nullptr;
#endif
static uint64_t simtime = 0;

static void tick() {
    top->clk = 0;
    top->eval();
#if VM_TRACE
    if (tfp) tfp->dump(simtime);
#endif
    simtime += 5;
    top->clk = 1;
    top->eval();
#if VM_TRACE
    if (tfp) tfp->dump(simtime);
#endif
    simtime += 5;
    cycles++;
}

static uint32_t lcg_state = 1;
static uint32_t rnd100() {
    lcg_state = lcg_state * 1664525u + 1013904223u;
    return (lcg_state >> 8) % 100;
}

struct Image {
    int w, h;
    std::vector<uint8_t> v;
    Image(int w_, int h_) : w(w_), h(h_), v((size_t)w_ * h_, 0) {}
    void set(int x, int y, uint8_t val) {
        if (x >= 0 && x < w && y >= 0 && y < h) v[(size_t)y * w + x] = val;
    }
};

static void write_pgm(const std::string& path, const Image& im) {
    std::ofstream f(path, std::ios::binary);
    f << "P5\n" << im.w << " " << im.h << "\n255\n";
    f.write((const char*)im.v.data(), im.v.size());
}

static void write_pbm(const std::string& path, const Image& im) {
    std::ofstream f(path, std::ios::binary);
    f << "P4\n" << im.w << " " << im.h << "\n";
    int rb = (im.w + 7) / 8;
    std::vector<uint8_t> row(rb);
    for (int y = 0; y < im.h; y++) {
        std::fill(row.begin(), row.end(), 0);
        for (int x = 0; x < im.w; x++)
            if (im.v[(size_t)y * im.w + x]) row[x / 8] |= 0x80 >> (x % 8);
        f.write((const char*)row.data(), rb);
    }
}

static void bus_write(uint8_t addr, uint32_t data) {
    top->bus_valid = 1;
    top->bus_write = 1;
    top->bus_addr = addr;
    top->bus_wdata = data;
    tick();
    top->bus_valid = 0;
    top->bus_write = 0;
}

// the simple bus answers a read one clock later (bus_rvalid, bus_rdata)
static uint32_t bus_read(uint8_t addr) {
    top->bus_valid = 1;
    top->bus_write = 0;
    top->bus_addr = addr;
    tick();
    top->bus_valid = 0;
    return top->bus_rdata;
}

int main(int argc, char** argv) {
    Verilated::commandArgs(argc, argv);
    int idle = 0, bp = 0;
    bool taps = true;
    const char* waves = nullptr;
    const char* jobfile = nullptr;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--idle") && i + 1 < argc) idle = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--bp") && i + 1 < argc) bp = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--seed") && i + 1 < argc) lcg_state = (uint32_t)atoi(argv[++i]);
        else if (!strcmp(argv[i], "--waves") && i + 1 < argc) waves = argv[++i];
        else if (!strcmp(argv[i], "--no-taps")) taps = false;
        else if (argv[i][0] != '+') jobfile = argv[i];
    }
    if (!jobfile) {
        fprintf(stderr, "usage: harness [--idle P] [--bp P] [--seed N] [--waves FILE] [--no-taps] JOBFILE\n");
        return 2;
    }
    top = new Vpl_top;
#if VM_TRACE
    if (waves) {
        Verilated::traceEverOn(true);
        tfp = new VerilatedFstC;
        top->trace(tfp, 99);
        tfp->open(waves);
    }
#else
    if (waves) fprintf(stderr, "harness: built without tracing (WAVES=1 at build time); --waves ignored\n");
#endif
    std::ifstream jf(jobfile);
    std::string line;
    int status = 0;
    auto t0 = std::chrono::steady_clock::now();
    uint64_t total_cycles = 0;
    while (std::getline(jf, line)) {
        if (line.empty()) continue;
        std::istringstream ls(line);
        std::string inpath, outdir;
        int W, H, has_prev, prev_mean;
        uint32_t frame_number;
        uint32_t words[14];
        ls >> inpath >> outdir >> W >> H >> frame_number >> has_prev >> prev_mean;
        for (int i = 0; i < 14; i++) ls >> words[i];
        std::vector<size_t> lines;
        std::string tok;
        if (ls >> tok) {
            if (tok.rfind("lines=", 0) != 0) {
                fprintf(stderr, "harness: %s: unknown job field %s\n", outdir.c_str(), tok.c_str());
                return 2;
            }
            std::istringstream ns(tok.substr(6));
            std::string v;
            while (std::getline(ns, v, ',')) lines.push_back((size_t)strtoull(v.c_str(), nullptr, 10));
        }
        const bool malformed = !lines.empty();
        if (!malformed) lines.assign((size_t)H, (size_t)W);
        // the beats: pixel index, tuser, tlast
        std::vector<uint32_t> beat_pix;
        std::vector<uint8_t> beat_user, beat_last;
        for (size_t i = 0; i < lines.size(); i++) {
            size_t row = i % (size_t)H;
            for (size_t j = 0; j < lines[i]; j++) {
                size_t x = j < (size_t)W ? j : (size_t)W - 1;
                beat_pix.push_back((uint32_t)(row * W + x));
                beat_user.push_back(beat_pix.size() == 1);
                beat_last.push_back(j + 1 == lines[i]);
            }
        }
        std::vector<uint8_t> rgb((size_t)W * H * 3);
        {
            std::ifstream f(inpath, std::ios::binary);
            f.read((char*)rgb.data(), rgb.size());
            if ((size_t)f.gcount() != rgb.size()) {
                fprintf(stderr, "harness: %s: short input\n", inpath.c_str());
                return 2;
            }
        }
        // reset, registers, state
        top->rst = 1;
        top->s_axis_tvalid = 0;
        top->m_axis_tready = 1;
        top->st_load = 0;
        for (int i = 0; i < 3; i++) tick();
        top->rst = 0;
        tick();
        for (int i = 0; i < 14; i++) bus_write(4 * i, words[i]);
        bus_write(0x50, (uint32_t)W | ((uint32_t)H << 16));
        top->st_load = 1;
        top->st_frame_number = frame_number;
        top->st_has_prev = has_prev;
        top->st_prev_mean = prev_mean;
        tick();
        top->st_load = 0;

        Image grey(W, H), edge(W, H), ebin(W, H), closed(W, H), opened(W, H), cand(W, H), plate(W, H);
        Image col[4] = {Image(W, H), Image(W, H), Image(W, H), Image(W, H)};
        std::vector<uint8_t> rec;
        size_t n = beat_pix.size(), sent = 0;
        const uint64_t DRAIN_CYCLES = 200000;
        uint64_t c_start = cycles, c_last_pix = 0, c_last_rec = 0, guard = 0;
        bool done = false;
        while (!done) {
            // drive inputs for this cycle
            bool offer = sent < n && (idle == 0 || rnd100() >= (uint32_t)idle);
            top->s_axis_tvalid = offer;
            if (sent < n) {
                size_t p = beat_pix[sent];
                top->s_axis_tdata = rgb[3 * p] | (rgb[3 * p + 1] << 8) | (rgb[3 * p + 2] << 16);
                top->s_axis_tuser = beat_user[sent];
                top->s_axis_tlast = beat_last[sent];
            }
            top->m_axis_tready = (bp == 0 || rnd100() >= (uint32_t)bp);
            top->clk = 0;
            top->eval();
            // sample the taps and handshakes before the edge
            bool acc = top->s_axis_tvalid && top->s_axis_tready;
            if (taps && top->t_ce) {
                if (top->t_in0) {
                    grey.set(top->t_x0, top->t_y0, top->t_grey);
                    for (int c = 0; c < 4; c++) col[c].set(top->t_x0, top->t_y0, (top->t_colours >> c) & 1);
                    plate.set(top->t_x0, top->t_y0, top->t_plate);
                }
                if (top->t_in1) edge.set(top->t_x1, top->t_y1, top->t_edge);
                if (top->t_in2) ebin.set(top->t_x2, top->t_y2, top->t_ebin);
                if (top->t_in3) closed.set(top->t_x3, top->t_y3, top->t_closed);
                if (top->t_in4) opened.set(top->t_x4, top->t_y4, top->t_opened);
                if (top->t_in5) cand.set(top->t_x5, top->t_y5, top->t_cand);
            }
            bool beat = top->m_axis_tvalid && top->m_axis_tready;
            uint8_t byte = top->m_axis_tdata;
            bool last = top->m_axis_tlast;
            tick();
            if (acc) {
                sent++;
                if (sent == n) c_last_pix = cycles;
            }
            if (beat) {
                rec.push_back(byte);
                if (last) {
                    c_last_rec = cycles;
                    done = true;
                }
            }
            if (malformed && sent == n && cycles - c_last_pix > DRAIN_CYCLES) break;  // aborted: no records
            if (++guard > 64ull * n + 2000000ull) {
                fprintf(stderr, "harness: %s: timeout (no tlast)\n", outdir.c_str());
                status = 1;
                break;
            }
        }
        for (int i = 0; i < 4; i++) tick();
        const uint64_t c_end = cycles;  // the register reads below are not part of the frame's cycles
        const uint32_t monitor_word = bus_read((uint8_t)PFCW_REG_MONITOR_OFFSET);
        const uint32_t signature_word = bus_read((uint8_t)PFCW_REG_SIGNATURE_OFFSET);
        std::string o = outdir + "/";
        if (taps) {
            write_pgm(o + "grey.pgm", grey);
            write_pgm(o + "edge.pgm", edge);
            const char* cn[4] = {"blue", "yellow", "green", "white"};
            for (int c = 0; c < 4; c++) write_pbm(o + "colour_" + cn[c] + ".pbm", col[c]);
            write_pbm(o + "plate_colour.pbm", plate);
            write_pbm(o + "edge_bin.pbm", ebin);
            write_pbm(o + "closed.pbm", closed);
            write_pbm(o + "opened.pbm", opened);
            write_pbm(o + "candidate.pbm", cand);
        }
        {
            std::ofstream f(o + "records.bin", std::ios::binary);
            f.write((const char*)rec.data(), rec.size());
        }
        {
            std::ofstream f(o + "stats.txt");
            if (rec.empty()) c_last_rec = c_last_pix;  // an aborted frame: no records, no latency
            f << "cycles " << (c_end - c_start) << "\nlast_pixel " << (c_last_pix - c_start)
              << "\nlast_record " << (c_last_rec - c_start) << "\nlatency " << (c_last_rec - c_last_pix)
              << "\nframe_count " << top->frame_count << "\nhas_prev " << (int)top->state_has_prev
              << "\nprev_mean " << (int)top->state_prev_mean << "\nerr_flags " << (int)top->err_flags
              << "\nerr_frames " << top->err_frames << "\nmonitor_word " << monitor_word
              << "\nsignature_word " << signature_word << "\n";
        }
        total_cycles += c_end - c_start;
    }
    double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    fprintf(stderr, "harness: %llu cycles in %.2f s (%.0f cycles/s)\n", (unsigned long long)total_cycles, secs,
            total_cycles / (secs > 0 ? secs : 1));
#if VM_TRACE
    if (tfp) tfp->close();
#endif
    top->final();
    delete top;
    return status;
}
