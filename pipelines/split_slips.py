#!/usr/bin/env python3
"""Are the early "aftershocks" of the base case pieces of one slip? (docs/results.md, "Null
models": after mainshocks of S >= 1e-5 J the next events come sooner than the whole-event
shuffles give, after rests of ~0.1 s.)

  pipelines/split_slips.py [--bin bin] [--part live] [--out results/base/split-slips.md]

For every run of a part (results/base/parts/PART.segments; its series under runs/results/rN/,
its catalog results/base/parts/PART.catalog.h5; default the live part) it reads the power between
each event's end and the next event's onset, and reports, for the gaps that follow a
mainshock of S >= S_MS and end within WINDOW_S of its onset, and for all other gaps: how many,
their median rest, the median of the power's minimum inside the gap, and the fractions of gaps
whose minimum stays above 3x the series' median power (the creep floor) or falls below it.
A gap that never comes down to the floor is a slip whose power dipped under Udot_c, not a
stop. Standard library only; gs-export reads the series.
"""

import argparse
import bisect
import os
import statistics
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import compare_replicas as cr  # noqa: E402

S_MS = 1e-5     # J: the mainshock classes where the Omori excess sits
WINDOW_S = 2.0  # s after the mainshock's onset


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter,
                         epilog="Exit codes: 0 ok; 1 a refusal or a failed tool (one line saying why); 2 bad arguments.")
    ap.add_argument("--bin", default="bin")
    ap.add_argument("--part", default="live", help="results/base/parts/PART.{segments,catalog.h5} (default live)")
    ap.add_argument("--out", default="results/base/split-slips.md")
    a = ap.parse_args()
    segments, catalog = (f"results/base/parts/{a.part}.{x}" for x in ("segments", "catalog.h5"))
    for f in (segments, catalog):
        if not os.path.exists(f):
            raise SystemExit(f"split_slips: {f} is missing (scripts/results-collect.sh writes it)")
    runs = [ln.split() for ln in open(segments) if ln.strip()]
    after, other, floors = [], [], []
    with tempfile.TemporaryDirectory() as tmp:
        ev_txt = os.path.join(tmp, "events.txt")
        cr.run(f"{a.bin}/gs-export", "catalog", "-i", catalog, "-o", ev_txt, "--s-c", "0", "-q")
        events = cr.table(ev_txt)  # onset duration size peak replica ...
        for k, (name, first, last) in enumerate(runs):
            t, power = [], []
            for n in range(int(first), int(last) + 1):
                series = f"runs/results/{name}/seg-{n:03d}.series.h5"
                if not os.path.exists(series):
                    raise SystemExit(f"split_slips: {series} is missing (the series of this machine's runs)")
                txt = os.path.join(tmp, "series.txt")
                cr.run(f"{a.bin}/gs-export", "series", "-i", series, "-o", txt, "--columns", "t,power",
                    "--max-rows", "100000000", "-q")
                for tt, pp in cr.table(txt):
                    t.append(tt)
                    power.append(pp)
            floor = statistics.median(power)
            floors.append(floor)
            mine = sorted(e for e in events if int(e[4]) == k)
            for m, nxt in zip(mine, mine[1:]):
                end = m[0] + m[1]
                i0, i1 = bisect.bisect_right(t, end), bisect.bisect_left(t, nxt[0])
                if i1 <= i0:
                    continue
                gap = (nxt[0] - end, min(power[i0:i1]) / floor)
                (after if m[2] >= S_MS and nxt[0] - m[0] < WINDOW_S else other).append(gap)

    def cells(gaps):
        if not gaps:
            return ["0", "–", "–", "–", "–"]
        rest = [g[0] for g in gaps]
        low = [g[1] for g in gaps]
        return [str(len(gaps)), f"{statistics.median(rest):.3f}", f"{statistics.median(low):.1f}",
                f"{sum(x > 3 for x in low) / len(low):.2f}", f"{sum(x < 1 for x in low) / len(low):.2f}"]

    lines = [f"Gaps between consecutive events of {'the live part' if a.part == 'live' else a.part} ({', '.join(' '.join(r) for r in runs)}; "
             f"`pipelines/split_slips.py`): the power's minimum inside each gap, in units of its run's median "
             f"power (the creep floor: {', '.join(f'{f:.2g}' for f in floors)} W).", "",
             "| gaps | count | median rest [s] | median of the gap's minimum / floor | minimum > 3 floor | minimum < floor |",
             "|---|---|---|---|---|---|",
             f"| within {WINDOW_S:g} s of a mainshock with S ≥ {S_MS:g} J | " + " | ".join(cells(after)) + " |",
             "| all others | " + " | ".join(cells(other)) + " |",
             "| all others with rest < 0.2 s | " + " | ".join(cells([g for g in other if g[0] < 0.2])) + " |"]
    cr.write_table(a.out, lines)


if __name__ == "__main__":
    sys.exit(main())
