#!/usr/bin/env python3
"""The ratio test's confirmation, fixed in advance (issue 15; docs/results-runs.md, "The ratio
test: one look, fixed in advance").

The ratio test's calibrated rank p (lib/seismic/ratio.hpp, docs/null-models.md) was first read
on 2026-12-25 on the published catalog of 11 800 s (parts 1-6): P(R) differs from its
shuffles there (rank p 0.006 against whole events, 0.001 against the paper's shuffle), so its
5 % level no longer holds on those data. This test reads only what was run after part-6: the
later parts and the live part, joined (gs-join), against 1 000 whole-event shuffles (seed 2)
within 100 s blocks (gs-shuffle --block 100), the results page's analysis (configs/analysis/
{shuffle,stats}.toml, gs-stats seed 1). The one number tested, at 5 %: P(R)'s rank p. The
blocks because a drifting rate alone, with no correlation, makes the rank p against whole-run
shuffles fall below 0.05 in 31-44 % of independent catalogs drifting as the bed does, and in
its nominal 5 % against 100 s blocks (null_calibration_test.cpp). It runs once, when that
sample first spans MIN_SPAN seconds (default 5 600 s, half the catalog it was found in);
before, it refuses and says how far it is; after, it refuses again, because its table exists.

  pipelines/ratio_confirm.py [--after 6] [--min-span 5600] [--bin bin]
                             [--out results/base/ratio-confirmation.md]

Beside the tested number, not tested: P(R_w)'s rank p (100 s blocks); P(R)'s against whole-run
whole-event shuffles and against the paper's shuffle; P(R)'s conservative KS p.
Standard library only; the tools do the work.
"""

import argparse
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import compare_replicas as cr  # noqa: E402
from omori_confirm import ALPHA, BLOCK, joined_sample, summary_against  # noqa: E402

# The look fixed in advance: (the last part looked at before it, its table); the threshold
# studies hold back the ratio rows of runs past that part until the table exists.
LOOK = (6, "results/base/ratio-confirmation.md")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog="Exit codes: 0 ok; 1 a refusal or a failed tool (one line saying why); "
                                        "2 bad arguments.")
    ap.add_argument("--after", type=int, default=LOOK[0], help="the last part already looked at")
    ap.add_argument("--min-span", type=float, default=5600.0, help="the sample's size at the one look [s]")
    ap.add_argument("--bin", default="bin")
    ap.add_argument("--out", default=LOOK[1])
    a = ap.parse_args()
    cr.BIN = a.bin
    with tempfile.TemporaryDirectory() as tmp:
        parts, runs, got, span = joined_sample(a.after, a.min_span, a.out, tmp, "ratio_confirm")
        blocks = summary_against(tmp, "whole-event", BLOCK)
        whole = summary_against(tmp, "whole-event")
        paper = summary_against(tmp, "paper")
    p = blocks["ratio_R_ks_rank_p"][0]
    verdict = "confirmed" if p <= ALPHA else "not confirmed"
    lines = [f"The ratio test's one confirmatory look (`pipelines/ratio_confirm.py`): the catalogs run after "
             f"part-{a.after} ({', '.join(os.path.basename(x) for x in parts)}), against 1 000 shuffles of each "
             f"null model (seed 2; the tested ones within 100 s blocks), gs-stats seed 1, at the catalog's Udot_c = {float(got['threshold']):.4g} W.", "",
             "| | |", "|---|---|",
             f"| runs | {'; '.join(runs)} |",
             f"| span | {span:.0f} s |",
             f"| events | {got['count']} |",
             f"| **P(R): rank p against whole events within {BLOCK:g} s blocks** (tested at {ALPHA:g}) | "
             f"**{p:.3g}: {verdict}** |",
             f"| not tested: P(R_w), rank p against whole events within {BLOCK:g} s blocks | "
             f"{blocks['ratio_Rw_ks_rank_p'][0]:.3g} |",
             f"| not tested: P(R), rank p against whole events, whole runs (a drifting rate counts) | "
             f"{whole['ratio_R_ks_rank_p'][0]:.3g} |",
             f"| not tested: P(R), rank p against the paper's shuffle | {paper['ratio_R_ks_rank_p'][0]:.3g} |",
             f"| not tested: P(R), KS p against whole events (conservative) | {whole['ratio_R_ks_shuffled_p'][0]:.3g} |"]
    cr.write_table(a.out, lines)


if __name__ == "__main__":
    sys.exit(main())
