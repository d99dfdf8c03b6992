/*
 * The figures of capsule report: for each, the file, the paper's figure it stands for, the
 * options of `capsule figure` that make it as values (the report makes it from exactly these,
 * and report.md shows them as the command line, fig_spec_command), the parameters in words, and
 * how it differs from the paper's figure and why.
 * The numbers behind the differences are not repeated here: the sections of report.md compute
 * them in the same run, and the notes point to them.
 */
#include "report.h"

const report_figure report_figures[] = {
    {"fig02-time.png",
     "Fig. 2a, c",
     {.kind = "time", .preset = "table1-ps1", .run = 1, .transient = 20, .periods = 10},
     "Table 1 PS1: lambda = 3.6 (as printed; M = lambda m = 0.4968 kg), rho 0.9, nu 0.8, h 1, "
     "omega 1.7, mu 0.01, (theta, theta', X, X')(0) = (pi/3, 0, 0, 0)",
     "Time histories of theta and X over 30 forcing periods, the first 20 (transient) dashed. "
     "The title's average is the steady state over periods 101-200, as in every figure of "
     "this report. The paper puts these in one four-panel figure with the phase planes; here "
     "they are two files. This parameter set does not stick in the steady state, so there are "
     "no stick bands."},
    {"fig02-phase.png",
     "Fig. 2b, d",
     {.kind = "phase", .preset = "table1-ps1", .run = 1, .transient = 100, .periods = 10},
     "Table 1 PS1 (as above)",
     "theta-theta' with the transient in grey and the steady orbit in blue, Poincare points "
     "(tau = nT) in vermilion. The X-X' panel shows only the 10 recorded steady periods: with "
     "the 100 transient periods it is a solid block, because X drifts forward."},
    {"fig03-bifurcation-rho.png",
     "Fig. 3",
     {.kind = "bifurcation",
      .preset = "table2-ps1",
      .param = "rho",
      .from = 0.05,
      .to = 1.5,
      .steps = 146,
      .follow = 1},
     "Table 2 PS1, rho swept 0.05..1.5 in 146 values, each run's transient until its Poincare "
     "map has converged, then 100 periods: (a, c) a fresh start "
     "(pi/3, 0, 0, 0) at each value as the paper does, (b, d) following the attractor up and "
     "down",
     "Exact stick-slip events and an adaptive integrator instead of the paper's Euler-Cromer "
     "with Sign(). A line joins only values on one motion (the same period, never a motion "
     "and its mirror image); the one branch below the pitchfork is named by its direction of "
     "travel, backward and forward, and P1s (its own mirror image, no progression) beyond. "
     "Panels (a, b) draw the swing's range, theta_min and theta_max, beside the Poincare "
     "points: the Poincare theta is one instant of the swing, not its amplitude. The extrema and "
     "zeros of the progression sit at other "
     "rho than the paper's (section \"The elasticity sweep\"), and for rho > 1 the steady "
     "drift is zero (section \"Progression for rho > 1\"). Open circles: no period found, "
     "at the pitchfork near rho = 1 where the orbit's multiplier is near 1 and the transient "
     "slow. The sweeps up and down coincide: no hysteresis."},
    {"fig03-continuation-rho.png",
     "Fig. 3 (continuation)",
     {.kind = "continuation",
      .preset = "table2-ps1",
      .param = "rho",
      .from = 0.05,
      .to = 1.5,
      .steps = 146,
      .mirror = 1},
     "Table 2 PS1, rho from 0.05 to 1.5: the orbit of the run at rho = 0.05 followed by "
     "pseudo-arclength continuation (capsule continue), its mirror image, and the branches "
     "born on the way, over the sweeps that follow the attractor up and down (dots)",
     "The paper's Fig. 3 is a brute-force sweep; this is the branch behind it, stable or not, "
     "with its special points: the optima of the progression (black dots; the one near 0.44 "
     "a corner where a stuck interval appears), the changes of the event sequence near "
     "0.44-0.46 and 0.73-0.77 that make the steep climb to the maximum, and the "
     "symmetry-breaking pitchfork near rho = 1.006 beyond which only the symmetric orbit "
     "(zero drift) is left; below it that orbit exists but is unstable (dashed). Nothing "
     "happens at rho = 0.25 (the paper's grazing). The mirror image (purple) goes backward at "
     "the same speed. The located values are in the section \"The elasticity sweep\"."},
    {"fig04-phase-rho.png",
     "Fig. 4",
     {.kind = "phase",
      .preset = "table2-ps1",
      .param = "rho",
      .values = {0.9, 2.5, 5},
      .nvalues = 3,
      .run = 1,
      .transient = 100,
      .periods = 10},
     "Table 2 PS1 at rho = 0.9, 2.5, 5.0",
     "One row per rho: phase plane with the transient and the Poincare point, and theta over "
     "the last 10 periods with the Poincare samples. For rho = 2.5 and 5 the steady orbit is "
     "symmetric about theta = 0 (its own mirror image), for 0.9 it lies in one well."},
    {"fig05-phase3d-rho.png",
     "Fig. 5",
     {.kind = "phase3d",
      .preset = "table2-ps1",
      .param = "rho",
      .values = {0.7, 1},
      .nvalues = 2,
      .run = 1,
      .transient = 30,
      .periods = 20},
     "Table 2 PS1 at rho = 0.7 and 1.0, 30 + 20 periods from the initial state",
     "Time-contained phase diagram: X' against X and tau as a lit tube rendered off-screen "
     "with OSMesa, the first 30 periods (transient) lighter. X is drawn less its steady "
     "drift (X - v tau, v from the title's average), so the box holds the motion instead of a "
     "band along its diagonal; --raw-x draws X itself. The paper reads rho = 0.7 as a motion "
     "without net progress; here it crawls forward (title; section \"The elasticity "
     "sweep\"). At rho = 1.0, just below the pitchfork, the asymmetric orbit still travels. "
     "The paper does not give its run length or view; change the view with --azimuth and "
     "--elevation."},
    {"fig06-displacement-rho.png",
     "Fig. 6",
     {.kind = "displacement",
      .preset = "table2-ps1",
      .param = "rho",
      .values = {0.9, 1.5, 5},
      .nvalues = 3,
      .run = 1,
      .transient = 0,
      .periods = 40},
     "Table 2 PS1 at rho = 0.9, 1.5, 5.0, 40 periods from the initial state",
     "X in units of l (1 l = 30 cm) against tau. The legend gives each steady average over "
     "periods 101-200, not the average over the 40 periods drawn, which includes the "
     "transient. For rho > 1 the steady drift is zero: the paper's Fig. 6 shows the capsule "
     "travelling there, which in the exact model is only the transient, and with the paper's "
     "Sign() a creep (section \"Progression for rho > 1\")."},
    {"fig07-displacement-rho-low.png",
     "Fig. 7",
     {.kind = "displacement",
      .preset = "table2-ps1",
      .param = "rho",
      .values = {0.5, 0.7},
      .nvalues = 2,
      .run = 1,
      .transient = 0,
      .periods = 40},
     "Table 2 PS1 at rho = 0.5, 0.7",
     "As Fig. 6, for the low stiffnesses. The paper reports oscillation without net progress "
     "for both; here rho = 0.5 is near a zero of the progression (slowly backward) and "
     "rho = 0.7 crawls forward (legend; section \"The elasticity sweep\")."},
    {"fig08-bifurcation-nu.png",
     "Fig. 8",
     {.kind = "bifurcation",
      .preset = "table2-ps2",
      .param = "nu",
      .from = 0.01,
      .to = 5.1,
      .steps = 103,
      .spacing = 1,
      .follow = 1},
     "Table 2 PS2, nu swept 0.01..5.1 in 103 values evenly spaced in log, each run's transient "
     "until its Poincare "
     "map has converged, then 100 periods: (a, c) fresh start "
     "at each value, (b, d) following the attractor up and down; nu on a log axis",
     "From the paper's start, light damping (nu below about 0.27) lands on the mirror image "
     "of the forward attractor (P1-, backward at the same speed; the basins of "
     "fig-basins-nu01.png) and, below about 0.05, value by value on the forward motion, its "
     "mirror image or a self-symmetric one; the sweep that follows the attractor (b, d) stays "
     "forward throughout, as the paper's Fig. 8 does. Panels (a, b) draw the swing's range "
     "theta_min, theta_max beside the Poincare points: the swing narrows with nu while the "
     "Poincare theta rises (section \"The angular displacement\")."},
    {"fig08-continuation-nu.png",
     "Fig. 8 (continuation)",
     {.kind = "continuation",
      .preset = "table2-ps2",
      .param = "nu",
      .from = 5.1,
      .to = 0.01,
      .steps = 103,
      .mirror = 1},
     "Table 2 PS2, nu from 5.1 down to 0.01: the orbit of the run at nu = 5.1 followed by "
     "continuation, and its mirror image, over the sweeps that follow the attractor up and "
     "down in 103 values; nu on a log axis",
     "One branch, stable and period-1 over the whole range with no bifurcation and no change "
     "of its event sequence (slip+, slip-), as the paper says; its mirror image (purple) is "
     "stable too and goes backward at the same speed: the two coexist at every nu, and which "
     "one a run reaches depends on its start, not on nu. The optimum (black dot) is a smooth, "
     "flat maximum a little above the paper's 1.3 (section \"The viscosity sweep\")."},
    {"fig-basins-nu13.png",
     "(no paper figure: the symmetry)",
     {.kind = "basins",
      .preset = "table2-ps2",
      .set = {"nu=1.3"},
      .x = {"theta0", -3.14159265, 3.14159265, 61},
      .y = {"dtheta0", -3, 3, 61}},
     "Table 2 PS2 at nu = 1.3 (the paper's optimum), 61 x 61 starts (theta0, theta'0) over "
     "[-pi, pi] x [-3, 3], 100 + 50 periods each",
     "The attractor each start reaches: the forward motion (blue) and its mirror image "
     "(vermilion, hatched) share the plane almost equally, the rest lifts off (N <= 0, "
     "outside the model). The ringed dot is the paper's start (pi/3, 0): at this nu it lies "
     "in the forward basin. The paper's sweeps see one start only; both motions exist at "
     "every parameter of its Fig. 8 (section \"The symmetry\")."},
    {"fig-basins-nu01.png",
     "(no paper figure: the symmetry)",
     {.kind = "basins",
      .preset = "table2-ps2",
      .set = {"nu=0.1"},
      .x = {"theta0", -3.14159265, 3.14159265, 61},
      .y = {"dtheta0", -3, 3, 61}},
     "Table 2 PS2 at nu = 0.1, as above",
     "With light damping the basins interleave finely, a self-symmetric period-3 motion "
     "(yellow, no progression) joins the mirror pair, and most starts lift off. The paper's "
     "start lies in the mirror's (backward) basin: why the fresh-start sweep of Fig. 8 goes "
     "backward for nu below about 0.27. The grid's cells are 0.1 rad wide, so the finest "
     "interleaving is not resolved; the shares depend on the grid by a few per cent."},
    {"fig09-phase-nu.png",
     "Fig. 9",
     {.kind = "phase",
      .preset = "table2-ps2",
      .param = "nu",
      .values = {0.6, 1.5, 2, 3.5},
      .nvalues = 4,
      .run = 1,
      .transient = 100,
      .periods = 10},
     "Table 2 PS2 at nu = 0.6, 1.5, 2.0, 3.5",
     "As Fig. 4, one row per nu."},
    {"fig10-phase3d-nu.png",
     "Fig. 10",
     {.kind = "phase3d",
      .preset = "table2-ps2",
      .param = "nu",
      .values = {0.6, 3},
      .nvalues = 2,
      .run = 1,
      .transient = 30,
      .periods = 20},
     "Table 2 PS2 at nu = 0.6 and 3.0, 30 + 20 periods from the initial state",
     "As Fig. 5, for the damping. The titles' averages are steady (periods 101-200) and agree "
     "with Fig. 11's legend for the same nu."},
    {"fig11-displacement-nu.png",
     "Fig. 11",
     {.kind = "displacement",
      .preset = "table2-ps2",
      .param = "nu",
      .values = {0.6, 3.5, 5},
      .nvalues = 3,
      .run = 1,
      .transient = 0,
      .periods = 40},
     "Table 2 PS2 at nu = 0.6, 3.5, 5.0",
     "As Fig. 6, for the damping: the progression falls with nu beyond the optimum, as the "
     "paper says."},
    {"fig12-well.png",
     "Fig. 12",
     {.kind = "well", .values = {1.5, 1, 0.5}, .nvalues = 3},
     "rho = 1.5 (k > mgl), 1 (k = mgl), 0.5 (k < mgl)",
     "The paper gives no rho values; 1.5, 1, 0.5 are chosen. Exact U (thick) and its Taylor "
     "form Eq. 27 (thin); equilibria are the roots of sin theta = rho theta (dots) and the "
     "Eq. 32 approximation (open diamonds). Colours and dashes follow the paper's (red solid, "
     "blue dashed, green dotted), in the Okabe-Ito palette. capsule figure well --set rho=0.8 "
     "draws one rho with the range fitted to its wells."},
    {"fig13-portrait.png",
     "Fig. 13",
     {.kind = "portrait", .values = {1.5, 0.5, 1}, .nvalues = 3},
     "rho = 1.5, 0.5, 1 (paper's order a: rho > 1, b: rho < 1, c: rho = 1)",
     "Level curves of the unforced, undamped stuck pendulum (exact, not the cubic "
     "approximation), with the separatrix for rho < 1. The paper's portraits are numerical "
     "trajectories whose parameters it does not give."},
    {"fig14-stickslip.png",
     "Fig. 14",
     {.kind = "stickslip", .preset = "table2-ps3"},
     "Table 2 PS3: m 0.05 kg (lambda 10), rho 1.2, nu 0.6, mu 0.01; h = 0.5 and omega = 0.314 "
     "assumed (illegible in the paper), the first 10 cycles from the initial state",
     "omega = 0.314 follows from the paper's own 4.2 cm per cycle at 1.2 cm/s (a 3.5 s cycle); "
     "h = 0.5 gives a clear stick-slip motion (see presets/table2-ps3.ini). Only the first "
     "cycle moves the capsule (panel a: a transient from rest); after it the capsule "
     "shuttles between two stuck positions and the steady drift is zero (title of b): with "
     "rho = 1.2 and symmetric friction the symmetry allows no net progression in the steady "
     "state, and the search over (h, omega) finds none (section \"Table 2 PS3\"). Stick "
     "intervals are shaded; the Eq. 36 margin is shown under each panel: it is "
     "mostly negative while the capsule is stuck, because the paper's criterion is not the "
     "model's stick test (section \"Table 2 PS3\")."},
    {"fig14-anisotropic.png",
     "Fig. 14 (anisotropic friction)",
     {.kind = "bifurcation",
      .preset = "table2-ps3",
      .param = "mu_m",
      .from = 0.0025,
      .to = 0.04,
      .steps = 61,
      .spacing = 1,
      .run = 1,
      .transient = 100,
      .periods = 100,
      .xscale = FIG_XSCALE_LOG},
     "Table 2 PS3 as in Fig. 14, mu+ = 0.01, mu- swept 0.0025..0.04 (mu-/mu+ 0.25..4) in 61 "
     "values evenly in log, a fresh start at each value, 100 + 100 periods",
     "Not in the paper, which assumes mu+ = mu- (its Sect. 2.2): what anisotropic friction "
     "does. At mu- = mu+ the motion is its own mirror image and stands (P1s); on either side "
     "it travels the way the friction is weaker (forward for mu- > mu+), and from mu- of about "
     "2 mu+ on it never slides backward and the speed stops growing. Steady values per "
     "mu-/mu+ in the section \"Table 2 PS3\"."},
    {"fig14-stickslip-anisotropic.png",
     "Fig. 14 (mu- = 3 mu+)",
     {.kind = "stickslip", .preset = "table2-ps3", .set = {"mu_m=0.03", "h=0.74"}},
     "Table 2 PS3 with mu- = 3 mu+ = 0.03 and h = 0.74 (omega 0.314 as assumed), the first 10 "
     "cycles from the initial state",
     "The paper's Fig. 14 numbers in the steady state: an always-forward stick-slip motion "
     "(a forward slip and a stuck rest each cycle) of about 4.2 cm per 3.5 s cycle, 1.2 cm/s. "
     "h = 0.74 is the value the section \"Table 2 PS3\" finds for 4.2 cm per cycle at this "
     "mu-/mu+, rounded: a fit of the two free values to the paper's one number, shown for "
     "what Fig. 14 needs, not as the paper's parameters."},
    {"response-omega.png",
     "(no paper figure)",
     {.kind = "response",
      .preset = "table1-ps1",
      .param = "omega",
      .from = 0.2,
      .to = 3,
      .steps = 60,
      .direction = SWEEP_BOTH,
      .ic_follow = 1,
      .run = 1,
      .transient = 100,
      .periods = 50},
     "Table 1 PS1, omega swept 0.2..3 up and down, following the attractor",
     "Harmonic balance of the cubic stuck-pendulum equation (docs/MODEL.md 4) against the full "
     "model's simulated amplitude (theta_max - theta_min)/2. rho = 0.9 < 1, so theta = 0 is "
     "unstable and the motion above omega = 1.1 stays in one well: the balance is taken about "
     "the well there (theta = c + A cos, c^2 = 6(1 - rho) - 3A^2/2), and about theta = 0 for "
     "the larger motions across both wells, where the two branches join."},
    {"fig-plane-rho-nu.png",
     "(no paper figure: the plane of Figs. 3 and 8)",
     {.kind = "curves",
      .preset = "table2-ps1",
      .x = {"rho", 0.05, 1.5, 25},
      .y = {"nu", 0.01, 5.1, 25},
      .y_log = 1,
      .curve = "zero"},
     "Table 2 PS1 with rho (0.05..1.5, 25 values) and nu (0.01..5.1, 25 values evenly in log) "
     "both varied, a run from the paper's start at each cell; the zero curve by two-parameter "
     "continuation from the branch in rho at nu = 0.8",
     "(a) What each cell's run does: forward, backward (hatched where it sticks part of the "
     "period), no drift (a self-symmetric orbit), chaotic, lift-off; the curve on which the "
     "progression of the branch through Fig. 3's first zero is zero, followed in (rho, nu). "
     "(b) The largest Lyapunov exponent of each cell (section \"Mainly periodic?\"). The "
     "dashed line is Fig. 3's sweep (nu = 0.8), the dotted one Fig. 8's (rho = 0.9). `capsule "
     "figure curves` without --curve draws every curve of the branch's special points (folds, "
     "period doublings, the pitchfork, the onsets of sticking, the zeros), about 30 s more."},
    {"surface-rho-nu.png",
     "(no paper figure)",
     {.kind = "surface",
      .preset = "table2-ps1",
      .x = {"rho", 0.3, 1.5, 31},
      .y = {"nu", 0.2, 3, 31}},
     "Table 2 PS1 with rho and nu both varied, a fresh start at each of 31 x 31 points",
     "The average progression per period (l) over the plane of Figs. 3 and 8 as a shaded "
     "surface (OSMesa), on a diverging blue-white-red map centred on zero (progression is "
     "signed); the grid runs on all cores (core/map.c). The surface joins two neighbouring "
     "points only when they are on one motion (the same period, not a motion and its mirror "
     "image): the gaps are where the fresh start jumps between a motion and its mirror image "
     "(low nu, below rho = 1) or finds no period (near the pitchfork), and the plateau "
     "beyond rho = 1 is the symmetric motion's zero drift."},
    {"pareto-rho-nu.png",
     "(no paper figure: the optimal viscoelastic parameters)",
     {.kind = "pareto",
      .preset = "table2-ps2",
      .set = {"nu=1.3"},
      .x = {"rho", 0.05, 1.5, 21},
      .y = {"nu", 0.01, 5.1, 21}},
     "Table 2 PS2's other values with rho and nu both varied over the ranges of Figs. 3 and 8, "
     "21 x 21 points from the initial state, the fastest and cheapest designs refined",
     "Every stable periodic forward motion of the map (a design: no lift-off, every |mu| < 1, "
     "docs/MODEL.md 5.9) by its average speed and cost of transport, coloured by attractor, "
     "hollow where the rod swings below the horizontal (a real capsule's body would stop it). "
     "The Pareto front (black) runs from the cheapest design, at the least damping, to the "
     "fastest, whose rod swings past the horizontal; the front of the motions a capsule could "
     "make (green, dashed) ends at the fastest of those. The cross is the paper's rho = 0.9, "
     "nu = 1.3, just below that end (section \"Optimal viscoelastic parameters\")."},
    {"mechanism.png",
     "(no paper figure)",
     {.kind = "mechanism", .preset = "table1-ps1", .run = 1, .transient = 100, .periods = 1},
     "Table 1 PS1, the state after 101 periods",
     "The capsule body (green while slipping, amber while stuck), the pivot with its torsion "
     "spring, rod and ball, and the ground with a scale in units of l. --frames N writes N "
     "images over the last period for a video."},
};

const size_t report_nfigures = sizeof report_figures / sizeof report_figures[0];
