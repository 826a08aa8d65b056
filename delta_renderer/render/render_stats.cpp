/* render_stats.cpp: per-frame counters of the rendering loop and the statistics of Table 3 (§5).
 *
 * Average triangle size: the mean screen-space area, in pixels, of the triangles that reach scan
 * conversion (front-facing, not rejected, not degenerate after the snap), subpixel ones included.
 * Depth complexity: fragments rasterised (pixel centres covered, before the depth test) divided
 * by the number of screen pixels. With back faces culled this is below 1 for a small object. */
#include <string.h>

#include "render.h"

void render_stats_clear(RenderStats* stats) { memset(stats, 0, sizeof *stats); }

void render_stats_add(RenderStats* total, const RenderStats* part) {
  total->triangles_in += part->triangles_in;
  total->culled += part->culled;
  total->rejected += part->rejected;
  total->trivially_accepted += part->trivially_accepted;
  total->clipped += part->clipped;
  total->subpixel += part->subpixel;
  total->subpixel_discarded += part->subpixel_discarded;
  total->no_pixel += part->no_pixel;
  total->rasterised += part->rasterised;
  total->fragments += part->fragments;
  total->fragments_written += part->fragments_written;
  total->fragments_emitted += part->fragments_emitted;
  total->lit += part->lit;
  total->area_sum += part->area_sum;
  total->area_count += part->area_count;
  total->pixels_cleared += part->pixels_cleared;
}

double render_stats_avg_triangle_size(const RenderStats* stats) {
  return stats->area_count > 0 ? stats->area_sum / (double)stats->area_count : 0.0;
}

double render_stats_depth_complexity(const RenderStats* stats, int width, int height) {
  return (double)stats->fragments / ((double)width * (double)height);
}

double render_stats_avg_triangle_pixels(const RenderStats* stats) {
  return stats->area_count > 0 ? (double)stats->fragments / (double)stats->area_count : 0.0;
}
