/* wb_opts.h -- command-line options shared by every workbench program.
 *
 * Each program describes its options in a table of wb_opt; wb_opts_parse reads
 * argv with getopt_long, converts and range-checks every value, and on any
 * problem writes exactly one line into the caller's buffer, of the form
 *     hcs: --alpha: 1.5 is outside (0, 1]
 * Programs call wb_opts_parse_or_exit, which prints that line on stderr and
 * exits with status 2 before anything is written to stdout or to a file.
 * Every program also understands --help, --version and --quality. */
#ifndef WB_OPTS_H
#define WB_OPTS_H

#include <stddef.h>
#include <stdio.h>

typedef enum {
    WB_OPT_REAL,   /* value: double*; finite, inside [lo, hi] with open ends as set */
    WB_OPT_INT,    /* value: long*;   an integer inside [lo, hi] */
    WB_OPT_CHOICE, /* value: int*;    index into the NULL-terminated choices */
    WB_OPT_PATH,   /* value: const char**; any non-empty string (a file to read) */
    WB_OPT_OUTPUT, /* value: const char**; a file to write (or a path prefix): not a
                    * directory, in a directory that exists and is writable -- checked
                    * before the run, so that a long computation never ends unwritable */
    WB_OPT_FLAG    /* value: int*; takes no value, set to 1 when given */
} wb_opt_kind;

typedef struct {
    const char *name;            /* long name without "--" */
    wb_opt_kind kind;
    void *value;                 /* holds the default on entry, the parsed value on exit */
    const char *unit;            /* shown by --help; "" when dimensionless */
    const char *help;            /* one line for --help */
    double lo, hi;               /* valid range (REAL, INT); use +-HUGE_VAL for none */
    int lo_open, hi_open;        /* 1 when that end of the range is excluded */
    const char *const *choices;  /* CHOICE only */
    int given;                   /* set by the parser: the option was on the command line */
} wb_opt;

/* What a program is, for --help and the provenance header of its files. */
typedef struct {
    const char *name;    /* "hcs coefficients" */
    const char *usage;   /* the synopsis after the name */
    const char *purpose; /* one paragraph */
} wb_prog;

enum { WB_OPTS_OK = 0, WB_OPTS_HELP = 1, WB_OPTS_VERSION = 3, WB_OPTS_ERROR = 2 };

/* Parse argv[1..argc-1] against opts.  Returns WB_OPTS_OK, WB_OPTS_HELP or
 * WB_OPTS_VERSION (nothing printed), or WB_OPTS_ERROR with one line (no
 * newline) in err.  Values of options not given keep their defaults. */
int wb_opts_parse(const wb_prog *prog, wb_opt *opts, size_t n, int argc, char **argv,
                  char *err, size_t errlen);

/* Print --help text: synopsis, purpose, one line per option with unit,
 * default and valid range. */
void wb_opts_help(FILE *out, const wb_prog *prog, const wb_opt *opts, size_t n);

/* Parse, or act on --help / --version (exit 0) and on errors (one line on
 * stderr, exit 2).  Also records prog, opts and argv as the run's provenance
 * for wb_data (see wb_run_*). */
void wb_opts_parse_or_exit(const wb_prog *prog, wb_opt *opts, size_t n, int argc, char **argv);

/* Report a value that passed the syntax check but is refused by the physics
 * (for example an alpha at which the HCS coefficients are unphysical): prints
 * "prog: --name: <why>" on stderr and exits 2. */
void wb_opts_refuse(const char *option, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3), noreturn))
#endif
    ;

/* Refuse an option that was given but has no effect in this run (another
 * option's value makes it unused): when o->given and !used, prints
 * "prog: --name: VALUE has no effect <why>" on stderr and exits 2; otherwise
 * returns.  why is a printf format. */
void wb_opts_refuse_unused(const wb_opt *o, int used, const char *why, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* wb_opt.given of an option a program set from a saved run (ed --resume):
 * its provenance line says "(the saved run's)", not "(default)". */
#define WB_OPT_SAVED 2

/* The current value of option o as its provenance line shows it: the
 * shortest exact number, the name of a choice ("cooling", not 1). */
void wb_opt_format(const wb_opt *o, char *buf, size_t len);

/* Whether x may be the value of option o (REAL, INT: finite, in range, an
 * integer for INT; CHOICE: an index of a choice), as read from a file the
 * program wrote (a checkpoint).  0, or -1 with one sentence in why. */
int wb_opt_check_number(const wb_opt *o, double x, char *why, size_t len);

/* An output path that cannot take a file written whole (to a temporary
 * renamed over it): a symbolic link (the rename would replace the link, not
 * its target), a FIFO, a device or a socket (/dev/full would never report its
 * ENOSPC).  All are refused, by the option parser before the run and by
 * wb_stage when the file is written.  0 (a regular file, a directory, or
 * nothing there yet), or -1 with one sentence in why. */
int wb_output_kind(const char *path, char *why, size_t len);

/* Whether two paths name one file: the same string, the same existing file
 * (device and inode), or, for a file not there yet, the same name in the
 * same directory. */
int wb_same_file(const char *a, const char *b);

/* The name of the first given OUTPUT option of opts[0 .. n), other
 * than self, that names the same file as path (wb_same_file); NULL if none.
 * wb_opts_parse_or_exit refuses two outputs in one file with it. */
const char *wb_same_output(const char *path, const wb_opt *opts, size_t n, const wb_opt *self);

/* Write "--name value" for each option (the given ones and the defaults) as
 * provenance lines "# param: --name = value" on out. */
void wb_opts_write_params(FILE *out, const wb_opt *opts, size_t n);

/* Provenance of the current run, recorded by wb_opts_parse_or_exit. */
const char *wb_run_program(void);  /* "hcs coefficients", or "unknown" */
const char *wb_run_quality(void);  /* value of --quality: "quick" or "paper" */
double wb_run_seconds(void);       /* wall seconds since parsing started */
void wb_run_write_provenance(FILE *out); /* program, revision, quality, command, params, seed */
/* One more provenance line after "# command:" (a resumed run: the command
 * that began it); NULL: none.  The text is copied. */
void wb_run_note(const char *note);
/* The command line of the run, words joined by blanks, into buf (cut to
 * len); the length it needs. */
size_t wb_run_command(char *buf, size_t len);

/* The git revision the programs were built from ("unknown" outside git). */
extern const char wb_revision[];

#endif
