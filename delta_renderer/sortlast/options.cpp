/* options.cpp: parsing the command line of delta_render. */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "options.h"
#include "pixel.h" /* PixelWireLayout */
#include "spd_generators.h" /* spd_size_factor_range */

void options_usage(FILE* f, const char* program) {
  fprintf(f,
          "usage: %s --scene FILE|NAME [options]\n"
          "Renders the 20-frame zoom-in of a scene with the sort-last renderer of Lee,\n"
          "Raghavendra and Nicholas (1996), section 3.2, on one node.\n"
          "  --scene FILE|NAME     a .tri or .nff file, or teapot|lattice|tetra|tree|mountain\n"
          "  --size-factor N       SPD size factor for a generated scene (default: the paper's)\n"
          "  --frames N            frames in the zoom-in (default 20)\n"
          "  --frame K             render only frame K (1-based) of the zoom-in\n"
          "  --res N               N x N pixels, %d to %d (default 512)\n"
          "  --png PATTERN         write frames as PNG, printf-style frame number (out/t-%%02d.png)\n"
          "  --png-channels 3|4    RGB (default) or RGBA\n"
          "  --view-json FILE      matrices, viewport, near/far, lights of every frame rendered\n"
          "  --subpixel keep|discard  keep (default, accurate) or discard triangles under one\n"
          "                        pixel of screen area, as the paper did (section 5)\n"
          "  --cull on|off         back-face culling (default on, as the paper)\n"
          "  --lights first|all|N  use the scene's first light (default), all, or the first N\n"
          "  --zoom-start S        frame 1 at S times the distance at which the scene's bounding\n"
          "                        sphere fills the view (default: per scene, docs/RENDERER.md)\n"
          "  --zoom-end S          the same for the last frame\n"
          "accuracy (docs/ACCURACY.md; without these, the fast pipeline with its trades):\n"
          "  --accurate            the reference render: every accuracy trade off (no snap,\n"
          "                        double depth and transform, per-pixel lighting, subpixel\n"
          "                        triangles kept); the options below then switch single trades on\n"
          "  --subpixel-bits N     fixed-point snap of vertex positions, 0 (none) to 16 (fast: 8)\n"
          "  --depth float|24|16|double  the depth the depth test compares (fast: float, the\n"
          "                        8-byte pixel of section 4.3; 24 and 16 quantised as a DPF\n"
          "                        message could carry it)\n"
          "  --depth-mapping standard|reversed  OpenGL window depth (fast) or near/w, nearer is\n"
          "                        larger (float precision at every distance)\n"
          "  --lighting vertex|pixel  per vertex, Gouraud (fast, the paper) or per pixel\n"
          "  --transform float|double|eye-relative  vertex transform (fast: float; eye-relative:\n"
          "                        float, vertices taken relative to the eye)\n"
          "  Other trades than the fast pipeline's are drawn by the configurable (scalar)\n"
          "  renderer of accuracy_render.h, on one node and on N.\n"
          "  --quiet               no per-frame lines, only the summary\n"
          "  --help                this text\n",
          program, RENDER_MIN_RES, RENDER_MAX_RES);
}

int options_parse_int(const char* option, const char* text, long lo, long hi, int* out, char* err, size_t errlen) {
  if (!text) {
    snprintf(err, errlen, "%s needs a value", option);
    return -1;
  }
  char* end = NULL;
  errno = 0;
  long v = strtol(text, &end, 10);
  if (errno || end == text || *end != '\0') {
    snprintf(err, errlen, "%s: '%s' is not an integer", option, text);
    return -1;
  }
  if (v < lo || v > hi) {
    snprintf(err, errlen, "%s: %ld out of range (%ld to %ld)", option, v, lo, hi);
    return -1;
  }
  *out = (int)v;
  return 0;
}

static int parse_float(const char* option, const char* text, float* out, char* err, size_t errlen) {
  if (!text) {
    snprintf(err, errlen, "%s needs a value", option);
    return -1;
  }
  char* end = NULL;
  errno = 0;
  const double v = strtod(text, &end); /* a double, so a tiny or huge float is told apart from a word */
  if (end == text || *end != '\0' || !isfinite(v)) {
    snprintf(err, errlen, "%s: '%s' is not a finite number", option, text);
    return -1;
  }
  *out = (float)v; /* beyond a float: 0 or infinite, which every caller's range check refuses by value */
  return 0;
}

int options_copy_text(const char* option, const char* text, char* out, size_t outlen, char* err, size_t errlen) {
  if (!text || !*text) {
    snprintf(err, errlen, "%s needs a value", option);
    return -1;
  }
  if (strlen(text) >= outlen) {
    snprintf(err, errlen, "%s: value longer than %zu characters", option, outlen - 1);
    return -1;
  }
  strcpy(out, text);
  return 0;
}

static int copy_path(const char* option, const char* text, char* out, char* err, size_t errlen) {
  return options_copy_text(option, text, out, OPTIONS_PATH_LEN, err, errlen);
}

int options_png_name(const char* pattern, int frame, char* out, size_t outlen, int* has_number,
                     char* err, size_t errlen) {
  int conversions = 0;
  for (const char* p = pattern; *p; p++) {
    if (*p != '%') continue;
    if (p[1] == '%') {
      p++;
      continue;
    }
    const char* q = p + 1;
    if (*q == '0') q++;
    while (*q >= '0' && *q <= '9') q++;
    if (*q != 'd' && *q != 'i') {
      snprintf(err, errlen, "--png '%s': only an integer conversion such as %%d or %%02d is allowed (at character %d)",
               pattern, (int)(p - pattern) + 1);
      return -1;
    }
    if (q - p > 4) {
      snprintf(err, errlen, "--png '%s': field width too large", pattern);
      return -1;
    }
    conversions++;
    p = q;
  }
  if (conversions > 1) {
    snprintf(err, errlen, "--png '%s': more than one frame-number conversion", pattern);
    return -1;
  }
  *has_number = conversions;
  int n;
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wformat-nonliteral"
  if (conversions)
    n = snprintf(out, outlen, pattern, frame);
  else
    n = snprintf(out, outlen, pattern, 0); /* still turns %% into % */
#pragma GCC diagnostic pop
  if (n < 0 || (size_t)n >= outlen) {
    /* the problem first: the pattern itself may be as long as the message */
    snprintf(err, errlen, "--png: the file name of frame %d would be longer than %d characters ('%.40s...')", frame,
             (int)outlen - 1, pattern);
    return -1;
  }
  return 0;
}

void options_describe_trades(const RenderSettings* settings, char* out, size_t outlen) {
  const AccuracyConfig* t = &settings->trades;
  static const char* const depth_names[] = {"double", "float32", "24-bit", "16-bit"};
  char bits[32];
  if (t->subpixel_bits > 0)
    snprintf(bits, sizeof bits, "%d", t->subpixel_bits);
  else
    snprintf(bits, sizeof bits, "0 (no snap)");
  snprintf(out, outlen, "subpixel bits %s, depth %s %s, lighting per %s, transform %s, subpixel %s", bits,
           depth_names[t->depth_format & 3], t->depth_reversed ? "reversed" : "standard",
           t->per_pixel_lighting ? "pixel" : "vertex",
           !t->float_transform ? "double" : (t->eye_relative ? "float eye-relative" : "float"),
           t->subpixel_discard ? "discard" : "keep");
}

/* One word of a fixed set: its index, or -1 with a message naming the choices. */
static int parse_choice(const char* option, const char* text, const char* const* words, int count,
                        const char* choices, char* err, size_t errlen) {
  for (int k = 0; text && k < count; k++)
    if (!strcmp(text, words[k])) return k;
  if (!text)
    snprintf(err, errlen, "%s needs a value (%s)", option, choices);
  else
    snprintf(err, errlen, "%s: '%s' is not %s", option, text, choices);
  return -1;
}

static void note_trade_option(RenderOptions* opts, const char* option) {
  if (!opts->trade_option[0]) snprintf(opts->trade_option, sizeof opts->trade_option, "%s", option);
}

/* What the command line chose of the accuracy trades, applied after the loop so that their
 * order does not matter (-1: not given). */
struct TradeChoices {
  int accurate, subpixel_given, bits, depth, mapping, lighting, transform;
};

/* The scene, the frames, the view and the outputs. Returns the arguments used (1 or 2), 0 when
 * the option is not one of these, -1 on a bad value (message in err). */
static int parse_view_option(const char* o, const char* v, RenderOptions* opts, int* res, TradeChoices* tc,
                             char* err, size_t errlen) {
  if (!strcmp(o, "--scene")) {
    if (copy_path(o, v, opts->scene, err, errlen)) return -1;
  } else if (!strcmp(o, "--size-factor")) {
    if (options_parse_int(o, v, 1, 1000, &opts->size_factor, err, errlen)) return -1;
  } else if (!strcmp(o, "--frames")) {
    if (options_parse_int(o, v, 1, 100000, &opts->frames, err, errlen)) return -1;
  } else if (!strcmp(o, "--frame")) {
    if (options_parse_int(o, v, 1, 100000, &opts->frame_only, err, errlen)) return -1;
  } else if (!strcmp(o, "--res")) {
    if (options_parse_int(o, v, RENDER_MIN_RES, RENDER_MAX_RES, res, err, errlen)) return -1;
  } else if (!strcmp(o, "--png")) {
    if (copy_path(o, v, opts->png_pattern, err, errlen)) return -1;
    char name[OPTIONS_PATH_LEN];
    int has_number;
    if (options_png_name(opts->png_pattern, 1, name, sizeof name, &has_number, err, errlen)) return -1;
  } else if (!strcmp(o, "--png-channels")) {
    if (options_parse_int(o, v, 3, 4, &opts->png_channels, err, errlen)) return -1;
  } else if (!strcmp(o, "--view-json")) {
    if (copy_path(o, v, opts->view_json, err, errlen)) return -1;
  } else if (!strcmp(o, "--subpixel")) {
    tc->subpixel_given = 1;
    if (v && !strcmp(v, "keep"))
      opts->settings.subpixel_mode = SUBPIXEL_KEEP;
    else if (v && !strcmp(v, "discard"))
      opts->settings.subpixel_mode = SUBPIXEL_DISCARD;
    else {
      snprintf(err, errlen, "--subpixel: '%s' is not keep or discard", v ? v : "");
      return -1;
    }
  } else if (!strcmp(o, "--cull")) {
    if (v && !strcmp(v, "on"))
      opts->settings.cull_backfaces = 1;
    else if (v && !strcmp(v, "off"))
      opts->settings.cull_backfaces = 0;
    else {
      snprintf(err, errlen, "--cull: '%s' is not on or off", v ? v : "");
      return -1;
    }
  } else if (!strcmp(o, "--lights")) {
    if (v && !strcmp(v, "first"))
      opts->settings.lights = 1;
    else if (v && !strcmp(v, "all"))
      opts->settings.lights = RENDER_LIGHTS_ALL;
    else if (options_parse_int(o, v, 1, RENDER_MAX_LIGHTS, &opts->settings.lights, err, errlen))
      return -1;
  } else if (!strcmp(o, "--zoom-start")) {
    if (parse_float(o, v, &opts->settings.zoom_start, err, errlen)) return -1;
    if (!(opts->settings.zoom_start >= 1.0f / 64.0f && opts->settings.zoom_start <= 64.0f)) {
      snprintf(err, errlen, "--zoom-start: %s out of range (1/64 to 64)", v);
      return -1;
    }
  } else if (!strcmp(o, "--zoom-end")) {
    if (parse_float(o, v, &opts->settings.zoom_end, err, errlen)) return -1;
    if (!(opts->settings.zoom_end >= 1.0f / 64.0f && opts->settings.zoom_end <= 64.0f)) {
      snprintf(err, errlen, "--zoom-end: %s out of range (1/64 to 64)", v);
      return -1;
    }
  } else if (!strcmp(o, "--quiet")) {
    opts->quiet = 1;
    return 1;
  } else {
    return 0;
  }
  return 2;
}

/* The accuracy trades (docs/ACCURACY.md): as parse_view_option. */
static int parse_trade_option(const char* o, const char* v, RenderOptions* opts, TradeChoices* tc, char* err,
                              size_t errlen) {
  static const char* const depth_words[] = {"double", "float", "24", "16"}; /* AccDepthFormat order */
  static const char* const mapping_words[] = {"standard", "reversed"};
  static const char* const lighting_words[] = {"vertex", "pixel"};
  static const char* const transform_words[] = {"double", "float", "eye-relative"};
  int used = 2;
  if (!strcmp(o, "--accurate")) {
    tc->accurate = 1;
    used = 1;
  } else if (!strcmp(o, "--subpixel-bits")) {
    if (options_parse_int(o, v, 0, 16, &tc->bits, err, errlen)) return -1;
  } else if (!strcmp(o, "--depth")) {
    tc->depth = parse_choice(o, v, depth_words, 4, "float, 24, 16 or double", err, errlen);
    if (tc->depth < 0) return -1;
  } else if (!strcmp(o, "--depth-mapping")) {
    tc->mapping = parse_choice(o, v, mapping_words, 2, "standard or reversed", err, errlen);
    if (tc->mapping < 0) return -1;
  } else if (!strcmp(o, "--lighting")) {
    tc->lighting = parse_choice(o, v, lighting_words, 2, "vertex or pixel", err, errlen);
    if (tc->lighting < 0) return -1;
  } else if (!strcmp(o, "--transform")) {
    tc->transform = parse_choice(o, v, transform_words, 3, "float, double or eye-relative", err, errlen);
    if (tc->transform < 0) return -1;
  } else {
    return 0;
  }
  note_trade_option(opts, o);
  return used;
}

/* What no single option can check: a scene given, the frame inside the run, every frame's PNG
 * name fitting (the last frame's, with the most digits, as well as frame 1's). 0, or -1. */
static int check_options(const RenderOptions* opts, char* err, size_t errlen) {
  if (!opts->scene[0]) {
    snprintf(err, errlen, "no scene: --scene FILE|NAME is required (see --help)");
    return -1;
  }
  int min_sf, max_sf; /* a generated scene's size factor is part of the command line */
  if (opts->size_factor && spd_size_factor_range(opts->scene, &min_sf, &max_sf) == 0 &&
      (opts->size_factor < min_sf || opts->size_factor > max_sf)) {
    snprintf(err, errlen, "--size-factor %d: scene %s takes %d to %d", opts->size_factor, opts->scene, min_sf,
             max_sf);
    return -1;
  }
  if (opts->frame_only > opts->frames) {
    snprintf(err, errlen, "--frame %d is beyond --frames %d", opts->frame_only, opts->frames);
    return -1;
  }
  if (opts->png_pattern[0]) {
    char name[OPTIONS_PATH_LEN];
    int has_number;
    const int last = opts->frame_only ? opts->frame_only : opts->frames;
    if (options_png_name(opts->png_pattern, last, name, sizeof name, &has_number, err, errlen)) return -1;
  }
  return 0;
}

/* The trades: the fast pipeline's (render_settings_default), or with --accurate the
 * reference's; then each trade option switches its own. */
static void apply_trades(RenderSettings* settings, const TradeChoices* tc) {
  AccuracyConfig* t = &settings->trades;
  if (tc->accurate) {
    memset(t, 0, sizeof *t);
    t->depth_format = ACC_DEPTH_DOUBLE;
    t->per_pixel_lighting = 1;
  }
  if (tc->bits >= 0) t->subpixel_bits = tc->bits;
  if (tc->depth >= 0) t->depth_format = tc->depth;
  if (tc->mapping >= 0) t->depth_reversed = tc->mapping;
  if (tc->lighting >= 0) t->per_pixel_lighting = tc->lighting;
  if (tc->transform >= 0) {
    t->float_transform = tc->transform != 0;
    t->eye_relative = tc->transform == 2;
  }
  if (tc->subpixel_given || !tc->accurate) t->subpixel_discard = settings->subpixel_mode == SUBPIXEL_DISCARD;
  settings->subpixel_mode = t->subpixel_discard ? SUBPIXEL_DISCARD : SUBPIXEL_KEEP;
  /* RenderSettings::accurate means the reference, every trade off */
  settings->accurate = t->subpixel_bits == 0 && !t->subpixel_discard && t->depth_format == ACC_DEPTH_DOUBLE &&
                       !t->depth_reversed && t->per_pixel_lighting && !t->float_transform && !t->eye_relative;
}

int options_parse(int argc, char** argv, RenderOptions* opts, OptionHook hook, void* hook_user,
                  char* err, size_t errlen) {
  memset(opts, 0, sizeof *opts);
  render_settings_default(&opts->settings);
  opts->frames = 20;
  opts->png_channels = 3;
  int res = 512;
  TradeChoices tc = {0, 0, -1, -1, -1, -1, -1};
  for (int i = 1; i < argc; i++) {
    const char* o = argv[i];
    const char* v = i + 1 < argc ? argv[i + 1] : NULL;
    if (!strcmp(o, "--help") || !strcmp(o, "-h")) {
      options_usage(stdout, argv[0]);
      return 1;
    }
    int used = parse_view_option(o, v, opts, &res, &tc, err, errlen);
    if (used == 0) used = parse_trade_option(o, v, opts, &tc, err, errlen);
    if (used == 0 && hook) used = hook(o, v, hook_user, err, errlen);
    if (used < 0) return -1;
    if (used == 0) {
      snprintf(err, errlen, "unknown option '%s' (see --help)", o);
      return -1;
    }
    i += used - 1;
  }
  if (check_options(opts, err, errlen) != 0) return -1;
  opts->settings.width = opts->settings.height = res;
  apply_trades(&opts->settings, &tc);
  return 0;
}

int options_pixel_layout(const RenderSettings* settings) {
  if (settings->trades.depth_format == ACC_DEPTH_Q24) return PIXEL_WIRE_Q24;
  if (settings->trades.depth_format == ACC_DEPTH_Q16) return PIXEL_WIRE_Q16;
  return PIXEL_WIRE_F32;
}

int options_need_configurable(const RenderSettings* settings) {
  RenderSettings fast;
  render_settings_default(&fast);
  fast.trades.subpixel_discard = settings->subpixel_mode == SUBPIXEL_DISCARD;
  return memcmp(&fast.trades, &settings->trades, sizeof fast.trades) != 0;
}
