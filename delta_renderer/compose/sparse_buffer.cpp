/* sparse_buffer.cpp: see sparse_buffer.h. */
#include "sparse_buffer.h"

#include <stdlib.h>
#include <sys/mman.h>

/* under AddressSanitizer every buffer stays on the heap, where overruns are caught */
#if defined(__SANITIZE_ADDRESS__)
#define SPARSE_BUFFER_MAPPED 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SPARSE_BUFFER_MAPPED 0
#endif
#endif
#ifndef SPARSE_BUFFER_MAPPED
#define SPARSE_BUFFER_MAPPED 1
#endif

static int is_mapped(size_t bytes) { return SPARSE_BUFFER_MAPPED && bytes >= SPARSE_BUFFER_MIN_BYTES; }

void* sparse_buffer_alloc(size_t bytes) {
  if (bytes == 0) bytes = 1;
  if (!is_mapped(bytes)) return malloc(bytes);
  void* p = mmap(NULL, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  return p == MAP_FAILED ? NULL : p;
}

void sparse_buffer_free(void* buffer, size_t bytes) {
  if (!buffer) return;
  if (bytes == 0) bytes = 1;
  if (is_mapped(bytes)) munmap(buffer, bytes);
  else free(buffer);
}
