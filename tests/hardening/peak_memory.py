#!/usr/bin/env python3
"""peak_memory.py: a run's peak memory per node against the formula of docs/HARDENING.md
("Memory per node"), from two --report files of the same node count: BASE (a tiny run: what the
program and MPI cost before any data) and RUN.

  peak_memory.py BASE.json RUN.json [--generated] [--shared]

--generated: RUN's scene was a name (node 0 generates the whole scene in memory before it
distributes it). --shared: the nodes share one process (SMPI), so each reported figure is the
whole process's peak and only the sums over nodes can be checked.

Per node, data(n) = 48 T(n) + 8 Z + 4 Z + runs + gather + scheme buffers + eager messages
[+ node 0's]; the check
is  base - slack + 48 T(n) + 8 Z <= peak(n) <= base + data(n) + slack: the triangles and the
Z-buffer are written whole, so they are resident on top of what the tiny run had; the other
buffers may be only partly touched. (base: the tiny run's smallest peak for the lower bound, its
largest for the upper; under --shared the process's peak and the sums over the nodes.)
Exit 0 when every bound holds, 1 otherwise; prints one line per node (or the sums).
"""
import json
import os
import re
import sys

SLACK = 2 << 20            # page rounding, stdio and allocator bookkeeping
TRIANGLE = 48              # bytes of a triangle (.tri record = struct Triangle)
PIXEL = 8                  # bytes of a pixel: float z + RGBA8 (section 4.3)
QUEUED = 12                # bytes of an active pixel in a message (pixel_queue.h)
DPF_MESSAGE = 1 << 20      # COMPOSE_DEFAULT_MESSAGE_BYTES: a DPF/DPFL receive buffer

def source_define(relpath, name):
    """A #define of the project's source, read from it so that the bound follows the code."""
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", relpath)
    m = re.search(r"^#define %s (\d+)" % name, open(path).read(), re.M)
    if not m:
        sys.exit("peak_memory.py: no #define %s in %s" % (name, path))
    return int(m.group(1))


DPFS_RING = source_define("delta_renderer/compose/compose.h", "DPFS_RING")  # buffers per DPFS destination, allocated on demand
# what one small message holds until it is received: the shim's eager limit (NX_EAGER_BYTES unset)
# with the transport's fragment bookkeeping
EAGER = source_define("nx_shim/nx_core.cpp", "NX_DEFAULT_EAGER_BYTES") + 128
LARGE_GROUP = 2000         # distribute.h: triangles per large group
RECORD = 1024              # a NodeFrameRecord of the report, rounded up


def data_bytes(rep, node, triangles, generated, shared=False):
    r, c = rep["mesh"]
    n = rep["nodes"]
    z = rep["width"] * rep["height"]
    h = rep["height"]
    scheme = rep["scheme"]
    b = rep["buffer_bytes"]
    portion = -(-z // r)  # the largest phase-1 portion
    d = TRIANGLE * triangles + PIXEL * z           # the share and the Z-buffer
    d += 4 * z + 8 * 2 * (h + n) + 16 * (n + r)    # region map: owner per pixel, runs, sets
    d += 3 * (portion + 1)                         # gather scratch: 24-bit colour
    if node % c == 0:
        d += 3 * z                                 # the picture a row's parts pass through
    d += 8 * n                                     # node row/column tables
    if scheme == "bs":
        d += PIXEL * (z // 2 + 3)
    elif scheme == "pp":
        d += PIXEL * (portion + 2)
    elif scheme == "ppb":
        d += 2 * PIXEL * (portion + 2) + 16 * n
    elif scheme in ("dpf", "dpfl"):
        chunk = (DPF_MESSAGE - QUEUED) // QUEUED
        d += 2 * DPF_MESSAGE + QUEUED * (z + z // chunk + 2 * (r + c)) + 64 * (r + c)
    elif scheme in ("dpfs", "dpfsl"):
        d += z + 2 * b + (r - 1 + c - 1) * DPFS_RING * b + 9 * n + (r + c) * (DPFS_RING * 24 + 64)
    else:
        raise SystemExit("peak_memory.py: unknown scheme %r" % scheme)
    frames = len(rep["frames"])
    d += frames * RECORD + frames * 8 * 4           # report: the node's own records, frame maxima
    if not shared:
        # eager messages under Open MPI (NX's system buffers, docs/NX.md): a small message waits in
        # the transport's buffers until its receiver takes it; at most a frame's messages to and
        # from the node at once (a frame's first message leaves only after every node entered the
        # frame's barrier). SMPI's copies of messages in flight are the simulator's, outside it.
        d += EAGER * max(sum(f["nodes"][node]["messages_sent"]) + sum(f["nodes"][node]["messages_received"])
                         for f in rep["frames"])
    if node == 0:
        d += 3 * TRIANGLE * LARGE_GROUP + 40 * n     # distribution: raw and two packed groups
        d += frames * (n + 1) * RECORD               # the report's records, one node's as received
        if generated:
            d += TRIANGLE * rep["triangles"]         # the whole generated scene
    return d


def main(argv):
    args = [a for a in argv[1:] if not a.startswith("--")]
    flags = {a for a in argv[1:] if a.startswith("--")}
    if len(args) != 2 or flags - {"--generated", "--shared"}:
        raise SystemExit(__doc__)
    base = json.load(open(args[0]))
    rep = json.load(open(args[1]))
    if base["nodes"] != rep["nodes"]:
        raise SystemExit("peak_memory.py: BASE has %d nodes, RUN %d" % (base["nodes"], rep["nodes"]))
    nodes = rep["nodes"]
    generated = "--generated" in flags
    peaks = rep["peak_memory_bytes"]
    base_peaks = base["peak_memory_bytes"]
    tris = [nd["triangles"] for nd in rep["frames"][0]["nodes"]]
    z = rep["width"] * rep["height"]
    ok = True
    print("scheme %s, %d nodes (mesh %d x %d), %d x %d, %d triangles%s" %
          (rep["scheme"], nodes, rep["mesh"][0], rep["mesh"][1], rep["width"], rep["height"],
           rep["triangles"], ", one process (sums)" if "--shared" in flags else ""))
    if "--shared" in flags:
        # every node reports the process's peak: the same figure
        if len(set(peaks)) != 1 or len(set(base_peaks)) != 1:
            print("  the nodes report different peaks in one process: %s" % sorted(set(peaks))[:4])
            ok = False
        low = base_peaks[0] - SLACK + sum(TRIANGLE * t + PIXEL * z for t in tris)
        high = base_peaks[0] + sum(data_bytes(rep, k, tris[k], generated, True) for k in range(nodes)) + SLACK
        print("  process peak %.1f MiB; resident at least %.1f MiB; formula at most %.1f MiB (base %.1f)" %
              (peaks[0] / 2**20, low / 2**20, high / 2**20, base_peaks[0] / 2**20))
        ok = ok and low <= peaks[0] <= high
    else:
        base_max, base_min = max(base_peaks), min(base_peaks)
        for k in range(nodes):
            low = base_min - SLACK + TRIANGLE * tris[k] + PIXEL * z
            high = base_max + data_bytes(rep, k, tris[k], generated) + SLACK
            good = low <= peaks[k] <= high
            ok = ok and good
            print("  node %d: %d triangles, peak %.1f MiB, at least %.1f, at most %.1f (base %.1f)%s" %
                  (k, tris[k], peaks[k] / 2**20, low / 2**20, high / 2**20, base_max / 2**20,
                   "" if good else "  <-- out of bounds"))
    print("peak memory: %s" % ("within the formula" if ok else "OUT OF BOUNDS"))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
