/* logical_mesh.cpp: the logical r x c mesh (§4.2; DESIGN.md "The mesh"). */
#include "logical_mesh.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nx_internal.h"

extern "C" {

struct LogicalMesh mesh_default_shape(long nodes) {
  struct LogicalMesh m;
  if (nodes == 512) { /* the Delta's own 16 x 32 */
    m.rows = 16;
    m.columns = 32;
    return m;
  }
  m.rows = 1;
  for (long r = 1; r * r <= nodes; r++)
    if (nodes % r == 0)
      m.rows = r;
  m.columns = nodes / m.rows;
  return m;
}

static int parse_positive(const char** p, long* out) {
  const char* s = *p;
  if (*s < '0' || *s > '9')
    return 0;
  long v = 0;
  while (*s >= '0' && *s <= '9') {
    v = v * 10 + (*s - '0');
    if (v > 1000000)
      return 0;
    s++;
  }
  *p = s;
  *out = v;
  return 1;
}

int mesh_parse_shape(const char* text, long nodes, struct LogicalMesh* out, char* why,
                     long why_len) {
  const char* p = text;
  long r = 0, c = 0;
  if (!parse_positive(&p, &r) || (*p != 'x' && *p != 'X' && *p != '*') || (p++, 0) ||
      !parse_positive(&p, &c) || *p != '\0') {
    snprintf(why, (size_t)why_len, "--mesh '%s': expected ROWSxCOLUMNS, e.g. 16x32", text);
    return 0;
  }
  if (r < 1 || c < 1) {
    snprintf(why, (size_t)why_len, "--mesh '%s': rows and columns must be at least 1", text);
    return 0;
  }
  if (r * c != nodes) {
    snprintf(why, (size_t)why_len, "--mesh %ldx%ld has %ld nodes but the job has %ld", r, c,
             r * c, nodes);
    return 0;
  }
  out->rows = r;
  out->columns = c;
  return 1;
}

struct LogicalMesh mesh_from_args(int argc, char** argv) {
  NX_ENSURE_STARTED();
  struct LogicalMesh m = mesh_default_shape(nx_nodes);
  for (int i = 1; i < argc; i++) {
    const char* text = 0;
    if (strcmp(argv[i], "--mesh") == 0) {
      if (i + 1 >= argc)
        nx_fatal("--mesh needs a value ROWSxCOLUMNS, e.g. --mesh 16x32");
      text = argv[i + 1];
    } else if (strncmp(argv[i], "--mesh=", 7) == 0) {
      text = argv[i] + 7;
    }
    if (text) {
      char why[200];
      if (!mesh_parse_shape(text, nx_nodes, &m, why, sizeof why))
        nx_fatal("%s", why);
    }
  }
  return m;
}

long mesh_row(const struct LogicalMesh* m, long node) { return node / m->columns; }
long mesh_column(const struct LogicalMesh* m, long node) { return node % m->columns; }
long mesh_node_at(const struct LogicalMesh* m, long row, long column) {
  return row * m->columns + column;
}
long mesh_y_prev(const struct LogicalMesh* m, long node) {
  long r = mesh_row(m, node);
  return mesh_node_at(m, (r + m->rows - 1) % m->rows, mesh_column(m, node));
}
long mesh_y_next(const struct LogicalMesh* m, long node) {
  long r = mesh_row(m, node);
  return mesh_node_at(m, (r + 1) % m->rows, mesh_column(m, node));
}
long mesh_x_prev(const struct LogicalMesh* m, long node) {
  long c = mesh_column(m, node);
  return mesh_node_at(m, mesh_row(m, node), (c + m->columns - 1) % m->columns);
}
long mesh_x_next(const struct LogicalMesh* m, long node) {
  long c = mesh_column(m, node);
  return mesh_node_at(m, mesh_row(m, node), (c + 1) % m->columns);
}

} /* extern "C" */
