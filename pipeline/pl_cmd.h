/* pl_cmd.h - the subcommands of seat-pipeline; each returns the program's
 * exit status (sysexits; 65 if a case failed, 128 + signal if
 * interrupted). */
#ifndef SEAT_PL_CMD_H
#define SEAT_PL_CMD_H

#include "pl_opts.h"

/* Parse the options of `seat-pipeline [run]` and `paper` (argv[0] is the
 * subcommand or the program); usage errors exit 64. */
void pl_opts_parse(int argc, char **argv, int is_paper, struct pl_opts *o);

/* The options that make a sweep what it is (not -o, --shard, -j, ...), as
 * one CSV line (malloc'd): shards of one sweep have the same key. */
int pl_opts_sweep_key(const struct pl_opts *o, char **out);

int pl_cmd_run(struct pl_opts *o);
int pl_cmd_paper(struct pl_opts *o);
int pl_cmd_merge(int argc, char **argv);
int pl_cmd_ingest(int argc, char **argv);

/* Help texts (stdout). */
extern const char pl_usage_paper[];

#endif
