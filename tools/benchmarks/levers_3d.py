"""The 3D lever set of tools/bench_levers (`tools/bench_levers --3d`): the BoomerAMG settings for the 3D PPE.

The 2D study (levers.py) chose HMIS coarsening, ext+i interpolation and P_max 4 on the 2D PPE's ~20-nonzero rows.
A 3D row couples a particle to every neighbour within the kernel support (2.6 dx), several times as many, and
hypre's advice for 3D problems differs from its 2D advice (strong threshold 0.5 instead of 0.25, aggressive
coarsening on the first levels), so the 3D settings are measured on their own, on the 3D case, before a 3D
default is chosen.

Each lever is one run of cases/dam_break_3d.yaml (SPHERIC Test 2, the obstacle) at dx = 0.04 m (9 750 fluid and
33 142 wall particles) to t = 0.6 s: the collapse, the surge and its first impact on the obstacle (the front meets
it at about 0.46 s), with one OpenMP thread; about 1-2 CPU minutes per lever on this 2-core machine. The runs are
judged as the 2D levers are (levers.py, report.py): steps, PPE iterations and BoomerAMG setups, which do not depend
on the load, and the solve per step in units of the same run's product with the PPE matrix.

PETSc 3.18 passes to BoomerAMG the number of aggressive levels and paths (agg_nl, agg_num_paths) but not the
interpolation of the aggressive levels (there is no -pc_hypre_boomeramg_agg_interp_type in its `-help`): those
levels use hypre's own choice, multipass interpolation; interp_type applies to the other levels only.

The prediction of each lever was written here before the lever was first measured; DECISIONS_3D states what the
measurement showed.
"""

CASE = "cases/dam_break_3d.yaml"
SPACING = 0.04
END_TIME = 0.6
# Arguments of every run besides time.end (levers.py adds that, and the frames-off and -log_view arguments).
CASE_ARGS = ["--set", f"particle_spacing={SPACING}"]

AMG = "-ppe_pc_hypre_boomeramg_"

# name, what it changes (isph arguments), prediction written before the measurement.
LEVERS_3D = [
    ("default", [],
     "The reference: the 2D choices unchanged, right-preconditioned GMRES + BoomerAMG with HMIS coarsening, ext+i "
     "interpolation, P_max 4, strong threshold 0.25, rtol 1e-8, hierarchy reused for up to 5 steps. About 10 "
     "iterations per solve (the first 0.1 s take 10.4 at this spacing). With about three times the 2D row length, "
     "nearly every connection counts as strong at 0.25, so the hierarchy is dense and one setup costs several "
     "tens of matrix products, more than the 2D setup in the same unit."),
    ("default_again", [],
     "The same settings again: identical steps, iterations and setups (the run is deterministic), the solve per "
     "step within 3 % and the CPU time within 5 % of default. This spread is the noise every other row is read "
     "against."),
    ("threshold05", [AMG + "strong_threshold", "0.5"],
     "Strong threshold 0.5, hypre's advice for 3D: the weaker, outer neighbours of the support no longer count as "
     "strong, so the coarse levels are sparser and fewer; one setup 30-40 % cheaper, 1-2 more iterations per "
     "solve, the solve per step 10-20 % below default."),
    ("threshold06", [AMG + "strong_threshold", "0.6"],
     "Strong threshold 0.6: the same direction further; one setup cheaper again by about 10 %, about one more "
     "iteration than at 0.5; the solve per step within 5 % of threshold05 (the optimum is flat between 0.5 and "
     "0.6)."),
    ("threshold07", [AMG + "strong_threshold", "0.7"],
     "Strong threshold 0.7: past the optimum; the cheapest setup of the three thresholds, but 3 or more "
     "iterations above default; a net loss against threshold05, within 5 % of default."),
    ("aggressive", [AMG + "agg_nl", "1"],
     "One level of aggressive coarsening (agg_nl 1, one path) on top of HMIS, multipass interpolation on that "
     "level: a much smaller first coarse level, one setup about half of default, but 50-100 % more iterations "
     "(multipass is a weak interpolation). In 2D this was a wash; in 3D, where the setup weighs more, 0-10 % "
     "below default in the solve per step."),
    ("smoother_fb", [AMG + "relax_type_down", "SOR/Jacobi", AMG + "relax_type_up", "backward-SOR/Jacobi"],
     "Forward hybrid Gauss-Seidel down, backward up instead of symmetric SOR/Jacobi both ways (GMRES needs no "
     "symmetric preconditioner): half the smoothing work per V-cycle, 10-20 % more iterations; as in 2D, the "
     "solve per step 15-25 % below default, less where the setup dominates."),
    ("aggressive_fb", [AMG + "agg_nl", "1", AMG + "relax_type_down", "SOR/Jacobi", AMG + "relax_type_up",
                       "backward-SOR/Jacobi"],
     "Aggressive coarsening and the forward/backward smoother together: the two savings are in different places "
     "(setup and coarse levels, smoothing on every level), so they roughly multiply: the solve per step about "
     "0.45-0.5 x default."),
    ("aggressive_paths2", [AMG + "agg_nl", "1", AMG + "agg_num_paths", "2"],
     "Aggressive coarsening with two paths (a point counts as strongly connected only through two paths): less "
     "aggressive than one path, the setup between default and aggressive and fewer iterations than aggressive; "
     "the better of the two aggressive variants by about 5 %."),
    ("aggressive_threshold05", [AMG + "agg_nl", "1", AMG + "strong_threshold", "0.5"],
     "Aggressive coarsening and strong threshold 0.5 together, the cheapest hierarchy of the set: iterations "
     "about twice the default; no better than threshold05 alone."),
    ("pmis", [AMG + "coarsen_type", "PMIS"],
     "PMIS instead of HMIS: coarser levels, which ext+i compensates; one setup 10-20 % cheaper, 1-2 more "
     "iterations, within 5 % of default."),
    ("falgout", [AMG + "coarsen_type", "Falgout", AMG + "interp_type", "classical", AMG + "P_max", "0"],
     "hypre's old defaults (Falgout coarsening, classical interpolation, no truncation; the floor's settings): in "
     "3D the operator complexity grows strongly, one setup at least twice the default's, the fewest iterations; "
     "the solve per step 1.3-2 x default."),
    ("interp_ff1", [AMG + "interp_type", "FF1"],
     "FF1 interpolation (extended interpolation only between F-points that share a C-point, cheaper than ext+i) "
     "with HMIS: one setup about 10 % cheaper, about one more iteration, within 5 % of default."),
    ("reuse10", ["--set", "pressure_solver.reuse_preconditioner=10"],
     "Up to 10 steps per hierarchy instead of 5: the hierarchy is also rebuilt when the number of unknowns "
     "changes, and during the surge walls get wet or dry in most steps, so most hierarchies end before 5 solves "
     "anyway; within 5 % of default, with at most 10 % fewer setups."),
]

# What the measurement showed (rendered after the table): measured facts, the solve per step against default beside
# the noise of default_again. From the second measurement of the set (build 96ef3c5), with the 2D set running on
# the other core: the counts and the MatMult units stand, the CPU seconds vary by about 10 % for the same work.
DECISIONS_3D = {
    "default": "The reference of this measurement (build 96ef3c5, 2026-12-16, quiet machine, the 2D levers running "
               "on the other core): 12.02 iterations per solve, 53 setups in 147 steps. The first measurement "
               "(before the wall rows were kept from step to step) rebuilt the hierarchy at 196 of 198 steps; "
               "keeping them is the largest 3D saving. Taken into the code defaults afterwards: aggressive_fb.",
    "default_again": "The counts of default (147 steps, 12.02 iterations, 53 setups), the solve per step 1.01 x: "
                     "the noise of that column; CPU 45.5 s against 40.1 s.",
    "threshold05": "Not taken: 1.19 x default (the setup cheaper, 137 MatMults, the cycles dearer). The prediction "
                   "(10-20 % below default) was wrong.",
    "threshold06": "Not taken: 1.22 x default.",
    "threshold07": "Not taken: 1.16 x default. On its own the threshold gains nothing in 3D.",
    "aggressive": "0.62 x default, one setup 69 MatMults (a third of default's), 13.73 iterations (+14 %).",
    "smoother_fb": "0.77 x default, 12.22 iterations (+2 %); the prediction (15-25 % below) held. Taken in 2D and "
                   "3D.",
    "aggressive_fb": "Taken for 3D (solvers/pressure_solver.cpp, agg_nl 1 when the case is 3D): the lowest solve, "
                     "0.56 x default (prediction 0.45-0.5 x), 16.41 iterations (+37 %), one setup 65 MatMults.",
    "aggressive_paths2": "0.72 x default, 13.26 iterations: fewer iterations than one path but dearer cycles.",
    "aggressive_threshold05": "0.73 x default, 13.29 iterations.",
    "pmis": "Not taken: 0.88 x default (11.71 iterations), below aggressive coarsening's gain.",
    "falgout": "Not taken: 1.48 x default; the fewest iterations (11.29), the dearest setup (228 MatMults).",
    "interp_ff1": "Not taken on its own: 1.00 x default (13.77 iterations). Not measured with aggressive "
                  "coarsening.",
    "reuse10": "Not taken: 1.09 x, the same 53 setups (reorders and frames end the hierarchies first).",
}
