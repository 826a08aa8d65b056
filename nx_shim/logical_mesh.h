/* logical_mesh.h: the logical r x c mesh of the Delta (§4.2, DESIGN.md "The mesh").
 *
 * Node n sits at row n / c, column n % c. Phase 1 of PP/DPF runs in each column (a sub-ring
 * of r nodes, the y dimension), phase 2 in each row (c nodes, x). Neighbours wrap around
 * within the sub-ring (a ring, as PP needs); a sub-ring of one node is its own neighbour.
 */
#ifndef NX_SHIM_LOGICAL_MESH_H
#define NX_SHIM_LOGICAL_MESH_H

#ifdef __cplusplus
extern "C" {
#endif

struct LogicalMesh {
  long rows;    /* r: nodes in a column (y) */
  long columns; /* c: nodes in a row (x) */
};

/* 16 x 32 for 512 nodes, otherwise the most square r x c with r <= c and r * c == nodes. */
struct LogicalMesh mesh_default_shape(long nodes);

/* Parses "RxC" (also "R*C"). Returns 1 and fills *out on success; on a malformed text or a
 * shape whose product is not nodes, returns 0 and writes a one-line reason to why[why_len]. */
int mesh_parse_shape(const char* text, long nodes, struct LogicalMesh* out, char* why,
                     long why_len);

/* The shape for this run: "--mesh RxC" or "--mesh=RxC" in argv if present, else the default
 * for numnodes(). A bad or unfitting shape ends the job with a message (node 0 prints it). */
struct LogicalMesh mesh_from_args(int argc, char** argv);

long mesh_row(const struct LogicalMesh* m, long node);
long mesh_column(const struct LogicalMesh* m, long node);
long mesh_node_at(const struct LogicalMesh* m, long row, long column);
/* neighbours in the column sub-ring (y): the node above (row - 1) and below (row + 1) */
long mesh_y_prev(const struct LogicalMesh* m, long node);
long mesh_y_next(const struct LogicalMesh* m, long node);
/* neighbours in the row sub-ring (x): left (column - 1) and right (column + 1) */
long mesh_x_prev(const struct LogicalMesh* m, long node);
long mesh_x_next(const struct LogicalMesh* m, long node);

#ifdef __cplusplus
}
#endif

#endif
