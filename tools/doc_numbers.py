#!/usr/bin/env python3
"""Writes or checks the generated parts of README.md and docs/: every block between
`<!-- generated: NAME -->` and `<!-- end -->` is the text NAME's generator makes from the
committed JSON in results/, so a quoted number cannot drift from its data.

    /usr/bin/python3 tools/doc_numbers.py --check    # exit 1 and a diff when a block differs (ctest doc_numbers)
    /usr/bin/python3 tools/doc_numbers.py --write    # rewrite the blocks from the data

Exit codes: 0 every block matches (or was written), 1 a block differs, 2 bad input (unknown
block name, unterminated block, missing data file).
"""
import argparse
import difflib
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from docnumbers import budget, learning, order_split, stats, tables, torch_peer, verdicts  # noqa: E402

# The documents that hold generated blocks (the others quote no run's numbers).
DOCUMENTS = ["README.md", "results/README.md", "docs/paper.md", "docs/paper-budget.md", "docs/order-split.md",
             "docs/td3.md",
             "results/td3_torch/README.md"]

GENERATORS = {
    "readme-quickstart": tables.readme_quickstart,
    "readme-results": tables.readme_results,
    "readme-verdicts": verdicts.readme_verdicts,
    "results-gaps": tables.results_gaps,
    "results-served": tables.served_counts,
    "readme-report-time": tables.report_time,
    "paper-altitude": verdicts.paper_altitude,
    "paper-fig2c": learning.fig2c,
    "paper-verdicts": verdicts.paper_verdicts,
    "paper-budget-td3-paper": learning.paper_budget_td3_paper,
    "order-split-fast": order_split.order_split_fast,
    "order-split-td3": order_split.order_split_td3,
    "torch-cells": torch_peer.torch_cells,
    "torch-paired": torch_peer.torch_paired,
    "torch-e100": torch_peer.torch_e100,
    "budget-300": budget.budget_300,
    "budget-8000": budget.budget_8000,
    "td3-levers": budget.levers_300,
    "budget-ordering": learning.budget_ordering,
    "td3-h256": budget.h256_10_seeds,
}

BLOCK = re.compile(r"(<!-- generated: ([a-z0-9-]+) -->\n)(.*?)(<!-- end -->)", re.S)


class InputError(Exception):
    pass


def load_data(root):
    """The committed documents the generators read, loaded once."""
    def doc(rel):
        path = os.path.join(root, rel)
        if not os.path.exists(path) and not os.path.exists(path + ".gz"):
            raise InputError(f"{rel}: missing (a generated block quotes it)")
        return stats.load(path)
    return {"root": root, "main": doc("results/main.json"), "altitude": doc("results/altitude.json"),
            "learning": doc("results/learning.json"), "fig3": doc("results/paper-budget/fig3.json.gz"),
            "fig2c": doc("results/paper-budget/fig2c.json.gz"),
            "order_fast": doc("results/order-split/fast.json"), "order_td3": doc("results/order-split/td3.json"),
            "torch": doc("results/td3_torch/td3_torch_e300.json"),
            "levers": {n: doc(f"results/paper-budget/levers/{n}.json.gz") for _, n in budget.LEVERS},
            "h256": {"hidden256": doc("results/paper-budget/levers/hidden256.json.gz"),
                     "s": [doc(f"results/paper-budget/levers/hidden256_s10/s{k}.json.gz") for k in range(4, 11)],
                     "td3_64": [doc(f"results/paper-budget/levers/hidden256_s10/td3_64_s{k}.json.gz") for k in range(6, 11)]},
            "torch_cpp_e100": doc("results/td3_torch/td3_cpp_e100_I10.json"),
            "torch_e100": doc("results/td3_torch/td3_torch_e100_I10.json"),
            "torch_cpp": [doc("results/td3_torch/td3_cpp_e300.json"), doc("results/td3_torch/td3_cpp_e300_I20_s10.json")]}


def render(text, data, name_of_file):
    """The text with every generated block rewritten; InputError for an unknown or open block."""
    starts = text.count("<!-- generated:")
    found = BLOCK.findall(text)
    if len(found) != starts:
        raise InputError(f"{name_of_file}: a `<!-- generated: NAME -->` has no `<!-- end -->`")

    def fill(m):
        name = m.group(2)
        if name not in GENERATORS:
            raise InputError(f"{name_of_file}: unknown generated block {name}; known: {', '.join(sorted(GENERATORS))}")
        return m.group(1) + GENERATORS[name](data).rstrip("\n") + "\n" + m.group(4)
    return BLOCK.sub(fill, text)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    mode = ap.add_mutually_exclusive_group(required=True)
    mode.add_argument("--check", action="store_true", help="fail (exit 1) when a block differs from its data")
    mode.add_argument("--write", action="store_true", help="rewrite every block from its data")
    ap.add_argument("--root", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."),
                    help="the source tree (default: this script's)")
    a = ap.parse_args(argv)
    try:
        data = load_data(a.root)
        drift = 0
        for rel in DOCUMENTS:
            path = os.path.join(a.root, rel)
            with open(path, encoding="utf-8") as f:
                old = f.read()
            new = render(old, data, rel)
            if new == old:
                continue
            if a.write:
                with open(path, "w", encoding="utf-8") as f:
                    f.write(new)
                print(f"doc_numbers: rewrote {rel}", file=sys.stderr)
            else:
                drift += 1
                sys.stdout.writelines(difflib.unified_diff(old.splitlines(True), new.splitlines(True),
                                                           f"{rel} (committed)", f"{rel} (from the data)"))
        if drift:
            print(f"doc_numbers: {drift} document(s) differ from the committed data; "
                  "run /usr/bin/python3 tools/doc_numbers.py --write (or fix the data)", file=sys.stderr)
            return 1
        return 0
    except InputError as e:
        print(f"doc_numbers: error: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
