/* seat.c - names of the nine segments (docs/model.md §1 numbering). */
#include "seat.h"

const char *seat_seg_name(int seg)
{
    static const char *const names[SEAT_N_SEG] = {
        "feet",       "calf",       "thigh",    "pelvis", "lumbar",
        "thoracic-2", "thoracic-1", "cervical", "head",
    };
    if (seg < 1 || seg > SEAT_N_SEG)
        return NULL;
    return names[seg - 1];
}
