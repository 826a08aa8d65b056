/* replay_main.cpp: runs a fuzz harness body without libFuzzer (plain g++, as CTest builds it):
 * every file named, or every file in every folder named, goes through LLVMFuzzerTestOneInput
 * once. A broken invariant aborts; otherwise prints how many inputs ran. An empty folder or a
 * missing path is an error, so the test cannot pass on nothing. */
#include <dirent.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

static int run_file(const char* path) {
  FILE* f = fopen(path, "rb");
  if (!f) {
    fprintf(stderr, "replay: %s: cannot open\n", path);
    return -1;
  }
  size_t cap = 1 << 16, len = 0;
  unsigned char* buf = (unsigned char*)malloc(cap);
  for (size_t got; buf && (got = fread(buf + len, 1, cap - len, f)) > 0;) {
    len += got;
    if (len == cap) buf = (unsigned char*)realloc(buf, cap *= 2);
  }
  fclose(f);
  if (!buf) {
    fprintf(stderr, "replay: %s: out of memory\n", path);
    return -1;
  }
  /* an exact-size copy, so that a read past the end shows up under ASan as it would in libFuzzer */
  unsigned char* exact = (unsigned char*)malloc(len ? len : 1);
  memcpy(exact, buf, len);
  free(buf);
  LLVMFuzzerTestOneInput(exact, len);
  free(exact);
  return 0;
}

int main(int argc, char** argv) {
  long inputs = 0;
  for (int i = 1; i < argc; i++) {
    struct stat st;
    if (stat(argv[i], &st) != 0) {
      fprintf(stderr, "replay: %s: no such file or folder\n", argv[i]);
      return 1;
    }
    if (!S_ISDIR(st.st_mode)) {
      if (run_file(argv[i]) != 0) return 1;
      inputs++;
      continue;
    }
    DIR* d = opendir(argv[i]);
    long here = 0;
    for (struct dirent* e; d && (e = readdir(d)) != NULL;) {
      if (e->d_name[0] == '.') continue;
      char path[4096];
      snprintf(path, sizeof path, "%s/%s", argv[i], e->d_name);
      if (run_file(path) != 0) return 1;
      here++;
    }
    if (d) closedir(d);
    if (here == 0) {
      fprintf(stderr, "replay: %s: no inputs in this folder\n", argv[i]);
      return 1;
    }
    inputs += here;
  }
  if (inputs == 0) {
    fprintf(stderr, "usage: %s FILE|FOLDER...\n", argv[0]);
    return 1;
  }
  printf("replay: %ld inputs, no invariant broken\n", inputs);
  return 0;
}
