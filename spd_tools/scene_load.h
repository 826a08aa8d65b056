/* scene_load.h: one entry point for a scene given on a command line: one of the five SPD names
 * (generated in memory, spd_generators.h), or a path ending in .tri (tri_format.h) or .nff (nff.h). */
#ifndef SPD_SCENE_LOAD_H
#define SPD_SCENE_LOAD_H

#include <stddef.h>

#include "scene.h"

/* size_factor 0 = the scene's default; ignored for files. 0, or -1 with a message. */
int scene_load(const char* file_or_name, int size_factor, Scene* out, char* err, size_t errlen);

#endif
