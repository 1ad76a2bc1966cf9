/* wb_cmd.c -- see wb_cmd.h.  Support code: explains no physics. */
#include "wb_cmd.h"

#include <stdio.h>
#include <string.h>

int wb_cmd_dispatch(const char *prog, const char *purpose, const wb_cmd *cmds, size_t n,
                    int (*fallback)(int, char **), int argc, char **argv)
{
    if (argc >= 2 && argv[1][0] != '-') {
        for (size_t i = 0; i < n; i++)
            if (strcmp(argv[1], cmds[i].name) == 0) return cmds[i].run(argc - 1, argv + 1);
        fprintf(stderr, "%s: '%s': unknown subcommand; valid:", prog, argv[1]);
        for (size_t i = 0; i < n; i++) fprintf(stderr, "%s %s", i ? "," : "", cmds[i].name);
        fprintf(stderr, "\n");
        return 2;
    }
    if (argc >= 2 && strcmp(argv[1], "--version") == 0) {
        printf("%s %s\n", prog, wb_revision);
        return 0;
    }
    if (argc >= 2 && strcmp(argv[1], "--help") == 0 && !fallback) {
        printf("usage: %s SUBCOMMAND [OPTIONS]   (%s SUBCOMMAND --help for its options)\n\n%s\n\n", prog, prog, purpose);
        for (size_t i = 0; i < n; i++) printf("  %-13s %s\n", cmds[i].name, cmds[i].what);
        return 0;
    }
    if (fallback && (argc < 2 || argv[1][0] == '-')) return fallback(argc, argv);
    fprintf(stderr, "%s: a subcommand is missing (see %s --help)\n", prog, prog);
    return 2;
}

void wb_cmd_need_outputs(const char *out, const char *gp, const char *fig)
{
    if (!out) wb_opts_refuse("out", "is required");
    if ((gp == NULL) != (fig == NULL)) wb_opts_refuse(gp ? "fig" : "gp", "is required with --%s", gp ? "gp" : "fig");
}

int wb_cmd_commit(wb_data *f, wb_gp *g)
{
    int rc = wb_data_commit(f) ? 1 : 0;
    if (g && wb_gp_commit(g)) rc = 1;
    return rc;
}
