/* options.cpp: parsing the command line of delta_render. */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "options.h"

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
          "  --quiet               no per-frame lines, only the summary\n"
          "  --help                this text\n",
          program, RENDER_MIN_RES, RENDER_MAX_RES);
}

static int parse_int(const char* option, const char* text, long lo, long hi, int* out, char* err, size_t errlen) {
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
  float v = strtof(text, &end);
  if (errno || end == text || *end != '\0' || !isfinite(v)) {
    snprintf(err, errlen, "%s: '%s' is not a finite number", option, text);
    return -1;
  }
  *out = v;
  return 0;
}

static int copy_path(const char* option, const char* text, char* out, char* err, size_t errlen) {
  if (!text || !*text) {
    snprintf(err, errlen, "%s needs a value", option);
    return -1;
  }
  if (strlen(text) >= OPTIONS_PATH_LEN) {
    snprintf(err, errlen, "%s: value longer than %d characters", option, OPTIONS_PATH_LEN - 1);
    return -1;
  }
  strcpy(out, text);
  return 0;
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
    snprintf(err, errlen, "--png '%s': file name too long", pattern);
    return -1;
  }
  return 0;
}

int options_parse(int argc, char** argv, RenderOptions* opts, OptionHook hook, void* hook_user,
                  char* err, size_t errlen) {
  memset(opts, 0, sizeof *opts);
  render_settings_default(&opts->settings);
  opts->frames = 20;
  opts->png_channels = 3;
  int res = 512;
  for (int i = 1; i < argc; i++) {
    const char* o = argv[i];
    const char* v = i + 1 < argc ? argv[i + 1] : NULL;
    int used = 2;
    if (!strcmp(o, "--help") || !strcmp(o, "-h")) {
      options_usage(stdout, argv[0]);
      return 1;
    } else if (!strcmp(o, "--scene")) {
      if (copy_path(o, v, opts->scene, err, errlen)) return -1;
    } else if (!strcmp(o, "--size-factor")) {
      if (parse_int(o, v, 1, 1000, &opts->size_factor, err, errlen)) return -1;
    } else if (!strcmp(o, "--frames")) {
      if (parse_int(o, v, 1, 100000, &opts->frames, err, errlen)) return -1;
    } else if (!strcmp(o, "--frame")) {
      if (parse_int(o, v, 1, 100000, &opts->frame_only, err, errlen)) return -1;
    } else if (!strcmp(o, "--res")) {
      if (parse_int(o, v, RENDER_MIN_RES, RENDER_MAX_RES, &res, err, errlen)) return -1;
    } else if (!strcmp(o, "--png")) {
      if (copy_path(o, v, opts->png_pattern, err, errlen)) return -1;
      char name[OPTIONS_PATH_LEN];
      int has_number;
      if (options_png_name(opts->png_pattern, 1, name, sizeof name, &has_number, err, errlen)) return -1;
    } else if (!strcmp(o, "--png-channels")) {
      if (parse_int(o, v, 3, 4, &opts->png_channels, err, errlen)) return -1;
    } else if (!strcmp(o, "--view-json")) {
      if (copy_path(o, v, opts->view_json, err, errlen)) return -1;
    } else if (!strcmp(o, "--subpixel")) {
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
      else if (parse_int(o, v, 1, RENDER_MAX_LIGHTS, &opts->settings.lights, err, errlen))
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
      used = 1;
    } else {
      int r = hook ? hook(o, v, hook_user, err, errlen) : 0;
      if (r < 0) return -1;
      if (r == 0) {
        snprintf(err, errlen, "unknown option '%s' (see --help)", o);
        return -1;
      }
      used = r;
    }
    i += used - 1;
  }
  if (!opts->scene[0]) {
    snprintf(err, errlen, "no scene: --scene FILE|NAME is required (see --help)");
    return -1;
  }
  if (opts->frame_only > opts->frames) {
    snprintf(err, errlen, "--frame %d is beyond --frames %d", opts->frame_only, opts->frames);
    return -1;
  }
  opts->settings.width = opts->settings.height = res;
  return 0;
}
