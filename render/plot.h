/*
 * A small retained-mode plotting layer on Cairo for the program's figures (house style in
 * LOOK.md): a figure holds a grid of panels; each panel collects line and scatter series,
 * marked points, shaded vertical intervals, reference lines and text, then plot_save lays
 * everything out (nice ticks, linear or log axes, closed axis box, grid, legend, panel letters)
 * and writes PNG, SVG or PDF depending on the file name, through a temporary name and a rename.
 *
 * Two kinds of figure. A print figure (plot_new_print) has a size in points (1/72 in) and a
 * resolution: the PDF and SVG page is that size, the PNG has size x dpi/72 pixels and says so
 * in its pHYs chunk, text is set at fixed sizes (tick labels 8 pt, titles 9 pt) and style sizes
 * (line widths, marker diameters) are half-points, no line thinner than 0.5 pt. A screen figure
 * (plot_new) is width x height pixels (points for SVG and PDF), 96 dpi in its pHYs, and its
 * sizes are pixels at 1200 x 900 that scale with the figure.
 *
 * Text is DejaVu Sans through Cairo's toy text API. Labels take a tiny markup: "_{...}" is a
 * subscript and "^{...}" a superscript, e.g. "τ = ω_{n} t". Non-finite values in a line's data
 * break the line. SVG output keeps no <text>: Cairo's SVG surface writes every glyph as an
 * outline (<symbol> + <use>, each glyph once), so the text looks the same everywhere but is not
 * text; the PDF keeps real text (embedded subset fonts with their Unicode mapping). Dense
 * scatter series are drawn as a few merged paths (points closer than a quarter of a marker
 * merged, overlaps kept as opacity), so a 51,000-point diagram is not 51,000 SVG elements.
 */
#ifndef CAPSULE_PLOT_H
#define CAPSULE_PLOT_H

#include <stddef.h>

enum plot_status {
    PLOT_OK = 0,
    PLOT_EINVAL,  /* bad argument (size, panel count, NULL data) */
    PLOT_ENOMEM,  /* allocation failed */
    PLOT_EFORMAT, /* the file name's extension is not .png, .svg or .pdf */
    PLOT_EIO,     /* the file could not be written or renamed */
    PLOT_ECAIRO   /* Cairo reported an error */
};

enum plot_format { PLOT_PNG = 0, PLOT_SVG = 1, PLOT_PDF = 2 };

/* Okabe-Ito palette (LOOK.md), as 0xRRGGBB. */
#define PLOT_BLUE      0x0072B2u
#define PLOT_VERMILION 0xD55E00u
#define PLOT_GREEN     0x009E73u
#define PLOT_PURPLE    0xCC79A7u
#define PLOT_ORANGE    0xE69F00u
#define PLOT_SKY       0x56B4E9u
#define PLOT_BLACK     0x000000u
#define PLOT_GREY      0x999999u
#define PLOT_AMBER     0xF5D98Bu /* stick bands */

enum plot_dash { PLOT_SOLID = 0, PLOT_DASHED, PLOT_DOTTED, PLOT_DASHDOT };
enum plot_marker {
    PLOT_MARK_NONE = 0,
    PLOT_MARK_CIRCLE,
    PLOT_MARK_SQUARE,
    PLOT_MARK_TRIANGLE,
    PLOT_MARK_DIAMOND,
    PLOT_MARK_CROSS,
    PLOT_MARK_TRIANGLE_DOWN,
    PLOT_MARK_PLUS
};
enum plot_legend_pos {
    PLOT_LEGEND_AUTO = 0, /* "best": of nine places in the box the one that hides least data;
                           * when every place hides some, room is made above the data (or, with
                           * a fixed y range, the legend goes right of the box) */
    PLOT_LEGEND_NONE,
    PLOT_LEGEND_TL,
    PLOT_LEGEND_TR,
    PLOT_LEGEND_BL,
    PLOT_LEGEND_BR,
    PLOT_LEGEND_OUTSIDE, /* to the right of the box */
    PLOT_LEGEND_BELOW    /* the figure's legend: in rows under all the panels, above the
                          * caption (one panel of a figure) */
};

/* Line patterns over the filled cells of plot_tiles: a second cue where colours must be told
 * apart in greyscale. */
enum plot_hatch {
    PLOT_HATCH_NONE = 0,
    PLOT_HATCH_DIAG,  /* lines rising to the right */
    PLOT_HATCH_BACK,  /* lines falling to the right */
    PLOT_HATCH_CROSS, /* both */
    PLOT_HATCH_HORIZ  /* horizontal lines */
};

typedef struct plot_style {
    unsigned color; /* 0xRRGGBB */
    double alpha;   /* 0..1 */
    double width;   /* line width, px */
    int dash;       /* enum plot_dash */
    int marker;     /* enum plot_marker */
    double size;    /* marker diameter, px */
    int open;       /* hollow markers */
} plot_style;

/* Series style i of the house palette: colour i, and dash and marker i as the second cue. */
plot_style plot_style_series(int i);
/* A solid line of a colour and width. */
plot_style plot_style_line(unsigned color, double width);
/* Filled markers of a colour, size and opacity. */
plot_style plot_style_points(unsigned color, double size, double alpha);

typedef struct plot_figure plot_figure;
typedef struct plot_panel plot_panel;

/* Points per centimetre: a figure 8.5 cm wide is plot_new_print(8.5 * PLOT_PT_PER_CM, ...). */
#define PLOT_PT_PER_CM (72.0 / 2.54)

/* A screen figure of width x height px with rows x cols panels (1..16 in all); NULL on bad
 * size. */
plot_figure *plot_new(int width, int height, int rows, int cols);
/* A print figure of width x height pt (36..2000 each) for dpi 72..2400, with rows x cols
 * panels; NULL on a bad size. */
plot_figure *plot_new_print(double width_pt, double height_pt, double dpi, int rows, int cols);
void plot_free(plot_figure *f);
/* Panel i (row-major), NULL when out of range. */
plot_panel *plot_get_panel(plot_figure *f, int i);
/* A caption line under the panels (parameters that made the figure). */
void plot_caption(plot_figure *f, const char *text);
/* Show panel letters (a), (b)... (default: on when there is more than one panel). */
void plot_letters(plot_figure *f, int on);

/* Axis titles and a title above the box. */
void plot_labels(plot_panel *p, const char *xlabel, const char *ylabel);
void plot_title(plot_panel *p, const char *title);
/* Fix an axis range (otherwise: the data's range with a small margin). */
void plot_xlim(plot_panel *p, double lo, double hi);
void plot_ylim(plot_panel *p, double lo, double hi);
void plot_legend(plot_panel *p, int pos);
/* Logarithmic x or y axis (on != 0): decades labelled, values <= 0 left out. */
void plot_xlog(plot_panel *p, int on);
void plot_ylog(plot_panel *p, int on);

/* Series; label NULL keeps them out of the legend. Data are copied. Return a plot_status. */
int plot_line(plot_panel *p, const double *x, const double *y, size_t n, const plot_style *s,
              const char *label);
int plot_points(plot_panel *p, const double *x, const double *y, size_t n, const plot_style *s,
                const char *label);
/*
 * Cells of a regular grid: a w x h rectangle (data units; on a log axis the cell's step in ln,
 * for a grid evenly spaced in log) centred at each (x[i], y[i]), filled
 * with the style's colour (alpha ignored: opaque, no seams between cells of one series) and, with
 * hatch (enum plot_hatch), lined over in the style's width (dark lines, or light ones on a dark
 * fill). Drawn behind everything else; the legend shows a swatch. Data are copied.
 */
int plot_tiles(plot_panel *p, const double *x, const double *y, size_t n, double w, double h,
               const plot_style *s, int hatch, const char *label);
/* A shaded vertical interval [x0, x1] behind the series (one legend entry per label). */
int plot_band(plot_panel *p, double x0, double x1, unsigned color, double alpha, const char *label);
/* Horizontal / vertical reference lines. */
int plot_hline(plot_panel *p, double y, const plot_style *s, const char *label);
int plot_vline(plot_panel *p, double x, const plot_style *s, const char *label);
/* Text at data coordinates (x, y), offset (dx, dy) px, anchored by its left baseline. */
int plot_text(plot_panel *p, double x, double y, double dx, double dy, const char *text);

/* Output format of a file name by its extension, or -1. */
int plot_format_of(const char *path);
/*
 * Lay out and write the figure to path (format by extension) atomically. On failure returns a
 * plot_status, writes one sentence into err (errlen bytes) and leaves no file behind.
 */
int plot_save(plot_figure *f, const char *path, char *err, size_t errlen);
/* Size of the PNG plot_save writes, px. */
void plot_png_size(const plot_figure *f, int *w, int *h);
/*
 * After laying the figure out as plot_save would: how much data panel i's legend covers
 * (line vertices and crossing segments, points, reference lines; 0: none), -1 when the panel
 * shows no legend. For tests and checks.
 */
long plot_legend_covered(plot_figure *f, int i);
/*
 * Nice major ticks for [lo, hi]: a step of 1, 2 or 5 x 10^k giving 4..max_ticks ticks inside
 * the range where possible. Writes up to cap ticks into t; returns the count and the step.
 */
int plot_nice_ticks(double lo, double hi, int max_ticks, double *t, int cap, double *step);

#endif
