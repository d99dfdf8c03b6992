/*
 * One colour per attractor, the same in every view of the explorer (the sweep, the branches'
 * neighbours, the basins, the Poincare section) and in its figures: chosen from the attractor's
 * kind (attractor.h: "P1+", "P1-", "P2s", ...) alone, so a kind keeps its colour wherever it
 * shows. The Okabe-Ito palette (LOOK.md); no terminal.
 */
#ifndef CAPSULE_TUI_COLOUR_H
#define CAPSULE_TUI_COLOUR_H

enum tui_colour {
    TC_BLUE = 0,  /* period 1 forward */
    TC_VERMILION, /* period 1 backward */
    TC_GREEN,     /* period 1 without drift (self-symmetric or not) */
    TC_SKY,       /* a longer period forward */
    TC_ORANGE,    /* a longer period backward */
    TC_PURPLE,    /* a longer period without drift */
    TC_GREY,      /* no period, chaos, not known */
    TC_BLACK,     /* the run stopped (lift-off, divergence) */
    TC_COUNT
};

/* The colour of an attractor's kind ("" or NULL: no period). */
int tui_attractor_colour(const char *id);
/* 0xRRGGBB of colour k, for the figures. */
unsigned tui_colour_rgb(int k);
/* Its name ("blue"), for the legends of a screen without colours. */
const char *tui_colour_name(int k);

#endif
