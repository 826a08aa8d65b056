/* safe_output.h: how every program of the project writes a file (spdgen -o, --png, --report,
 * --view-json, --dump-subimages, ...), so that no failure leaves half a file under the real name
 * and no special file is ever replaced:
 *   - a regular file, or a name not there yet: written to a temporary beside it (a short hidden
 *     name, so a name of up to 255 bytes still has room) and renamed into place when complete;
 *   - a character device (/dev/null, a terminal): written in place;
 *   - a FIFO: written in place if a reader has it open (opened without blocking; with no reader,
 *     refused rather than waited for);
 *   - a folder, a socket, a block device: refused.
 * docs/BAD_INPUT.md has what the user sees in each case. */
#ifndef SAFE_OUTPUT_H
#define SAFE_OUTPUT_H

#include <stddef.h>
#include <stdio.h>

#define SAFE_OUTPUT_PATH 4096

struct SafeOutput {
  FILE* f;
  char path[SAFE_OUTPUT_PATH];
  char tmp[SAFE_OUTPUT_PATH]; /* "" when written in place */
};

/* Opens path for writing (mode "w" or "wb"). 0, or -1 with a message naming path. */
int safe_output_open(SafeOutput* out, const char* path, const char* mode, char* err, size_t errlen);

/* Closes; when ok and every write succeeded, the temporary is renamed into place, else removed
 * (in place: nothing to undo). 0, or -1 with a message naming path and the system's reason. */
int safe_output_close(SafeOutput* out, int ok, char* err, size_t errlen);

/* Before any work: whether path can be written as safe_output_open would (a temporary beside it
 * is created and removed; a device or FIFO must be writable; a folder and the other kinds are
 * refused; the name must fit the file system). 0, or -1 with a message naming path. */
int safe_output_probe(const char* path, char* err, size_t errlen);

#endif
