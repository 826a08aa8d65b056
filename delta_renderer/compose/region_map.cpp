/* region_map.cpp: the final regions of §4.1 (halving), §4.2 (coherent) and §4.6 (interleaved), and
 * those of the modern schemes (display, radix-k's). */
#include "region_map.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Part k of P items split into n starts at floor(k * P / n); this is the k owning item u. */
static inline int64_t split_owner(int64_t u, int64_t total, int64_t parts) {
  return ((u + 1) * parts - 1) / total;
}

static inline int64_t split_begin(int64_t k, int64_t total, int64_t parts) {
  return k * total / parts;
}

static void fill_coherent(int32_t* owner, int64_t z, int rows, int cols) {
  for (int i = 0; i < rows; i++) {
    int64_t b = split_begin(i, z, rows), e = split_begin(i + 1, z, rows);
    int64_t portion = e - b;
    for (int j = 0; j < cols; j++) {
      int64_t pb = b + split_begin(j, portion, cols), pe = b + split_begin(j + 1, portion, cols);
      for (int64_t t = pb; t < pe; t++) owner[t] = i * cols + j;
    }
  }
}

static void fill_interleaved(int32_t* owner, int width, int height, int rows, int cols) {
  for (int y = 0; y < height; y++) {
    int i = y % rows;
    int64_t lines = (height - i + rows - 1) / rows; /* scanlines of mesh row i */
    int64_t portion = lines * width;
    int64_t u0 = (int64_t)(y / rows) * width;       /* index of this line within the portion */
    int32_t* line = owner + (int64_t)y * width;
    for (int x = 0; x < width; x++)
      line[x] = (int32_t)(i * cols + split_owner(u0 + x, portion, cols));
  }
}

static void fill_halving(int32_t* owner, int64_t z, int nodes) {
  for (int n = 0; n < nodes; n++) {
    int64_t lo = 0, hi = z;
    for (int bit = 1; bit < nodes; bit <<= 1) {
      int64_t mid = lo + (hi - lo) / 2;
      if (n & bit) lo = mid; else hi = mid;
    }
    for (int64_t t = lo; t < hi; t++) owner[t] = n;
  }
}

static void fill_radixk(int32_t* owner, int64_t z, int nodes) {
  for (int n = 0; n < nodes; n++)
    for (int64_t t = region_radixk_begin(n, z, nodes); t < region_radixk_begin(n + 1, z, nodes); t++) owner[t] = n;
}

/* Runs of each group (group = owner / div) in one pass: count, then fill. */
/* Consecutive pixels of one owner, [t, end): the maps hold long runs (scanlines, blocks), so the
 * passes below work a run at a time and divide once per run, not once per pixel (each node
 * builds its map, 512 times in one process on the simulated Delta). */
static int64_t owner_run_end(const int32_t* owner, int64_t t, int64_t z) {
  const int32_t o = owner[t];
  int64_t end = t + 1;
  while (end < z && owner[end] == o) end++;
  return end;
}

static int build_runs(const int32_t* owner, int64_t z, int groups, int div, PixelRun** runs_out,
                      RunSet** sets_out) {
  RunSet* sets = (RunSet*)calloc((size_t)groups, sizeof(RunSet));
  if (!sets) return -1;
  int32_t* last_end = (int32_t*)malloc((size_t)groups * sizeof(int32_t));
  if (!last_end) { free(sets); return -1; }
  for (int g = 0; g < groups; g++) last_end[g] = -1;
  int64_t total_runs = 0;
  for (int64_t t = 0; t < z;) {
    const int64_t end = owner_run_end(owner, t, z);
    const int g = owner[t] / div;
    if (last_end[g] != (int32_t)t) { sets[g].count++; total_runs++; }
    last_end[g] = (int32_t)end;
    sets[g].pixels += end - t;
    t = end;
  }
  PixelRun* runs = (PixelRun*)malloc((size_t)(total_runs > 0 ? total_runs : 1) * sizeof(PixelRun));
  if (!runs) { free(sets); free(last_end); return -1; }
  int32_t next = 0;
  for (int g = 0; g < groups; g++) {
    sets[g].first = next;
    next += sets[g].count;
    sets[g].count = 0;
    last_end[g] = -1;
  }
  for (int64_t t = 0; t < z;) {
    const int64_t end = owner_run_end(owner, t, z);
    const int g = owner[t] / div;
    if (last_end[g] != (int32_t)t) {
      PixelRun* r = &runs[sets[g].first + sets[g].count++];
      r->begin = (int32_t)t;
      r->end = (int32_t)end;
    } else {
      runs[sets[g].first + sets[g].count - 1].end = (int32_t)end;
    }
    last_end[g] = (int32_t)end;
    t = end;
  }
  free(last_end);
  *runs_out = runs;
  *sets_out = sets;
  return 0;
}

int region_map_build(RegionMap* map, int layout, int width, int height, int rows, int cols,
                     char* err, size_t errlen) {
  memset(map, 0, sizeof *map);
  if (width < 1 || height < 1 || (int64_t)width * height > INT32_MAX) {
    snprintf(err, errlen, "region map: screen %d x %d out of range", width, height);
    return -1;
  }
  if (rows < 1 || cols < 1) {
    snprintf(err, errlen, "region map: mesh %d x %d is not a mesh", rows, cols);
    return -1;
  }
  int nodes = rows * cols;
  int64_t z = (int64_t)width * height;
  if (layout == REGION_HALVING && (nodes & (nodes - 1)) != 0) {
    snprintf(err, errlen,
             "binary swap (bs) needs a power-of-two node count; %d nodes (%d x %d) is not one",
             nodes, rows, cols);
    return -1;
  }
  map->layout = layout;
  map->width = width;
  map->height = height;
  map->rows = rows;
  map->cols = cols;
  map->owner = (int32_t*)malloc((size_t)z * sizeof(int32_t));
  if (!map->owner) {
    snprintf(err, errlen, "region map: out of memory");
    return -1;
  }
  if (layout == REGION_COHERENT) fill_coherent(map->owner, z, rows, cols);
  else if (layout == REGION_INTERLEAVED) fill_interleaved(map->owner, width, height, rows, cols);
  else if (layout == REGION_HALVING) fill_halving(map->owner, z, nodes);
  else if (layout == REGION_RADIXK) fill_radixk(map->owner, z, nodes);
  else memset(map->owner, 0, (size_t)z * sizeof(int32_t)); /* REGION_DISPLAY: all node 0's */
  if (build_runs(map->owner, z, nodes, 1, &map->node_runs, &map->node_sets) != 0 ||
      build_runs(map->owner, z, rows, cols, &map->row_runs, &map->row_sets) != 0) {
    region_map_free(map);
    snprintf(err, errlen, "region map: out of memory");
    return -1;
  }
  return 0;
}

void region_map_free(RegionMap* map) {
  free(map->owner);
  free(map->node_runs);
  free(map->node_sets);
  free(map->row_runs);
  free(map->row_sets);
  memset(map, 0, sizeof *map);
}

