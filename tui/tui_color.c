/* tui_color.c - heat levels and the viridis ramp in xterm-256 colours.
 * Viridis is formats/palette.h's, the same stops the figures use. */
#include <math.h>

#include "palette.h"
#include "tui_color.h"

int tui_heat_level(double p, double pmax)
{
    if (!(p > 0) || !(pmax > 0))
        return 0;
    double k = ceil(p / pmax * (TUI_HEAT_N - 1));
    if (k < 1)
        return 1;
    if (k > TUI_HEAT_N - 1)
        return TUI_HEAT_N - 1;
    return (int)k;
}

void tui_heat_rgb(int level, int rgb[3])
{
    double t = level <= 1 ? 0.0 : (double)(level - 1) / (TUI_HEAT_N - 2);
    fmt_viridis_rgb(t, rgb);
}

static long dist2(const int a[3], const int b[3])
{
    long d = 0;
    for (int c = 0; c < 3; c++)
        d += (long)(a[c] - b[c]) * (a[c] - b[c]);
    return d;
}

int tui_xterm256(const int rgb[3])
{
    /* the 6x6x6 cube (16-231) and the grey ramp (232-255) of xterm */
    static const int cube[6] = {0, 95, 135, 175, 215, 255};
    int best = 16;
    long bestd = -1;
    for (int r = 0; r < 6; r++)
        for (int g = 0; g < 6; g++)
            for (int b = 0; b < 6; b++) {
                int c[3] = {cube[r], cube[g], cube[b]};
                long d = dist2(rgb, c);
                if (bestd < 0 || d < bestd) {
                    bestd = d;
                    best = 16 + 36 * r + 6 * g + b;
                }
            }
    for (int i = 0; i < 24; i++) {
        int v = 8 + 10 * i;
        int c[3] = {v, v, v};
        long d = dist2(rgb, c);
        if (d < bestd) {
            bestd = d;
            best = 232 + i;
        }
    }
    return best;
}
