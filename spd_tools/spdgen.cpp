/* spdgen: write one of the five SPD scenes of the paper (§5 Table 2) as .tri or NFF. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "spd_generators.h"
#include "tri_format.h"

static void usage(FILE* f) {
  fprintf(f,
          "usage: spdgen SCENE [options]\n"
          "       spdgen --list | --help\n"
          "SCENE: teapot, lattice, tetra, tree, mountain (Haines's SPD, as SPD 3.6 tessellates them)\n"
          "  -s, --size-factor N   SPD size factor (default: the paper's: teapot 50, lattice 9,\n"
          "                        tetra 9, tree 10, mountain 9)\n"
          "  -f, --format tri|nff  output format (default tri)\n"
          "  -o FILE               output file (default SCENE.tri or SCENE.nff; '-' = stdout, nff only)\n"
          "  --primitives          nff: write spheres and cones as 's'/'c' (SPD's default) instead of\n"
          "                        tessellated 'pp 3' triangles (SPD's -t)\n"
          "  --spheres             mountain: add the 4 glass spheres (not in the paper's count)\n"
          "  --ground              tree: add the ground square (not in the paper's count)\n"
          "  --checkerboard        teapot: add the checkerboard (not in the paper's count)\n"
          "  --sphere-res U        cube-sphere cells per face edge (default 4: 192 triangles)\n"
          "  --cone-res C          cone resolution, 2C sides (default 4: 16 triangles)\n"
          "  --count               print the triangle count and its formula, write nothing\n");
}

static int parse_int(const char* opt, const char* s, int* out) {
  char* end;
  long v = s ? strtol(s, &end, 10) : 0;
  if (!s || !*s || *end || v < -1000000 || v > 1000000) {
    fprintf(stderr, "spdgen: %s needs an integer, got '%s'\n", opt, s ? s : "(nothing)");
    return -1;
  }
  *out = (int)v;
  return 0;
}

/* What the command line asks for. */
struct Args {
  const char* scene;
  const char* format;
  const char* out_path;
  int size_factor, primitives, count_only;
  int res_given[2]; /* --sphere-res, --cone-res as typed (opts maps 0 to -1) */
  SpdOptions opts;
};

/* --list: every scene with its default size factor, range and triangle count. */
static void print_list(void) {
  for (const char* const* n = spd_scene_names(); *n; n++) {
    const char* formula = "";
    int lo, hi;
    spd_size_factor_range(*n, &lo, &hi);
    /* the count first: it sets formula, and printf's arguments have no evaluation order */
    long long count = (long long)spd_triangle_count(*n, 0, NULL, &formula);
    printf("%-9s default size factor %3d (range %d..%d): %9lld triangles, T = %s\n", *n,
           spd_default_size_factor(*n), lo, hi, count, formula ? formula : "?");
  }
}

/* -1 to go on, or the exit status (0 after --help or --list, 2 with the message printed). */
static int parse_args(int argc, char** argv, Args* args) {
  SpdOptions* opts = &args->opts;
  for (int i = 1; i < argc; i++) {
    const char* a = argv[i];
    const char* next = i + 1 < argc ? argv[i + 1] : NULL;
    if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
      usage(stdout);
      return 0;
    } else if (!strcmp(a, "--list")) {
      print_list();
      return 0;
    } else if (!strcmp(a, "-s") || !strcmp(a, "--size-factor")) {
      if (parse_int(a, next, &args->size_factor) != 0) return 2;
      if (args->size_factor == 0) {
        fprintf(stderr, "spdgen: size factor 0 is out of range (omit the option for the default)\n");
        return 2;
      }
      i++;
    } else if (!strcmp(a, "-f") || !strcmp(a, "--format")) {
      if (!next || (strcmp(next, "tri") && strcmp(next, "nff"))) {
        fprintf(stderr, "spdgen: --format must be tri or nff, got '%s'\n", next ? next : "(nothing)");
        return 2;
      }
      args->format = next;
      i++;
    } else if (!strcmp(a, "-o")) {
      if (!next || !*next) {
        fprintf(stderr, "spdgen: -o needs a file name\n");
        return 2;
      }
      args->out_path = next;
      i++;
    } else if (!strcmp(a, "--primitives")) {
      args->primitives = 1;
    } else if (!strcmp(a, "--spheres")) {
      opts->mountain_spheres = 1;
    } else if (!strcmp(a, "--ground")) {
      opts->tree_ground = 1;
    } else if (!strcmp(a, "--checkerboard")) {
      opts->teapot_checkerboard = 1;
    } else if (!strcmp(a, "--sphere-res")) {
      if (parse_int(a, next, &opts->sphere_resolution) != 0) return 2;
      args->res_given[0] = opts->sphere_resolution;
      if (opts->sphere_resolution == 0) opts->sphere_resolution = -1; /* 0 would mean default */
      i++;
    } else if (!strcmp(a, "--cone-res")) {
      if (parse_int(a, next, &opts->cone_resolution) != 0) return 2;
      args->res_given[1] = opts->cone_resolution;
      if (opts->cone_resolution == 0) opts->cone_resolution = -1;
      i++;
    } else if (!strcmp(a, "--count")) {
      args->count_only = 1;
    } else if (a[0] == '-' && a[1]) {
      fprintf(stderr, "spdgen: unknown option '%s' (see --help)\n", a);
      return 2;
    } else if (!args->scene) {
      args->scene = a;
    } else {
      fprintf(stderr, "spdgen: more than one scene given ('%s' and '%s')\n", args->scene, a);
      return 2;
    }
  }
  return -1;
}

/* Argument errors exit 2 before anything is generated (the generator checks again): a scene,
 * one of SPD's, its size factor and the resolutions in range. 0, or 2 with the message printed. */
static int check_args(const Args* args) {
  const char* scene = args->scene;
  if (!scene) {
    usage(stderr);
    return 2;
  }
  if (!spd_is_scene(scene)) {
    fprintf(stderr, "spdgen: unknown scene '%s' (see --list)\n", scene);
    return 2;
  }
  int lo, hi, sf = args->size_factor ? args->size_factor : spd_default_size_factor(scene);
  spd_size_factor_range(scene, &lo, &hi);
  if (sf < lo || sf > hi) {
    fprintf(stderr, "spdgen: %s: size factor %d out of range %d..%d\n", scene, sf, lo, hi);
    return 2;
  }
  const int res[2] = {args->opts.sphere_resolution, args->opts.cone_resolution};
  const char* res_opt[2] = {"--sphere-res", "--cone-res"};
  for (int k = 0; k < 2; k++)
    if (res[k] != 0 && (res[k] < 1 || res[k] > 64)) {
      fprintf(stderr, "spdgen: %s %d out of range 1..64\n", res_opt[k], args->res_given[k]);
      return 2;
    }
  return 0;
}

/* --count: the triangle count alone. The exit status. */
static int print_count(const Args* args) {
  const char* formula;
  long long n = (long long)spd_triangle_count(args->scene, args->size_factor, &args->opts, &formula);
  if (n < 0) {
    int lo, hi;
    spd_size_factor_range(args->scene, &lo, &hi);
    fprintf(stderr, "spdgen: %s: size factor %d or a resolution out of range (size factor %d..%d)\n",
            args->scene, args->size_factor, lo, hi);
    return 2;
  }
  printf("%lld\n", n);
  return 0;
}

/* The scene to out_path (NFF also to stdout as '-'). The exit status. */
static int write_scene(const Args* args, const char* out_path) {
  char err[512];
  const char* scene = args->scene;
  if (!strcmp(args->format, "nff")) {
    int rc;
    if (!strcmp(out_path, "-"))
      rc = spd_write_nff_stream(stdout, scene, args->size_factor, &args->opts, !args->primitives, err, sizeof err);
    else
      rc = spd_write_nff(out_path, scene, args->size_factor, &args->opts, !args->primitives, err, sizeof err);
    if (rc != 0) {
      fprintf(stderr, "spdgen: %s\n", err);
      return 1;
    }
    return 0;
  }
  if (!strcmp(out_path, "-")) {
    fprintf(stderr, "spdgen: a .tri file cannot go to stdout; give -o FILE\n");
    return 2;
  }
  Scene s;
  scene_init(&s);
  if (spd_generate(scene, args->size_factor, &args->opts, &s, err, sizeof err) != 0 ||
      tri_write(out_path, &s, err, sizeof err) != 0) {
    fprintf(stderr, "spdgen: %s\n", err);
    scene_free(&s);
    return 1;
  }
  scene_free(&s);
  return 0;
}

int main(int argc, char** argv) {
  Args args;
  memset(&args, 0, sizeof args);
  args.format = "tri";
  spd_options_default(&args.opts);
  int status = parse_args(argc, argv, &args);
  if (status >= 0) return status;
  status = check_args(&args);
  if (status != 0) return status;
  if (args.count_only) return print_count(&args);
  char default_path[64];
  const char* out_path = args.out_path;
  if (!out_path) {
    snprintf(default_path, sizeof default_path, "%s.%s", args.scene, args.format);
    out_path = default_path;
  }
  return write_scene(&args, out_path);
}
