"""The cost benchmarks of isph (docs/benchmarks.md), importable: tools/bench, tools/bench_levers and
tools/bench_report.py are thin entry points to sweep.main, levers.main and report.main.

  dam_break  the dam-break cases: the scaled 2D one (particle counts and spacing for a target size), the 3D one,
             and their fixed time step
  measure    running a process and measuring it (wall and CPU time, peak RSS, the machine's other load);
             PETSc -log_view and -ksp_view_mat output
  machine    the machine and the build a measurement ran on; JSON output
  sweep      tools/bench: the size sweep (2D sizes and the 3D part), the thread comparison and the classic dam
             break
  parallel   tools/bench --parallel: the MPI runs
  levers     tools/bench_levers: the speed levers one at a time
  levers_3d  tools/bench_levers --3d: the 3D lever set (the BoomerAMG settings for the 3D PPE)
  report     docs/benchmarks.md and its plots from the JSON files

The modules read isph's output directories through tools/validation/isph_io.py and write Markdown with
tools/report_helpers.py: the entry points put tools/ on sys.path.
"""
import os

# The repository root (tools/benchmarks/ is two levels below it).
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

# isph's stages in the order summary.json stage_seconds lists them (output aside). `shift` is 0 with shifting off;
# records of runs from before it existed lack it.
STAGES = ["neighbours", "free_surface", "predict", "assemble", "solve", "correct", "advance", "shift"]
