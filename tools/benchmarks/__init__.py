"""The cost benchmarks of isph (docs/benchmarks.md), importable: tools/bench, tools/bench_levers and
tools/bench_report.py are thin entry points to sweep.main, levers.main and report.main.

  dam_break  the scaled dam break: particle counts and spacing for a target size
  measure    running a process and measuring it (wall and CPU time, peak RSS, the machine's other load);
             PETSc -log_view and -ksp_view_mat output
  machine    the machine and the build a measurement ran on; JSON output
  sweep      tools/bench: the size sweep, the thread comparison and the classic dam break
  levers     tools/bench_levers: the speed levers one at a time
  report     docs/benchmarks.md and its plots from the JSON files

The modules read isph's output directories through tools/validation/isph_io.py and write Markdown with
tools/report_helpers.py: the entry points put tools/ on sys.path.
"""
import os

# The repository root (tools/benchmarks/ is two levels below it).
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

# isph's stages in step order, the keys of summary.json stage_seconds.
STAGES = ["neighbours", "free_surface", "predict", "assemble", "solve", "correct", "advance"]
