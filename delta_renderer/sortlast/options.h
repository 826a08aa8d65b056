/* options.h: the command line of delta_render (the one-node renderer of §3.2 running the
 * zoom-in of §5). Unknown options and bad values are errors with a message. */
#ifndef DELTA_OPTIONS_H
#define DELTA_OPTIONS_H

#include <stddef.h>
#include <stdio.h>

#include "render.h"

#define OPTIONS_PATH_LEN 1024

struct RenderOptions {
  char scene[OPTIONS_PATH_LEN];       /* --scene FILE|NAME (required) */
  int size_factor;                    /* --size-factor N, 0 = the scene's default */
  int frames;                         /* --frames N (20) */
  int frame_only;                     /* --frame K, 0 = all */
  char png_pattern[OPTIONS_PATH_LEN]; /* --png PATTERN, "" = none */
  int png_channels;                   /* --png-channels 3|4 (3) */
  char view_json[OPTIONS_PATH_LEN];   /* --view-json FILE, "" = none */
  int quiet;                          /* --quiet: no per-frame lines */
  RenderSettings settings;            /* --res, --subpixel, --cull, --lights, --zoom-start, and the
                                         accuracy trades in settings.trades (--accurate, ...) */
  char trade_option[32];              /* the first accuracy option given (--accurate, --depth, ...),
                                         "" = none: the fast pipeline's trades */
};

/* Options another part of the program adds (the composition schemes on N nodes): called for
 * every option the renderer does not know, with the next argument (or NULL). Returns the number
 * of arguments it used (1 or 2), 0 when it does not know the option either, -1 on a bad value
 * (with a message in err). */
typedef int (*OptionHook)(const char* option, const char* value, void* user, char* err, size_t errlen);

/* 0 to run, 1 when --help was asked for (usage already printed), -1 on error (message in err). */
int options_parse(int argc, char** argv, RenderOptions* opts, OptionHook hook, void* hook_user,
                  char* err, size_t errlen);
void options_usage(FILE* f, const char* program);

/* The accuracy trades of settings in words ("subpixel bits 4, depth 24-bit, ..."). */
void options_describe_trades(const RenderSettings* settings, char* out, size_t outlen);
/* 1 when the options ask for trades the fast pipeline does not make (the configurable renderer
 * must draw: accuracy_render.h), else 0. Subpixel discard or keep is the fast pipeline's either way. */
int options_need_configurable(const RenderSettings* settings);

/* The wire layout of an active pixel (pixel.h's PixelWireLayout) for the depth the settings
 * compare: the 9- and 8-byte layouts for --depth 24 and 16, else the paper's 12 bytes. The N-node
 * driver composes with it, so that DPF, DPFL, DPFS and DPFSL send the quantised depth in fewer
 * bytes. */
int options_pixel_layout(const RenderSettings* settings);

/* The value of an integer option within [lo, hi], and of a text option that must fit outlen
 * bytes: 0, or -1 with the message ("--res: '3x' is not an integer", "--mesh needs a value",
 * ...). Shared with the sort-last options (sortlast_option_hook). */
int options_parse_int(const char* option, const char* text, long lo, long hi, int* out, char* err, size_t errlen);
int options_copy_text(const char* option, const char* text, char* out, size_t outlen, char* err, size_t errlen);

/* Check a --png pattern: at most one integer conversion (%d, %02d, %i, ...) and otherwise only
 * %%. Writes the name for frame into out. 0, or -1 with a message. */
int options_png_name(const char* pattern, int frame, char* out, size_t outlen, int* has_number,
                     char* err, size_t errlen);

#endif
