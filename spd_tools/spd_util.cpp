/* spd_util.cpp: error formatting (output files: safe_output.cpp). */
#include "spd_util.h"

#include <stdarg.h>

int spd_fail(char* err, size_t errlen, const char* fmt, ...) {
  if (err && errlen) {
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, errlen, fmt, ap);
    va_end(ap);
  }
  return -1;
}
