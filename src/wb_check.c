/* wb_check.c -- see wb_check.h.  Support code: explains no physics. */
#include "wb_check.h"

#include <math.h>
#include <stdio.h>

const char *wb_status_name(wb_status st)
{
    static const char *const names[] = {"PASS", "FAIL", "ERRATUM", "INFO"};
    return names[st];
}

wb_data *wb_check_open(const char *path)
{
    wb_data *f = wb_data_open(path, "equation checks: computed against an independent reference");
    if (f)
        wb_data_columns(f, "check_id\tpaper_label\tdescription\tcomputed\treference\ttolerance\tstatus");
    return f;
}

int wb_check_agrees(double computed, double reference, double tol)
{
    double scale = reference != 0.0 ? fabs(reference) : 1.0;
    return fabs(computed - reference) <= tol * scale;
}

void wb_check_row(wb_data *f, const char *id, const char *label, const char *desc,
                  double computed, double reference, double tol, wb_status st)
{
    fprintf(wb_data_body(f), "%s\t%s\t%s\t%.17g\t%.17g\t%.3g\t%s\n", id, label, desc, computed,
            reference, tol, wb_status_name(st));
}

wb_status wb_check(wb_data *f, const char *id, const char *label, const char *desc,
                   double computed, double reference, double tol)
{
    wb_status st = wb_check_agrees(computed, reference, tol) ? WB_PASS : WB_FAIL;
    wb_check_row(f, id, label, desc, computed, reference, tol, st);
    return st;
}

wb_status wb_check_printed(wb_data *f, const char *id, const char *label, const char *desc,
                           double printed, double reference, double tol)
{
    wb_status st = wb_check_agrees(printed, reference, tol) ? WB_PASS : WB_ERRATUM;
    wb_check_row(f, id, label, desc, printed, reference, tol, st);
    return st;
}
