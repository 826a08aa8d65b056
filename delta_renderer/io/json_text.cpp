/* json_text.cpp: text as a JSON string (json_text.h). */
#include "json_text.h"

#include <string.h>

#include "spd_util.h"

char* json_escape(const char* text, char* out, size_t outlen) {
  size_t at = 0;
  if (!outlen) return out;
  const unsigned char* s = (const unsigned char*)text;
  while (*s) {
    char piece[8];
    size_t len;
    int n = spd_utf8_length(s);
    if (*s == '"' || *s == '\\') {
      piece[0] = '\\';
      piece[1] = (char)*s;
      len = 2;
      n = 1;
    } else if (*s < 0x20 || *s == 0x7F) {
      len = (size_t)snprintf(piece, sizeof piece, "\\u%04x", *s);
      n = 1;
    } else if (n == 0) {
      memcpy(piece, "\\ufffd", 6);
      len = 6;
      n = 1;
    } else {
      memcpy(piece, s, (size_t)n);
      len = (size_t)n;
    }
    if (at + len >= outlen) break;
    memcpy(out + at, piece, len);
    at += len;
    s += n;
  }
  out[at] = '\0';
  return out;
}

void json_put_string(FILE* f, const char* text) {
  char buf[4096];
  fputc('"', f);
  fputs(json_escape(text, buf, sizeof buf), f);
  fputc('"', f);
}
