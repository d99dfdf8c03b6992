/*
 * The plot layer's text and tick-label helpers for other Cairo drawers (the 3D figures draw
 * their labels over an OpenGL image with these): DejaVu Sans, the "_{sub}" / "^{sup}" markup
 * of plot.h, tick values with a true minus sign.
 */
#ifndef CAPSULE_PLOT_TEXT_H
#define CAPSULE_PLOT_TEXT_H

#include <stddef.h>

#include <cairo.h>

/* Select DejaVu Sans, bold or regular. */
void plot_text_font(cairo_t *cr, int bold);
/* Advance width of marked-up text at a font size, px. */
double plot_text_width(cairo_t *cr, const char *s, double size);
/* Draw marked-up text with its baseline at y, anchored at x by ax (0 left, 0.5 centre, 1 right). */
void plot_text_draw(cairo_t *cr, const char *s, double size, double x, double y, double ax);
/* A tick value formatted for ticks spaced step apart (as the plot axes do). */
void plot_tick_format(double v, double step, char *buf, size_t len);

#endif
