/* output_file.h: every output file is written to a temporary beside it and renamed into place,
 * so a failure never leaves a half-written file under the real name. */
#ifndef DELTA_OUTPUT_FILE_H
#define DELTA_OUTPUT_FILE_H

#include <stddef.h>

/* Creates "<path>.tmp.XXXXXX" (mkstemp) with the usual 0666 less the umask, not mkstemp's 0600.
 * Returns its descriptor and puts its malloc'd name in *tmp_out (the caller frees it), or -1 with
 * a message naming path. */
int output_temp_create(const char* path, char** tmp_out, char* err, size_t errlen);

/* Whether path can be written, before any work is done: a temporary beside it is created and
 * removed, and path must not be a folder. 0, or -1 with a message naming path. */
int output_probe(const char* path, char* err, size_t errlen);

#endif
