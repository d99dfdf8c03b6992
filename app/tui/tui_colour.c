/*
 * Attractor colours (tui_colour.h): the kind "P<period><direction>" is read back from its id
 * (a catalogue's "#2" suffix is ignored: both members of a kind share its colour).
 */
#include "tui_colour.h"

#include <stdlib.h>
#include <string.h>

int tui_attractor_colour(const char *id)
{
    if (!id || id[0] != 'P')
        return TC_GREY;
    char *end;
    long per = strtol(id + 1, &end, 10);
    if (per < 1 || end == id + 1)
        return TC_GREY;
    int one = per == 1;
    switch (*end) {
    case '+':
        return one ? TC_BLUE : TC_SKY;
    case '-':
        return one ? TC_VERMILION : TC_ORANGE;
    default:
        return one ? TC_GREEN : TC_PURPLE;
    }
}

unsigned tui_colour_rgb(int k)
{
    static const unsigned rgb[TC_COUNT] = {0x0072B2, 0xD55E00, 0x009E73, 0x56B4E9,
                                           0xE69F00, 0xCC79A7, 0x999999, 0x000000};
    return k >= 0 && k < TC_COUNT ? rgb[k] : rgb[TC_GREY];
}

const char *tui_colour_name(int k)
{
    static const char *const names[TC_COUNT] = {"blue",   "vermilion", "green", "sky blue",
                                                "orange", "purple",    "grey",  "black"};
    return k >= 0 && k < TC_COUNT ? names[k] : names[TC_GREY];
}
