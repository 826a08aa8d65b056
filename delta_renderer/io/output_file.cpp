/* output_file.cpp: the temporary an output file is written to before its rename. */
#include "output_file.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

int output_temp_create(const char* path, char** tmp_out, char* err, size_t errlen) {
  size_t len = strlen(path);
  char* tmp = (char*)malloc(len + 16);
  if (!tmp) {
    snprintf(err, errlen, "%s: out of memory", path);
    return -1;
  }
  snprintf(tmp, len + 16, "%s.tmp.XXXXXX", path);
  int fd = mkstemp(tmp);
  if (fd < 0) {
    snprintf(err, errlen, "%s: cannot create a temporary file beside it: %s", path, strerror(errno));
    free(tmp);
    return -1;
  }
  mode_t mask = umask(0);
  umask(mask);
  fchmod(fd, 0666 & ~mask);
  *tmp_out = tmp;
  return fd;
}

int output_probe(const char* path, char* err, size_t errlen) {
  struct stat st;
  if (stat(path, &st) == 0 && S_ISDIR(st.st_mode)) {
    snprintf(err, errlen, "%s: is a folder, not a file", path);
    return -1;
  }
  char* tmp = NULL;
  int fd = output_temp_create(path, &tmp, err, errlen);
  if (fd < 0)
    return -1;
  close(fd);
  remove(tmp);
  free(tmp);
  return 0;
}
