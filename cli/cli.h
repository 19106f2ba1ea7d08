/* SPDX-License-Identifier: GPL-3.0-or-later */
/* cli.h - shared pieces of the sqwell command-line tool. */
#ifndef SQW_CLI_H
#define SQW_CLI_H

#include <signal.h>

#include "options.h"
#include "output.h"
#include "sqwell.h"

/* Exit statuses of the tool. */
enum {
  EXIT_OK = 0,
  EXIT_NOSOL = 1, /* no solution exists                        */
  EXIT_USAGE = 2, /* usage error or invalid input              */
  EXIT_NUM = 3,   /* numerical failure (no convergence, range) */
  EXIT_SUMMARY_PRINTED = 100, /* handler printed its own output: success */
  EXIT_WRITE_FAILED = 101,    /* stdout failed, already reported: exit 3  */
  EXIT_SIGNAL = 128           /* + N: stopped by signal N (SIGINT 130,
                                 SIGTERM 143, SIGHUP 129), nothing written */
};

/* SIGINT, SIGTERM and SIGHUP as a request to stop (stop.c).  cli_stop_begin
 * installs handlers that only record the signal (a second one takes the
 * default action at once); a command that writes files checks
 * cli_stopped() between chunks of work, removes its temporaries and
 * returns EXIT_SIGNAL + cli_stopped(); cli_stop_end puts the old
 * handlers back.  A command run inside a sweep installs nothing but
 * checks the flag the sweep's handlers set. */
#define CLI_STOP_SIGNALS 3
typedef struct cli_stop {
  struct sigaction old[CLI_STOP_SIGNALS];
  int set[CLI_STOP_SIGNALS];
} cli_stop;
void cli_stop_begin(cli_stop *s);
void cli_stop_end(const cli_stop *s);
/* The signal received since cli_stop_begin, or 0. */
int cli_stopped(void);
/* "SIGTERM" etc. for messages. */
const char *cli_stop_name(int sig);
/* A temporary name for path in its folder, short whatever the length of
 * path's own name (a name near NAME_MAX takes no suffix): "DIR/.sqw-PID-H-TAG.tmp"
 * (malloc'd, NULL when out of memory).  Names of this form are the tool's
 * own: refused as outputs of a sweep's tasks. */
char *cli_tmp_name(const char *path, const char *tag);
/* 0 if a file can be created beside path (a temporary of cli_tmp_name's
 * is made and removed at once), or path exists and is not a regular file
 * (written in place); else the errno of the failed creation (ENOENT: no
 * such folder).  For outputs written only after a long run. */
int cli_can_create(const char *path);
/* 1 if path's last name is of the form of cli_tmp_name's (".sqw-*.tmp"). */
int cli_is_tmp_name(const char *path);

/* What a command needs of the library before it runs: nothing (version,
 * clusters, and map, which makes its own), a model without tables (the
 * plain path, microseconds: bagnold needs only e and phi) or the full
 * model (the fast path's tables take 5-8 ms to build; md takes it for its
 * theory rows, whose steady states cost 0.4 s on the plain path). */
typedef enum { MODEL_NONE, MODEL_LIGHT, MODEL_FULL } model_need;

/* The global options (sqwell.c's table, in this order) and a command's
 * set of them (command.globals). */
enum { G_E, G_LAMBDA, G_PHI, G_NU12, G_METHOD, G_HARDCORE, G_DENSITY, G_FORMAT, NGLOBAL };
#define GU(g) (1u << (g))
#define GU_MODEL (GU(G_E) | GU(G_LAMBDA) | GU(G_PHI) | GU(G_NU12) | GU(G_METHOD) | GU(G_HARDCORE) | \
                  GU(G_DENSITY))
#define GU_ALL (GU_MODEL | GU(G_FORMAT))

typedef struct cli_ctx cli_ctx;
/* A subcommand: its options (besides the global ones), what it needs and
 * its handler.  check (may be NULL) tests what the table cannot (one
 * option against another) before any model exists. */
typedef struct command {
  const char *name;
  const char *summary;
  const opt_spec *opts;
  int nopts;
  size_t args_size; /* of the struct the opts fill */
  out_format default_format;
  model_need model;
  int (*check)(cli_ctx *cx);
  int (*run)(cli_ctx *cx, doc *d);
  /* The global options the command reads (GU bits), and those its result
   * does not depend on (the reduced integrals on e, a hard-sphere state
   * on lambda, the version on any): one of these given is accepted with
   * a note on stderr; any other given is refused before anything runs
   * (exit 2: map's --e, whose values are --e-list's), never silently
   * ignored. */
  unsigned globals, indifferent;
  /* 1: the dilute theory only, --density enskog refused up front */
  int dilute_only;
  /* NULL, or for a global option g that was given: why this run does
   * not use it (into buf; NULL: it does).  For g in globals the answer
   * is a note (a run whose result does not depend on g: md without
   * theory rows); else it is the note's or the refusal's words. */
  const char *(*unused)(const cli_ctx *cx, int g, char *buf, size_t n);
} command;
#define CMD_OPTS(table, type) \
  .opts = (table), .nopts = (int)(sizeof(table) / sizeof((table)[0])), .args_size = sizeof(type)

struct cli_ctx {
  sqw_params params;
  const command *cmd;
  const void *args;        /* the command's argument struct, filled from opts */
  const opt_given *given;  /* given[i]: cmd->opts[i] as typed (name NULL: not) */
  const opt_given *global_given; /* the same for the global options      */
  sqw_model *model;        /* NULL unless cmd->model asks for one        */
  out_format format;
  const struct cli_models *models; /* how models are made (sweep runs tasks) */
  FILE *out;               /* where the document goes; NULL: stdout      */
  FILE *errf;              /* where messages go; NULL: stderr            */
};

/* Prints "sqwell: MESSAGE" for a failed library call and maps the status
 * to an exit code.  The library writes "name = %.17g..." of a value; when
 * name is an option the user gave (cx not NULL) and the number is the one
 * typed, the message says "--name = VALUE AS TYPED...": 0.9 is shown as
 * 0.9, not 0.90000000000000002, and with the option's spelling. */
int report(const cli_ctx *cx, int status, const sqw_error *err);
/* printf to the command's message sink, cx->errf (NULL cx or errf:
 * stderr): every message of a command goes there, so that a sweep's row
 * carries it. */
void cli_err(const cli_ctx *cx, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/* A failed write of the output document: "sqwell: cannot write the output
 * (REASON)" (errnum: the failed call's errno, or 0 when not known);
 * returns EXIT_WRITE_FAILED. */
int cli_write_failed(const cli_ctx *cx, int errnum);
/* The identity of a file to write (files.c): "inode DEV:INO" when it
 * exists, else the real path of its folder and its name; malloc'd, NULL
 * when out of memory.  Two outputs alias when their ids are equal. */
char *cli_file_id(const char *path);
/* strerror(errnum) into buf (strerror_r: a sweep's tasks are threads) */
const char *cli_strerror(int errnum, char *buf, size_t n);
#define CLI_STRERROR(e) cli_strerror((e), (char[128]){0}, 128)
/* 1 if path's last name with `extra` bytes more is a name its folder
 * takes (pathconf's NAME_MAX; unknown, or no such folder: 1, the folder's
 * own check says more); else 0, with *len the name's bytes and *max the
 * folder's limit. */
int cli_name_fits(const char *path, size_t extra, size_t *len, long *max);
/* 1 if paths a and b name one file (or memory ran out), else 0. */
int cli_same_file(const char *a, const char *b);
/* The file id (cli_file_id) of the snapshot a frame name "F.NNNNNN"
 * (--snapshot-every: a dot and at least 6 digits) belongs to, F's; NULL
 * if name is no frame name (or memory ran out: *oom set). */
char *cli_frame_head_id(const char *name, int *oom);
/* 1 if a frame "snapshot.NNNNNN" of snapshot (up to frames of them) is
 * the file the document goes to: the folder's entries of that form are
 * compared with it (bounded by the folder, not the run). */
int cli_frame_is_document(const cli_ctx *cx, const char *snapshot);
/* 1 if path is the file the document goes to (cx->out, else stdout) and
 * that is a regular file, a pipe or a socket: renamed over, the document
 * would be lost, written in place, mixed into it (a terminal or /dev/null
 * is no such clash). */
int cli_is_document(const cli_ctx *cx, const char *path);
/* The value of cmd->opts[i] as typed, else its default's text, else ""
 * (for messages). */
const char *opt_text(const cli_ctx *cx, int i);
/* opt_text as a message echoes it: quote()'s first QUOTE_BYTES bytes and
 * "...", control bytes escaped (a 100 KB value gives a short message); it
 * lives to the end of the enclosing block. */
#define OPT_QUOTED(cx, i) quote(&(quoted){{0}}, opt_text((cx), (i)))
/* A shear rate the library will accept for the parameters (0 < gammadot,
 * its Bagnold temperature <= SQW_T_MAX), checked on a model without
 * tables; EXIT_OK or the library's message and its exit code. */
int check_gammadot(const cli_ctx *cx, double gammadot);
/* The model's four convention options into d as the words the user types
 * (nu12, method, hardcore, density): what a run's output needs so that it
 * can be repeated from it. */
void model_words(doc *d, const sqw_params *p);
/* Writes the rows buffered in d to stdout and drops them (a long list
 * streams); EXIT_OK, or the error printed and its exit code. */
int emit_rows(cli_ctx *cx, doc *d);

/* Where the tool gets its full model: sqw_model_new/sqw_model_free in
 * main.c; the fuzz harness reuses models, whose tables are most of a
 * run's cost, and caps the work of one input. */
typedef struct cli_models {
  int (*create)(const sqw_params *p, sqw_model **out, sqw_error *err);
  void (*release)(sqw_model *m);
  /* NULL, or asked once everything is checked, before any work: a status
   * other than SQW_OK stops the command with it (the fuzz harness's caps
   * on work, for commands that make no model through create) */
  int (*admit)(const char *command, sqw_error *err);
  /* NULL, or the message passing of an MPI run (sqwell-mpi): sweep then
   * hands tasks out across ranks instead of threads */
  const struct cli_transport *transport;
} cli_models;

/* Point-to-point messages between the ranks of a distributed sweep
 * (cli/mpi_main.c implements them with MPI).  Rank 0 hands out tasks. */
typedef struct cli_transport {
  int rank, size;
  /* sends n bytes with a tag to rank dst; 0 or -1 */
  int (*send)(int dst, int tag, const char *buf, size_t n);
  /* receives the next message from any rank (src < 0) or from src:
   * malloc'd *buf of *n bytes (NUL-terminated), its tag and source */
  int (*recv)(int src, int *from, int *tag, char **buf, size_t *n);
  /* every rank calls it with its own ok; 1 if every rank's was 1, so
   * that no rank waits for one that gave up */
  int (*all_ok)(int ok);
} cli_transport;
/* The whole tool: parses argv, runs the command, returns the exit status. */
int sqwell_main(int argc, char **argv, const cli_models *models);

/* A consumer of a command's document (sweep): called with the document
 * of a successful run, before the arguments its strings may point into
 * are freed. */
typedef struct cli_take {
  void (*fn)(doc *d, out_format fmt, void *ctx);
  void *ctx;
} cli_take;
/* Runs one command line (argv[0] is ignored) in-process, as sqwell_main
 * but without help and without the final flush: the document goes to
 * `take` (or is rendered to out, NULL: stdout), messages to errf (NULL:
 * stderr); check_only stops after the checks.  Returns the exit code. */
int cli_run_line(int argc, char **argv, const cli_models *models, FILE *out, FILE *errf,
                 const cli_take *take, int check_only);
/* The name (as typed) of a global option given other than `except`, or NULL. */
const char *cli_global_given(const cli_ctx *cx, const char *except);

/* "upper"/"lower", "minimum"/"maximum" (commands.c) */
const char *branch_name(sqw_branch b);
const char *fold_kind_name(sqw_fold_kind k);
/* The critical point's scalars and its folds (list "folds"), as `critical`
 * and the main job write them. */
void critical_doc(doc *d, const sqw_critical *c, const sqw_fold *f, size_t nf);

extern const command *const commands[];
extern const int ncommands;

/* The commands defined outside commands.c (each file one command). */
extern const command cmd_map_def, cmd_md_def, cmd_clusters_def, cmd_summary_def, cmd_sweep_def;

#endif
