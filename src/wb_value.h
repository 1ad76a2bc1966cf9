/* wb_value.h -- a number with its one-sigma standard error: the one type
 * every chapter uses for an estimate (Richardson extrapolation, chapter 3;
 * block averaging, chapter 6; merged realizations, chapter 7).  A value with
 * no error known has err = NAN.  Support code: explains no physics. */
#ifndef WB_VALUE_H
#define WB_VALUE_H

typedef struct {
    double val, err;
} wb_value;

#endif
