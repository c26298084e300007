"""Render docs/benchmarks.md and docs/images/benchmarks/*.png from the JSON files tools/bench writes.

    /usr/bin/python3 tools/bench_report.py [WORK_DIR]     (default out/bench; `tools/bench --report` does the same)

The code is tools/benchmarks/report.py; this file is its command-line entry point.
"""
import os
import sys

# tools/ on sys.path: the benchmarks package, and the validation and report_helpers modules it uses.
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from benchmarks import report  # noqa: E402

if __name__ == "__main__":
    report.main(sys.argv)
