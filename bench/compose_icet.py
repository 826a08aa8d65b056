#!/usr/bin/env python3
"""compose_icet.py: this project's compositor against IceT 2.2 on this project's own sub-images
(docs/COMPOSITION.md, "Against IceT").

    compose_icet.py [--build build] [--out out/icet] [--rounds 8] [--repeat 100]
                    [--schemes direct,dpfl,...] [--ranks 2,4] [--cases tetra:10,...]

For each case (scene, frame) and rank count N: `delta_render --frame F --dump-subimages DIR` on
N ranks (512 x 512, subpixel triangles kept, as IceT was fed), then ROUNDS interleaved rounds of
`delta_compose --input DIR --scheme S --repeat REPEAT` for every scheme, on N ranks. A run's
figure is its median over the repeats of delta_compose's total: the whole composition call
(the images checked and turned into keys, the scheme, the collect to rank 0: the parts IceT's
icetCompositeImage time holds), the maximum over ranks, every repeat started with the ranks in
step. The table gives the median over the rounds. IceT's figures are those measured on this
machine on 2026-12-20 with the same images (issue 17); IceT itself is not run here. Prints
figures, never fails on speed; exits 1 only when a run fails.
"""
import argparse
import os
import re
import statistics
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# (scene, frame, ranks) -> (IceT's best ms, its strategy): issue 17's table
ICET = {
    ("tetra", 10, 2): (0.27, "direct"), ("tetra", 20, 2): (0.75, "vtree"),
    ("teapot", 10, 2): (0.19, "vtree"), ("teapot", 20, 2): (0.49, "vtree"),
    ("tetra", 10, 4): (0.77, "direct"), ("tetra", 20, 4): (1.43, "direct"),
    ("teapot", 10, 4): (0.42, "direct"), ("teapot", 20, 4): (0.85, "direct"),
}
ALL_SCHEMES = ["bs", "pp", "ppb", "dpf", "dpfl", "dpfs", "dpfsl", "direct", "radixk", "swap23"]
LINE = re.compile(r"total ([0-9.]+) ms per picture")


def mpirun(n):
    cmd = ["mpirun", "--oversubscribe", "--bind-to", "none", "--mca", "btl", "self,vader"]
    if os.geteuid() == 0:
        cmd.insert(1, "--allow-run-as-root")
    return cmd + ["-np", str(n)]


def run(cmd):
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        sys.stderr.write("compose_icet: failed (%d): %s\n%s" % (p.returncode, " ".join(cmd), p.stderr))
        sys.exit(1)
    return p.stdout


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "icet"))
    ap.add_argument("--rounds", type=int, default=8)
    ap.add_argument("--repeat", type=int, default=100)
    ap.add_argument("--schemes", default=",".join(ALL_SCHEMES))
    ap.add_argument("--ranks", default="2,4")
    ap.add_argument("--cases", default="tetra:10,tetra:20,teapot:10,teapot:20")
    a = ap.parse_args()
    render = os.path.join(a.build, "delta_renderer", "delta_render")
    compose = os.path.join(a.build, "delta_renderer", "delta_compose")
    schemes = a.schemes.split(",")
    os.makedirs(a.out, exist_ok=True)
    rows = []
    for n in [int(x) for x in a.ranks.split(",")]:
        for case in a.cases.split(","):
            scene, frame = case.split(":")
            frame = int(frame)
            d = os.path.join(a.out, "%s-%02d-np%d" % (scene, frame, n))
            run(mpirun(n) + [render, "--scene", scene, "--frame", str(frame), "--scheme", "pp",
                             "--dump-subimages", d, "--quiet"])
            times = {s: [] for s in schemes}
            for _ in range(a.rounds):
                for s in schemes:
                    if s == "bs" and n & (n - 1):
                        continue
                    out = run(mpirun(n) + [compose, "--input", d, "--scheme", s, "--repeat",
                                           str(a.repeat), "--quiet"])
                    m = LINE.search(out)
                    times[s].append(float(m.group(1)))
            med = {s: statistics.median(v) for s, v in times.items() if v}
            best = min(med, key=med.get)
            icet = ICET.get((scene, frame, n))
            rows.append((scene, frame, n, icet, best, med))
            sys.stdout.write("%s frame %d, %d ranks: %s\n" % (scene, frame, n, "  ".join(
                "%s %.3f" % (s, med[s]) for s in schemes if s in med)))
            sys.stdout.flush()
    print("\n| sub-images | N | IceT 2.2, best strategy | fastest scheme here | here / IceT | DPFL |")
    print("|---|---|---|---|---|---|")
    for scene, frame, n, icet, best, med in rows:
        if icet:
            r = icet[0] / med[best]
            verdict = "%.2fx faster" % r if r >= 1 else "%.2fx slower" % (1 / r)
            ic = "%.2f (%s)" % icet
        else:
            verdict, ic = "", "not measured"
        dpfl = "%.3f" % med["dpfl"] if "dpfl" in med else ""
        print("| %s, frame %d | %d | %s | %.3f (%s) | %s | %s |" % (scene, frame, n, ic, med[best], best, verdict,
                                                              dpfl))
    print("\n(ms per picture: the whole call, the maximum over ranks; median over %d "
          "interleaved rounds of the median of %d repeats)" % (a.rounds, a.repeat))


if __name__ == "__main__":
    main()
