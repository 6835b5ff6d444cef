/* fuzz_show.c - libFuzzer target for the text maps of seat-frames --ascii
 * and seat-compare --show (stages/compare/compare_show.c): the input's
 * bytes become a grid of cell values (any double: huge, negative, inf, nan)
 * with a simulated map beside it; the rendering must not crash and must end
 * in a NUL within the buffer. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "compare.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 2)
        return 0;
    size_t nu = data[0] % 16 + 1, nv = data[1] % 16 + 1;
    data += 2;
    size -= 2;
    struct cmp_frame f;
    cmp_frame_init(&f);
    double *sim = malloc(nu * nv * sizeof *sim);
    if (sim == NULL)
        return 0;
    struct err e = ERR_INIT;
    for (size_t k = 0; k < nu * nv; k++) {
        double x = 0;
        if ((k + 1) * sizeof x <= size)
            memcpy(&x, data + k * sizeof x, sizeof x);
        struct cmp_cell c = {0.01 * (double)(k % nu), 0.01 * (double)(k % nu + 1),
                             0.01 * (double)(k / nu), 0.01 * (double)(k / nu + 1),
                             (int)(k % nu), (int)(k / nu), x};
        if (cmp_frame_add(&f, &c, &e) != 0)
            break;
        sim[k] = -x;
    }
    f.nu = nu;
    f.nv = nv;
    f.su_m = f.sv_m = 0.01;
    struct cmp_roi roi = {0.005, 0.2, 0.0, 0.3};
    char buf[16384];
    cmp_show(&f, sim, &roi, 0, 0, "Pa", buf, sizeof buf);
    if (memchr(buf, '\0', sizeof buf) == NULL)
        abort();
    cmp_show(&f, NULL, NULL, 0, 0, "raw", buf, sizeof buf);
    free(sim);
    cmp_frame_free(&f);
    return 0;
}
