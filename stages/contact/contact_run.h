/* contact_run.h - the contact stage as a driver stage (driver.h): each
 * case's `segment` and `force` records in, its `ellipse` records and one
 * `balance` record out.  A paper case (model paper or empty): cnt_solve's
 * Hertz ellipses on the backrest and the paper chain's balance
 * (ws_paper_balance); a `--model seat` case: the whole seat's Winkler
 * patches on backrest and pan and its balance (ws_solve).  Seats come
 * from the seat cache (--seat override, a fitted surface as `fixed`). */
#ifndef SEAT_CONTACT_RUN_H
#define SEAT_CONTACT_RUN_H

#include "contact.h"
#include "driver.h"
#include "seat_cache.h"

struct contact_params {
    struct cnt_params cnt;
    struct seat_cache seats;
};

/* reads segment and force, writes ellipse and balance, needs force (from
 * seat-forces). */
extern const struct drv_stage contact_stage;

#endif
