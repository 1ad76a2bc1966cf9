/* wb_check.h -- equation-check records.
 *
 * A check compares what the workbench computes with an independent reference
 * (an exact limit, a second formula, a second algorithm, a published value)
 * and writes one row
 *     check_id  paper_label  description  computed  reference  tolerance  status
 * into a data file data/<quality>/checks/<program>.tsv.  Status:
 *   PASS     computed agrees with the reference within the tolerance;
 *   FAIL     it does not, and it should (make check fails on any FAIL);
 *   ERRATUM  the paper's printed form disagrees with the reference; the row
 *            shows both numbers, and a PASS row elsewhere shows the corrected
 *            form agreeing;
 *   INFO     a measured number with no pass/fail meaning.
 * Tolerances are relative unless the reference is 0, where they are absolute. */
#ifndef WB_CHECK_H
#define WB_CHECK_H

#include "wb_data.h"

typedef enum { WB_PASS, WB_FAIL, WB_ERRATUM, WB_INFO } wb_status;

/* Open the check file at path with its column line. */
wb_data *wb_check_open(const char *path);

/* 1 when |computed - reference| <= tol * |reference| (tol when reference is 0). */
int wb_check_agrees(double computed, double reference, double tol);

/* PASS or FAIL by wb_check_agrees; writes the row and returns the status. */
wb_status wb_check(wb_data *f, const char *id, const char *label, const char *desc,
                   double computed, double reference, double tol);

/* A printed formula against the reference: PASS when they agree, ERRATUM
 * when they do not. */
wb_status wb_check_printed(wb_data *f, const char *id, const char *label, const char *desc,
                           double printed, double reference, double tol);

/* A row with a fixed status (INFO for a measurement). */
void wb_check_row(wb_data *f, const char *id, const char *label, const char *desc,
                  double computed, double reference, double tol, wb_status st);

const char *wb_status_name(wb_status st);

#endif
