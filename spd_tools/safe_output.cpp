/* safe_output.cpp: temporary-then-rename output that never replaces a special file
 * (safe_output.h). */
#include "safe_output.h"
#include "spd_util.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

enum OutputKind { OUT_NEW_OR_REGULAR = 0, OUT_IN_PLACE, OUT_FIFO, OUT_REFUSED };

/* What path is, and a message for the kinds that are refused. */
static int classify(const char* path, char* err, size_t errlen) {
  if (!path[0]) return spd_fail(err, errlen, "an empty file name"), OUT_REFUSED;
  if (strlen(path) >= SAFE_OUTPUT_PATH - 16)
    return spd_fail(err, errlen, "%.64s...: a path of %zu bytes is too long", path, strlen(path)), OUT_REFUSED;
  const char* base = strrchr(path, '/');
  base = base ? base + 1 : path;
  if (strlen(base) > NAME_MAX)
    return spd_fail(err, errlen, "%s: a file name of %zu bytes; at most %d", path, strlen(base), NAME_MAX), OUT_REFUSED;
  if (!base[0]) return spd_fail(err, errlen, "%s: names a folder, not a file", path), OUT_REFUSED;
  struct stat st;
  if (stat(path, &st) != 0) {
    if (errno == ENOENT) return OUT_NEW_OR_REGULAR;
    return spd_fail(err, errlen, "%s: %s", path, strerror(errno)), OUT_REFUSED;
  }
  if (S_ISREG(st.st_mode)) return OUT_NEW_OR_REGULAR;
  if (S_ISCHR(st.st_mode)) return OUT_IN_PLACE;
  if (S_ISFIFO(st.st_mode)) return OUT_FIFO;
  if (S_ISDIR(st.st_mode)) return spd_fail(err, errlen, "%s: is a folder, not a file", path), OUT_REFUSED;
  return spd_fail(err, errlen, "%s: is a %s; output goes to a regular file, a character device or a FIFO", path,
              S_ISSOCK(st.st_mode) ? "socket" : S_ISBLK(st.st_mode) ? "block device" : "special file"),
         OUT_REFUSED;
}

/* "<folder of path>/.tmp-XXXXXX": beside path (so the rename stays on one file system), and
 * short whatever path's own name. */
static void temp_name(const char* path, char* tmp, size_t tmplen) {
  const char* slash = strrchr(path, '/');
  if (slash)
    snprintf(tmp, tmplen, "%.*s/.tmp-XXXXXX", (int)(slash - path), path);
  else
    snprintf(tmp, tmplen, ".tmp-XXXXXX");
}

static int create_temp(const char* path, char* tmp, size_t tmplen, char* err, size_t errlen) {
  temp_name(path, tmp, tmplen);
  int fd = mkstemp(tmp);
  if (fd < 0) return spd_fail(err, errlen, "%s: cannot create a temporary file beside it: %s", path, strerror(errno));
  mode_t mask = umask(0);
  umask(mask);
  fchmod(fd, 0666 & ~mask); /* the usual mode of a new file, not mkstemp's 0600 */
  return fd;
}

/* A FIFO opened for writing without blocking: ENXIO means nobody reads it. */
static int open_fifo(const char* path, char* err, size_t errlen) {
  int fd = open(path, O_WRONLY | O_NONBLOCK);
  if (fd < 0) {
    if (errno == ENXIO) return spd_fail(err, errlen, "%s: a FIFO that no process reads; refused rather than waited for", path);
    return spd_fail(err, errlen, "%s: %s", path, strerror(errno));
  }
  int flags = fcntl(fd, F_GETFL);
  if (flags >= 0) fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
  return fd;
}

int safe_output_open(SafeOutput* out, const char* path, const char* mode, char* err, size_t errlen) {
  memset(out, 0, sizeof *out);
  const int kind = classify(path, err, errlen);
  if (kind == OUT_REFUSED) return -1;
  snprintf(out->path, sizeof out->path, "%s", path);
  int fd;
  if (kind == OUT_NEW_OR_REGULAR) {
    fd = create_temp(path, out->tmp, sizeof out->tmp, err, errlen);
  } else if (kind == OUT_FIFO) {
    fd = open_fifo(path, err, errlen);
  } else {
    fd = open(path, O_WRONLY);
    if (fd < 0) spd_fail(err, errlen, "%s: %s", path, strerror(errno));
  }
  if (fd < 0) return -1;
  out->f = fdopen(fd, mode);
  if (!out->f) {
    spd_fail(err, errlen, "%s: %s", path, strerror(errno));
    close(fd);
    if (out->tmp[0]) unlink(out->tmp);
    return -1;
  }
  return 0;
}

int safe_output_close(SafeOutput* out, int ok, char* err, size_t errlen) {
  if (!out->f) return -1;
  int saved = 0;
  if (fflush(out->f) != 0 || ferror(out->f)) {
    saved = errno;
    ok = 0;
  }
  if (fclose(out->f) != 0 && !saved) {
    saved = errno;
    ok = 0;
  }
  out->f = NULL;
  if (ok && out->tmp[0] && rename(out->tmp, out->path) != 0) {
    saved = errno;
    spd_fail(err, errlen, "%s: cannot rename the temporary %s into place: %s", out->path, out->tmp, strerror(saved));
    unlink(out->tmp);
    return -1;
  }
  if (!ok) {
    if (out->tmp[0]) unlink(out->tmp);
    if (saved) return spd_fail(err, errlen, "%s: write failed: %s", out->path, strerror(saved));
    return -1; /* the caller's own failure: its message stands */
  }
  return 0;
}

int safe_output_probe(const char* path, char* err, size_t errlen) {
  const int kind = classify(path, err, errlen);
  if (kind == OUT_REFUSED) return -1;
  if (kind == OUT_IN_PLACE || kind == OUT_FIFO) {
    if (access(path, W_OK) != 0) return spd_fail(err, errlen, "%s: cannot be written: %s", path, strerror(errno));
    return 0;
  }
  char tmp[SAFE_OUTPUT_PATH];
  int fd = create_temp(path, tmp, sizeof tmp, err, errlen);
  if (fd < 0) return -1;
  close(fd);
  unlink(tmp);
  return 0;
}
