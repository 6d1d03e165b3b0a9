"""The suite's one comparison statistic (docs/statistics.md) and the loaders of committed JSON.

Planner A against planner B on the same scenarios: for every seed on which both served every GU,
r = d_A / d_B - 1; the statistic is the mean of r with a Student-t 95% interval over those n seeds.
Negative means A flies shorter.
"""
import gzip
import json
import math
import os
import statistics

# Two-sided 95% quantiles of Student's t, by degrees of freedom (n - 1); a table, so that the
# tool needs nothing beyond the standard library.
_T975 = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 6: 2.447, 7: 2.365, 8: 2.306, 9: 2.262,
         10: 2.228, 11: 2.201, 12: 2.179, 13: 2.160, 14: 2.145, 15: 2.131, 16: 2.120, 17: 2.110,
         18: 2.101, 19: 2.093, 20: 2.086, 21: 2.080, 22: 2.074, 23: 2.069, 24: 2.064, 25: 2.060,
         26: 2.056, 27: 2.052, 28: 2.048, 29: 2.045, 30: 2.042, 40: 2.021, 60: 2.000, 120: 1.980}


def t975(df):
    """The 0.975 quantile of t with df degrees of freedom (the next smaller tabulated df above 30)."""
    if df in _T975:
        return _T975[df]
    return _T975[max(k for k in _T975 if k <= df)] if df > 30 else float("nan")


def load(path):
    """A committed JSON document, plain or gzip-compressed (FILE.json or FILE.json.gz)."""
    if not os.path.exists(path) and os.path.exists(path + ".gz"):
        path += ".gz"
    opener = gzip.open if path.endswith(".gz") else open
    with opener(path, "rt", encoding="utf-8") as f:
        return json.load(f)


def runs_by_seed(doc, planner, gu_count, altitude=None):
    """{seed: run} of one planner and I (at one altitude if given)."""
    out = {}
    for r in doc["runs"]:
        if r["planner"] == planner and r["gu_count"] == gu_count:
            if altitude is None or abs(r["altitude_m"] - altitude) < 1e-9:
                out[r["seed"]] = r
    return out


class Paired:
    """The paired per-seed relative difference of A against B: mean, 95% interval, n."""

    def __init__(self, diffs):
        self.diffs = list(diffs)
        self.n = len(self.diffs)
        self.mean = statistics.fmean(self.diffs) if self.diffs else float("nan")
        if self.n >= 2:
            half = t975(self.n - 1) * statistics.stdev(self.diffs) / math.sqrt(self.n)
            self.lo, self.hi = self.mean - half, self.mean + half
        else:
            self.lo = self.hi = float("nan")

    def text(self, digits=1):
        """"-3.5% [-12.0%, +5.0%], n = 3" (no interval for n = 1)."""
        f = f"{{:+.{digits}f}}%"
        if self.n == 0:
            return "no seed where both served every GU"
        if self.n == 1:
            return f"{f.format(100 * self.mean)} (n = 1, no interval)"
        return f"{f.format(100 * self.mean)} [{f.format(100 * self.lo)}, {f.format(100 * self.hi)}], n = {self.n}"


def paired(doc_a, a, doc_b, b, gu_count, altitude=None):
    """A (planner a in doc_a) against B (planner b in doc_b), on the seeds both served completely."""
    ra, rb = runs_by_seed(doc_a, a, gu_count, altitude), runs_by_seed(doc_b, b, gu_count, altitude)
    diffs = [ra[s]["distance_m"] / rb[s]["distance_m"] - 1 for s in sorted(ra)
             if s in rb and ra[s]["served_all"] and rb[s]["served_all"]]
    return Paired(diffs)


def ratio_of_means(doc_a, a, doc_b, b, gu_count):
    """mean(d_A) / mean(d_B) - 1 over each planner's served-all runs (the summary's means)."""
    def mean(doc, p):
        xs = [r["distance_m"] for r in runs_by_seed(doc, p, gu_count).values() if r["served_all"]]
        return statistics.fmean(xs) if xs else float("nan")
    return mean(doc_a, a) / mean(doc_b, b) - 1


def served_mean_std(doc, planner, gu_count, altitude=None):
    """(mean, sample std, served, n) of the distance over the runs that served every GU."""
    runs = list(runs_by_seed(doc, planner, gu_count, altitude).values())
    xs = [r["distance_m"] for r in runs if r["served_all"]]
    mean = statistics.fmean(xs) if xs else float("nan")
    sd = statistics.stdev(xs) if len(xs) > 1 else 0.0
    return mean, sd, len(xs), len(runs)
