/*
 * The explorer's panes, each drawn inside its rect of ex->view.L every frame: the phase plot,
 * the time plot and the strip of averages (tui_plots.c), the live sweep's two plots
 * (tui_plot_sweep.c) and the capsule on its track (tui_capsule.c).
 */
#ifndef CAPSULE_TUI_PANES_H
#define CAPSULE_TUI_PANES_H

#include "tui_app.h"

/* Where a plot's canvas goes in its pane: the title row, the canvas, the x axis, its labels;
 * lw columns of y labels on the left. */
typedef struct tui_plot_box {
    int lw, col, row, cw, ch;
} tui_plot_box;
/* Lay out b in pane r with lw columns of y labels; 0 when the canvas would be smaller than
 * min_cw x min_ch cells, else 1 with c fitted to it and cleared. */
int tui_plot_begin(const tui_rect *r, int lw, int min_cw, int min_ch, tui_canvas *c,
                   tui_plot_box *b);
/* The cursor of z (when on) as a cross on the plot and its values (names xs, ys) at the end of
 * title_row, ending before column x_end. */
void tui_draw_cursor(explorer *ex, const tui_zoom *z, const tui_plot_box *b, const char *xs,
                     const char *ys, int title_row, int x_end);
/* The phase plot of the last periods (fading) with the Poincare points and the state now. */
void tui_draw_phase(explorer *ex, const tui_stats *st);
/* X(tau) or theta(tau) over the last TIME_PERS periods, amber where stuck, tau ticks. */
void tui_draw_time(explorer *ex);
/* The average progression of each stretch between changes (time pane mode 5). */
void tui_draw_strip(explorer *ex);
/* The live sweep's bifurcation diagram, in the phase plot's place. */
void tui_draw_sweep(explorer *ex);
/* The live sweep's average progression against the parameter, in the time plot's place. */
void tui_draw_sweep_progress(explorer *ex);
/* The curves' plane (P, Q) of the special points of the branch (V). */
void tui_draw_plane(explorer *ex);
/* The basins of the parameters now over (theta0, theta0'), the start marked (view 7). */
void tui_draw_basins(explorer *ex);
/* The Poincare section's points, a colour per attractor (view 6). */
void tui_draw_strobe(explorer *ex);
/* The capsule on its track with the pendulum, STICK / SLIP, the state and the forces. */
void tui_draw_capsule(explorer *ex);

#endif
