#!/usr/bin/env python3
"""compose_icet.py: this project's compositor against IceT 2.2 on this project's own sub-images
(docs/COMPOSITION.md, "Against IceT").

    compose_icet.py [--build build] [--out out/icet] [--rounds 8] [--repeat 100]
                    [--schemes direct,dpfl,...] [--ranks 2,4] [--cases tetra:10,...]
                    [--icet DIR|fetch|off]

For each case (scene, frame) and rank count N: `delta_render --frame F --dump-subimages DIR` on
N ranks (512 x 512, subpixel triangles kept, as IceT was fed), then ROUNDS interleaved rounds of
`delta_compose --input DIR --scheme S --repeat REPEAT` for every scheme, on N ranks. A run's
figure is its median over the repeats of delta_compose's total: the whole composition call
(the images checked and turned into keys, the scheme, the collect to rank 0: the parts IceT's
icetCompositeImage time holds), the maximum over ranks, every repeat started with the ranks in
step. The table gives the median over the rounds.

IceT itself runs when --icet names a folder holding bench/icet_fetch.sh's build (DIR/icet_bench
against IceT 2.2.0 from Debian 12's paraview packages); the default is out/icet-peer when it
holds a built icet_bench, else off; `--icet fetch` runs icet_fetch.sh first (fetches and builds
into out/icet-peer, or does nothing when that is done), `--icet off` never runs IceT. Then every
round also runs `icet_bench --input DIR --strategy S --repeat REPEAT` for the strategies direct,
reduce, vtree, sequential (single-image strategy auto) and split, after the schemes, with the
same mpirun flags: its figure is the median over the repeats of the whole icetCompositeImage
call (the collect to rank 0 included), the maximum over ranks, every repeat started with the
ranks in step, as delta_compose's. The table then gives IceT's best strategy and its median from
this run, the fastest scheme here and the ratio, with the figures measured on this machine on
2026-12-20 (issue 17) as a reference column; the every-scheme lines list IceT's strategies too
(icet-direct, ...). An icet_bench run that crashes is run again, twice at most, with a line on
stderr (IceT 2.2.0's unordered direct send reads past an array: bench/icet_bench.c). Without
IceT, the table compares with the 2026-12-20 figures alone. Prints figures, never fails on speed;
exits 1 only when a run fails.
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
ICET_STRATEGIES = ["direct", "reduce", "vtree", "sequential", "split"]  # single-image strategy auto
ICET_PEER = os.path.join(ROOT, "out", "icet-peer")  # bench/icet_fetch.sh's default folder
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


def run_icet(cmd, tries=3):
    """run(cmd) for icet_bench, run again (up to TRIES in all) when a rank died of a signal: IceT
    2.2.0's unordered direct send reads past an array and now and then crashes (icet_bench.c)."""
    for k in range(tries):
        p = subprocess.run(cmd, capture_output=True, text=True)
        if p.returncode == 0:
            return p.stdout
        crashed = p.returncode < 0 or p.returncode >= 128 or "exited on signal" in p.stderr
        if not crashed or k + 1 == tries:
            sys.stderr.write("compose_icet: failed (%d): %s\n%s" % (p.returncode, " ".join(cmd), p.stderr))
            sys.exit(1)
        sys.stderr.write("compose_icet: icet_bench crashed (%d), running it again (IceT 2.2.0's direct send; "
                         "bench/icet_bench.c): %s\n" % (p.returncode, " ".join(cmd)))


def icet_bench_in(d):
    b = os.path.join(d, "icet_bench")
    return b if os.path.isfile(b) and os.access(b, os.X_OK) else None


def resolve_icet(choice):
    """The icet_bench to run, or None for IceT off."""
    if choice is None:  # the default: out/icet-peer when built there
        return icet_bench_in(ICET_PEER)
    if choice in ("off", "none"):
        return None
    if choice == "fetch":
        fetch = os.path.join(ROOT, "bench", "icet_fetch.sh")
        if subprocess.run(["sh", fetch, ICET_PEER]).returncode != 0:
            sys.stderr.write("compose_icet: %s failed\n" % fetch)
            sys.exit(1)
        choice = ICET_PEER
    b = icet_bench_in(os.path.abspath(choice))
    if not b:
        sys.stderr.write("compose_icet: --icet %s: no built icet_bench there (sh bench/icet_fetch.sh %s builds it)\n"
                         % (choice, choice))
        sys.exit(1)
    return b


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "icet"))
    ap.add_argument("--rounds", type=int, default=8)
    ap.add_argument("--repeat", type=int, default=100)
    ap.add_argument("--schemes", default=",".join(ALL_SCHEMES))
    ap.add_argument("--ranks", default="2,4")
    ap.add_argument("--cases", default="tetra:10,tetra:20,teapot:10,teapot:20")
    ap.add_argument("--icet", default=None, metavar="DIR|fetch|off",
                    help="run IceT's icet_bench from DIR too (default: out/icet-peer if built there, else off; "
                         "fetch: bench/icet_fetch.sh first)")
    a = ap.parse_args()
    icet_bench = resolve_icet(a.icet)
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
            itimes = {s: [] for s in ICET_STRATEGIES} if icet_bench else {}
            for _ in range(a.rounds):
                for s in schemes:
                    if s == "bs" and n & (n - 1):
                        continue
                    out = run(mpirun(n) + [compose, "--input", d, "--scheme", s, "--repeat",
                                           str(a.repeat), "--quiet"])
                    m = LINE.search(out)
                    times[s].append(float(m.group(1)))
                for s in itimes:  # IceT in the same round, after the schemes, every round alike
                    out = run_icet(mpirun(n) + [icet_bench, "--input", d, "--strategy", s, "--single-image",
                                                "auto", "--repeat", str(a.repeat), "--quiet"])
                    m = LINE.search(out)
                    itimes[s].append(float(m.group(1)))
            med = {s: statistics.median(v) for s, v in times.items() if v}
            best = min(med, key=med.get)
            imed = {s: statistics.median(v) for s, v in itimes.items() if v}
            icet = ICET.get((scene, frame, n))
            rows.append((scene, frame, n, icet, best, med, imed))
            sys.stdout.write("%s frame %d, %d ranks: %s\n" % (scene, frame, n, "  ".join(
                ["%s %.3f" % (s, med[s]) for s in schemes if s in med] +
                ["icet-%s %.3f" % (s, imed[s]) for s in ICET_STRATEGIES if s in imed])))
            sys.stdout.flush()
    if icet_bench:
        icet_table(rows, a)
        return
    print("\n| sub-images | N | IceT 2.2, best strategy | fastest scheme here | here / IceT | DPFL |")
    print("|---|---|---|---|---|---|")
    for scene, frame, n, icet, best, med, _ in rows:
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


def icet_table(rows, a):
    """The table when IceT ran in the same rounds: its best strategy here against the fastest scheme."""
    print("\n| sub-images | N | IceT 2.2 here, best strategy | fastest scheme here | here / IceT | DPFL |"
          " IceT 2026-12-20 (issue 17) |")
    print("|---|---|---|---|---|---|---|")
    for scene, frame, n, icet, best, med, imed in rows:
        ibest = min(imed, key=imed.get)
        r = imed[ibest] / med[best]
        verdict = "%.2fx faster" % r if r >= 1 else "%.2fx slower" % (1 / r)
        dpfl = "%.3f" % med["dpfl"] if "dpfl" in med else ""
        ref = "%.2f (%s)" % icet if icet else "not measured"
        print("| %s, frame %d | %d | %.3f (%s) | %.3f (%s) | %s | %s | %s |" % (
            scene, frame, n, imed[ibest], ibest, med[best], best, verdict, dpfl, ref))
    print("\n(ms per picture: the whole call -- delta_compose's composition, IceT's icetCompositeImage --, the "
          "maximum over ranks; median over %d interleaved rounds, IceT's strategies run in the same rounds, of the "
          "median of %d repeats; the last column is issue 17's fixed figure, for reference)" % (a.rounds, a.repeat))


if __name__ == "__main__":
    main()
