#!/usr/bin/env python3
"""How the base case's statistics move with the threshold Udot_c (issue 15: the floor rule
puts Udot_c 100x above the paper's 1e-6 W; a referee asks which of our differences from the
paper are that choice).

  pipelines/threshold_study.py [--part live | --runs "r1 12 16" "r2 11 17"] [--thresholds 3e-5,catalog,...]
                               [--bridges 0,3e-5,...] [--shuffles 200] [--shuffle-blocks 0,100,...] [--out results/base/threshold-study.md]

Cuts the same series (runs/results/rN/seg-NNN.series.h5, each run's consecutive segments one
run; default: --part's, results/base/parts/PART.segments, PART = live) at each Udot_c with
gs-events, shuffles each catalog whole (gs-shuffle --model whole-event, seed 1) and runs
gs-stats on it (seed 1). One row per threshold: the events, the time above Udot_c, beta,
gamma (gs-stats' fit, and the least-squares slope 1/gamma of log T on log S over all events),
the P(tau) and P(tau_w) exponents at S_c = 1e-6 J, c(0), and the whole-event rank p
of productivity, of the Omori rates (all classes) and of the ratio test (P(R), P(R_w)). "catalog" in --thresholds is the
part's own Udot_c (results/base/parts/PART.catalog.h5's @threshold). The series must exist (this machine's
runs); the table records which it read. A threshold with too few events for gs-stats' fits
keeps its count and time above, and says "too few events" in the other rows. On the part's runs, the column at its Udot_c must
count what results/base/parts/PART.catalog.h5 holds, or the study refuses. While the Omori
confirmation waits (pipelines/omori_confirm.py), runs that reach into its sample print "held
back" in the Omori row; likewise the ratio rows while the ratio test's look waits
(pipelines/ratio_confirm.py). --bridges adds, for each Udot_c, columns cut with gs-events
--bridge-power (events joined across rests whose power stays above it; 0: the paper's cut);
their "time above" row is then the time inside events. --shuffle-blocks adds, for each of them, columns
whose shuffles permute only within B-second blocks of each run (gs-shuffle --block B; 0: whole
runs), keeping the event rate on longer scales: a null model for a rate that drifts
(docs/null-models.md, "A rate that drifts"). Standard library only; the tools do the work.
"""

import argparse
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import compare_replicas as cr  # noqa: E402
from results_page import read_summary  # noqa: E402
from omori_confirm import held_back, held_back_by_any_look  # noqa: E402
from ratio_confirm import LOOK as RATIO_LOOK  # noqa: E402
from compare_dt_segment import log_slope  # noqa: E402

PARTS = "results/base/parts"

ROWS = [("events", "events", "{:.0f}"),
        ("beta", "β", "{:.2f} ± {:.2f}"),
        ("gamma", "γ", "{:.2f} ± {:.2f}"),
        ("ts_slope", "1/γ by least squares, all events", "{:.2f} ± {:.2f}"),
        ("tau_exponent_sc1e-06", "P(τ) exp.", "{:.2f} ± {:.2f}"),
        ("tau_w_exponent_sc1e-06", "P(τ_w) exp.", "{:.2f} ± {:.2f}"),
        ("c0", "c(0)", "{:.2f} ± {:.2f}"),
        ("productivity_vs_shuffled_rank_p", "productivity rank p", "{:.2g}"),
        ("omori_vs_shuffled_rank_p_all_classes", "Omori rank p", "{:.2g}"),
        ("ratio_R_ks_rank_p", "P(R) rank p", "{:.2g}"),
        ("ratio_Rw_ks_rank_p", "P(R_w) rank p", "{:.2g}")]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter,
                         epilog="Exit codes: 0 ok; 1 a refusal or a failed tool (one line saying why); 2 bad arguments.")
    ap.add_argument("--runs", nargs="+", help='"rN FIRST LAST" per run (default: the part\'s)')
    ap.add_argument("--part", default="live", help="results/base/parts/PART.{segments,catalog.h5} (default live)")
    ap.add_argument("--thresholds", default="3e-5,5e-5,catalog,2e-4,4e-4",
                    help="Udot_c values [W]; catalog: the part's")
    ap.add_argument("--bridges", default="0", help="bridge powers [W] per Udot_c (gs-events --bridge-power); 0: none")
    ap.add_argument("--shuffles", type=int, default=200)
    ap.add_argument("--shuffle-blocks", default="0",
                    help="shuffle blocks [s] per column (gs-shuffle --block; 0: whole runs)")
    ap.add_argument("--bin", default="bin")
    ap.add_argument("--out", default="results/base/threshold-study.md")
    a = ap.parse_args()
    cr.BIN = a.bin
    try:
        blocks = [float(v) for v in a.shuffle_blocks.split(",")]
        if not all(0 <= v < float("inf") for v in blocks):
            raise ValueError
    except ValueError:
        raise SystemExit(f"threshold_study: --shuffle-blocks must be lengths >= 0 [s], not {a.shuffle_blocks}")
    part = f"{PARTS}/{a.part}"
    for f in (part + ".segments", part + ".catalog.h5"):
        if not os.path.exists(f):
            raise SystemExit(f"threshold_study: {f} is missing (scripts/results-collect.sh writes it)")
    ref = cr.attrs(part + ".catalog.h5")
    runs = a.runs or [ln for ln in open(part + ".segments").read().splitlines() if ln.strip()]
    try:
        parsed = [(name, int(first), int(last)) for name, first, last in (spec.split() for spec in runs)]
    except ValueError:
        raise SystemExit(f"threshold_study: runs must be \"rN FIRST LAST\", not {runs}")
    thresholds = [ref["threshold"] if x == "catalog" else x for x in a.thresholds.split(",")]
    bridges = a.bridges.split(",")
    try:
        if any(float(b) < 0 for b in bridges):
            raise ValueError
    except ValueError:
        raise SystemExit(f"threshold_study: --bridges must be powers >= 0 [W], not {a.bridges}")
    files, counts = [], []
    for name, first, last in parsed:
        segs = [f"runs/results/{name}/seg-{k:03d}.series.h5" for k in range(first, last + 1)]
        missing = [s for s in segs if not os.path.exists(s)]
        if missing:
            raise SystemExit(f"threshold_study: {missing[0]} is missing (the series of this machine's runs)")
        files += segs
        counts.append(str(len(segs)))
    cols = []
    with tempfile.TemporaryDirectory() as tmp:
        for x, b, blk in ((x, b, blk) for x in thresholds for b in bridges for blk in blocks):
            cat, sh, st = (os.path.join(tmp, f"{x}-{b}-{blk:g}.{s}.h5") for s in ("catalog", "shuffles", "stats"))
            tables = os.path.join(tmp, f"{x}-{b}-{blk:g}.tables")
            cr.run(f"{a.bin}/gs-events", "-i", *files, "--segments", ",".join(counts), "--threshold", x,
                   "--bridge-power", b, "-o", cat, "-q")
            cr.run(f"{a.bin}/gs-shuffle", "--model", "whole-event", "--count", str(a.shuffles), "--seed", "1",
                   "--block", f"{blk:g}", "-i", cat, "-o", sh, "-q")
            r = subprocess.run([f"{a.bin}/gs-stats", "--seed", "1", "-i", cat, "--shuffles", sh, "-o", st,
                                "--tables", tables, "-q"], capture_output=True, text=True)
            if r.returncode != 0 and "need at least" not in r.stderr:
                raise SystemExit(f"threshold_study: gs-stats at Udot_c = {x} W: exit {r.returncode}: {r.stderr.strip()}")
            # Too few events for the fits at a high Udot_c is an answer, not a failure: that
            # column keeps its count and time above, and says so.
            got = cr.attrs(cat)
            s = read_summary(os.path.join(tables, "summary.txt"))[0] if r.returncode == 0 else {"too_few": True}
            s["events"] = (float(got["count"]), 0.0)
            s["active"] = (100 * float(got["active_fraction"]), 0.0)
            # The slope of log T on log S over every event: no binning or fit range to move
            # with the catalog, as gs-stats' γ fit does (the paper's 1/γ is 0.83).
            ev = os.path.join(tmp, f"{x}-{b}.events.txt")
            cr.run(f"{a.bin}/gs-export", "catalog", "-i", cat, "-o", ev, "--s-c", "0", "-q")
            rows = cr.table(ev)  # onset duration size ...
            s["ts_slope"] = log_slope([r[2] for r in rows], [r[1] for r in rows])
            # The part's series at its own Udot_c, unbridged, must give its catalog back.
            if (not a.runs and float(b) == 0 and abs(float(x) / float(ref["threshold"]) - 1) < 1e-9
                    and got["count"] != ref["count"]):
                raise SystemExit(f"threshold_study: {got['count']} events at Udot_c = {x} W, but "
                                 f"{part}.catalog.h5 has {ref['count']}: not the part's series")
            cols.append(((float(x), float(b), blk), s))
    span = sum(float(cr.attrs(f"results/base/{name}/seg-{k:03d}.catalog.h5")["span"])
               for name, first, last in parsed for k in range(first, last + 1))
    varied = ", ".join(w for w, on in (("Udot_c", len(thresholds) > 1), ("bridge", len(bridges) > 1),
                                        ("shuffle block", len(blocks) > 1)) if on) or "Udot_c"
    lines = [f"The same series, a column per {varied} (`pipelines/threshold_study.py`): runs {', '.join(runs)} "
             f"({span:.0f} s), "
             + f"each catalog against {a.shuffles} whole-event shuffles (seed 1), gs-stats seed 1. "
             f"The catalog's Udot_c is {float(ref['threshold']):.3g} W; the paper's is 1e-6 W.", "",
             "| Udot_c [W] | " + " | ".join(f"{x:.3g}" for (x, _, _), _ in cols) + " |",
             "|---|" + "---|" * len(cols)]
    if any(blk > 0 for (_, _, blk), _ in cols):
        lines.append("| shuffled within blocks of [s] (rate kept above) | "
                     + " | ".join(f"{blk:g}" if blk > 0 else "whole runs" for (_, _, blk), _ in cols) + " |")
    if any(b > 0 for (_, b, _), _ in cols):
        lines += ["| rests bridged above [W] | " + " | ".join(f"{b:.3g}" if b > 0 else "none" for (_, b, _), _ in cols) + " |",
                  "| time inside events [%] | " + " | ".join(f"{s['active'][0]:.1f}" for _, s in cols) + " |"]
    else:
        lines.append("| time above Udot_c [%] | " + " | ".join(f"{s['active'][0]:.1f}" for _, s in cols) + " |")
    # Runs of a pending look's sample: the look is omori_confirm.py's, or ratio_confirm.py's.
    held = {"omori": held_back_by_any_look(parsed) and "omori_confirm.py",
            "ratio": held_back(parsed, *RATIO_LOOK) and "ratio_confirm.py"}
    for key, label, fmt in ROWS:
        by = held.get(key.split("_")[0])
        if by:
            lines.append(f"| {label} | " + " | ".join(f"held back ({by})" for _ in cols) + " |")
            continue
        cells = [fmt.format(*s[key]) if key in s else "too few events" if s.get("too_few") else "–" for _, s in cols]
        lines.append(f"| {label} | " + " | ".join(cells) + " |")
    cr.write_table(a.out, lines)


if __name__ == "__main__":
    sys.exit(main())
